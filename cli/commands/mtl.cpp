// `gotiga mtl C.mtl [--program P.golog] [--platform R.xml] [-o observers.xml] [--dot D.dot] [--json]`:
// MTL constraints → one deterministic observer automaton each (docs/observers.md).
// Prints per constraint the fragment rows it uses, its clocks, locations and
// largest constant. Exit 2 on syntax errors, unknown names or constraints
// outside the fragment.
#include <spdlog/spdlog.h>

#include <iostream>
#include <set>
#include <sstream>
#include <string>

#include "gotiga/cli/command.hpp"
#include "gotiga/cli/file_roles.hpp"
#include "gotiga/cli/model_input.hpp"
#include "gotiga/exporters/dot.hpp"
#include "gotiga/exporters/uppaal_xml.hpp"
#include "gotiga/golog/checker.hpp"
#include "gotiga/golog/pta.hpp"
#include "gotiga/importers/uppaal_xml.hpp"
#include "gotiga/models/declaration_edit.hpp"
#include "gotiga/models/file_io.hpp"
#include "gotiga/models/language/checked_system.hpp"
#include "gotiga/models/text.hpp"
#include "gotiga/mtl2ta/composition.hpp"
#include "gotiga/mtl2ta/grounding.hpp"
#include "gotiga/mtl2ta/local_atoms.hpp"
#include "gotiga/mtl2ta/observer.hpp"
#include "gotiga/mtl2ta/observer_file.hpp"
#include "gotiga/mtl2ta/parser.hpp"
#include "gotiga/synthesis/vocabulary.hpp"

