// `gotiga mtl C.mtl [--program P.golog] [--platform R.xml] [-o observers.xml] [--dot D.dot] [--json]`:
// MTL constraints → one deterministic observer automaton each (docs/observers.md).
// Prints per constraint the fragment rows it uses, its clocks, locations and
// largest constant. Exit 2 on syntax errors, unknown names or constraints
// outside the fragment.
#include <spdlog/spdlog.h>

#include <iostream>
#include <string>

#include "gotiga/cli/command.hpp"
#include "gotiga/cli/model_input.hpp"
#include "gotiga/exporters/dot.hpp"
#include "gotiga/exporters/file_roles.hpp"
#include "gotiga/exporters/uppaal_xml.hpp"
#include "gotiga/golog/checker.hpp"
#include "gotiga/golog/pta.hpp"
#include "gotiga/importers/uppaal_xml.hpp"
#include "gotiga/models/file_io.hpp"
#include "gotiga/mtl2ta/grounding.hpp"
#include "gotiga/mtl2ta/observer_file.hpp"
#include "gotiga/mtl2ta/parser.hpp"
#include "gotiga/report/observers.hpp"
#include "gotiga/synthesis/observers.hpp"
#include "gotiga/synthesis/vocabulary.hpp"

namespace gotiga::cli {
namespace {

int run_mtl(const po::variables_map& vm) {
  const auto input = vm["input"].as<std::string>();
  exporters::ExportOptions options;
  options.profile = exporters::parse_profile(vm["profile"].as<std::string>());
  exporters::FileRoles files;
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
  models::Network platform;
  const std::string platform_file = vm.count("platform") ? vm["platform"].as<std::string>() : "";
  if (!platform_file.empty()) {
    platform = importers::read_uppaal_xml_file(platform_file, diagnostics);
    file_inputs.platform = &platform;
  }
  const mtl2ta::ObserverSet set = synthesis::compile_observers_for(
      constraints, platform_file.empty() ? nullptr : &platform, platform_file, vocabulary, diagnostics);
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

  std::cout << (vm.count("json") ? report::observers_json(set) : report::observers_text(set, constraints));
  return exit_success;
}

const CommandRegistrar registrar{Command{
    "mtl", "compile MTL constraints into observer automata and show them (-o writes them as UPPAAL XML)",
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