namespace gotiga::cli {
namespace {

// Identifier atoms must be fluents or globals of the platform; with `set`,
// its location atoms {P.l} locations of the platform.
void check_against_platform(const std::vector<mtl2ta::Constraint>& constraints,
                            const mtl2ta::ObserverSet* set, const models::Network& platform,
                            const std::string& platform_file, models::Diagnostics& diagnostics) {
  models::language::TypeNames types;
  std::set<std::string> globals;
  for (const auto& d :
       models::declared_names(platform.declarations, models::language::DeclarationContext::global, types))
    globals.insert(d.name);
  for (const auto& c : constraints)
    for (const auto& a : mtl2ta::atoms_of(*c.formula)) {
      if (a.kind != mtl2ta::AtomKind::identifier) continue;
      if (!globals.count(a.name))
        diagnostics.error(a.where, "'" + a.name +
                                       "' is neither a fluent of the program nor a global of the platform " +
                                       platform_file);
    }
  if (!set) return;
  models::Network copy = platform;  // location atoms {P.l} are resolved (and checked) by the composition
  mtl2ta::compose_observers(copy, *set, diagnostics);
}

int run_mtl(const po::variables_map& vm) {
  const auto input = vm["input"].as<std::string>();
  exporters::ExportOptions options;
  options.profile = exporters::parse_profile(vm["profile"].as<std::string>());
  FileRoles files;
  files.input("CONSTRAINTS", input);
  if (vm.count("program")) files.input("--program", vm["program"].as<std::string>());
  if (vm.count("platform")) files.input("--platform", vm["platform"].as<std::string>());
  if (vm.count("output")) files.xml_output("-o", vm["output"].as<std::string>(), options.profile);
  if (vm.count("dot")) files.output("--dot", vm["dot"].as<std::string>());
  files.check();
  models::Diagnostics diagnostics;
  mtl2ta::Vocabulary vocabulary;
  mtl2ta::ObserverFileInputs file_inputs;
  if (vm.count("program")) {
    golog::CheckedProgram program = golog::load_program_file(vm["program"].as<std::string>(), diagnostics);
    vocabulary = synthesis::mtl_vocabulary(*program.theory);
    file_inputs.program_declarations = golog::pta_global_declarations(*program.theory, false);
  } else {
    spdlog::warn("no --program: Golog atoms cannot be checked; bare names are taken as platform booleans");
  }
  auto parsed = mtl2ta::parse_constraint_file(input, diagnostics);
  auto constraints = mtl2ta::ground_all(parsed, vocabulary, diagnostics);
  diagnostics.throw_if_errors();
  mtl2ta::ObserverSet set;
  models::Network platform;
  if (vm.count("platform")) {
    const auto platform_file = vm["platform"].as<std::string>();
    platform = importers::read_uppaal_xml_file(platform_file, diagnostics);
    file_inputs.platform = &platform;
    // {Arm.x > 3}: the template-local names atoms read become globals.
    if (!diagnostics.has_errors()) {
      models::Diagnostics local_atoms;
      mtl2ta::move_atom_locals(platform, constraints, local_atoms);
      // After an error there, the identifier atoms are still checked.
      if (local_atoms.has_errors())
        check_against_platform(constraints, nullptr, platform, platform_file, diagnostics);
      diagnostics.merge(local_atoms);
    }
    if (!diagnostics.has_errors()) {
      // Atoms comparing the platform's clocks ({x > 3}) become guards of the observers.
      mtl2ta::ObserverOptions observer_options;
      const models::language::CheckedSystem checked = models::language::check_network(platform, diagnostics);
      for (std::size_t c = 1; c < checked.clocks.size(); ++c)
        if (checked.clocks[c].process < 0) observer_options.plant_clocks.insert(checked.clocks[c].name);
      set = mtl2ta::compile_observers(constraints, diagnostics, observer_options);
      if (!diagnostics.has_errors())
        check_against_platform(constraints, &set, platform, platform_file, diagnostics);
    }
  } else {
    set = mtl2ta::compile_observers(constraints, diagnostics);
  }
  diagnostics.throw_if_errors();
  models::Network network = set.network();
  if (vm.count("output")) {
    const models::Network file = mtl2ta::observer_file(set, constraints, file_inputs, diagnostics);
    diagnostics.throw_if_errors();
    exporters::write_uppaal_xml(vm["output"].as<std::string>(), file, options, diagnostics);
    spdlog::info("wrote {}", vm["output"].as<std::string>());
  }
  if (vm.count("dot")) models::write_file_atomically(vm["dot"].as<std::string>(), exporters::to_dot(network));
  print_diagnostics(diagnostics);

  if (vm.count("json")) {
    std::ostringstream j;
    j << "{\"constraints\": [";
    for (std::size_t i = 0; i < set.observers.size(); ++i) {
      const auto& o = set.observers[i];
      j << (i ? ", " : "") << "{\"name\": " << models::json_quoted(o.constraint_name) << ", \"template\": \""
        << o.template_name << "\", \"rows\": [";
      for (std::size_t r = 0; r < o.fragment_rows.size(); ++r)
        j << (r ? ", " : "") << models::json_quoted(o.fragment_rows[r]);
      j << "], \"clocks\": " << o.clocks << ", \"locations\": " << o.location_count()
        << ", \"edges\": " << o.edge_count() << ", \"max_constant\": " << o.max_constant
        << ", \"violated\": \"" << o.violated_variable << "\", \"pending\": \"" << o.pending_variable
        << "\"}";
    }
    j << "], \"error_predicate\": " << models::json_quoted(set.error_predicate())
      << ", \"settled_predicate\": " << models::json_quoted(set.settled_predicate())
      << ", \"query\": " << models::json_quoted(mtl2ta::synthesis_query(set)) << "}";
    std::cout << j.str() << "\n";
    return exit_success;
  }
  for (std::size_t i = 0; i < set.observers.size(); ++i) {
    const auto& o = set.observers[i];
    const auto& c = constraints[i];
    std::cout << o.constraint_name << ": " << mtl2ta::to_string(c.formula) << "\n";
    std::string rows;
    for (const auto& r : o.fragment_rows) rows += (rows.empty() ? "" : "; ") + r;
    std::cout << "  fragment: " << rows << "\n"
              << "  observer " << o.template_name << ": " << o.location_count() << " locations, "
              << o.edge_count() << " edges, " << o.clocks << " clock(s), largest constant " << o.max_constant
              << "\n"
              << "  violated: " << o.violated_variable
              << (o.pending_variable.empty() ? "" : ", pending: " + o.pending_variable) << "\n";
  }
  std::cout << "synthesis query: " << mtl2ta::synthesis_query(set) << "\n";
  return exit_success;
}

const CommandRegistrar registrar{Command{
    "mtl", "compile MTL constraints into deterministic observer automata (UPPAAL XML)",
    "gotiga mtl CONSTRAINTS.mtl [--program P.golog] [--platform R.xml] [-o OBSERVERS.xml] [--profile P] "
    "[--dot D.dot] [--json]",
    [](po::options_description& options, po::positional_options_description& positional) {
      options.add_options()("input", po::value<std::string>()->required(), "the constraint file (.mtl)")(
          "program", po::value<std::string>(),
          "the Golog program whose domains, fluents and actions they name")(
          "platform", po::value<std::string>(),
          "the platform model (UPPAAL XML) whose globals/locations they name")(
          "output,o", po::value<std::string>(),
          "write the observers as UPPAAL XML here (atomically), in a file that loads on its own: with "
          "--platform the platform composed with the observers, without it the observers; the program's "
          "names (--program) and the other names the atoms read are declared as open inputs, globals that "
          "stand for the program and platform (docs/observers.md)")(
          "profile,p", po::value<std::string>()->default_value("uppaal5"),
          "XML profile: uppaal5, uppaal4, tiga017")("dot", po::value<std::string>(),
                                                    "also write the observers as Graphviz dot")(
          "json", "print the report as JSON");
      positional.add("input", 1);
    },
    run_mtl}};

}  // namespace
}  // namespace gotiga::cli
