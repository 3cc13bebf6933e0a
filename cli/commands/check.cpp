// `gotiga check M.xml [Q.q]`: reads a UPPAAL model (every format version) and
// its queries, checks structure, declarations, labels and queries, and prints
// a summary. Exit 0 when the model is fine (warnings allowed, e.g. constructs
// the solver does not analyse), 2 with diagnostics on errors.

#include <iostream>
#include <sstream>
#include <string>

#include "gotiga/cli/command.hpp"
#include "gotiga/cli/diagnostic_output.hpp"
#include "gotiga/cli/model_input.hpp"
#include "gotiga/importers/uppaal_xml.hpp"
#include "gotiga/models/language/checked_system.hpp"
#include "gotiga/models/text.hpp"
#include "gotiga/solver/semantics/zone_graph.hpp"

namespace gotiga::cli {
namespace {

struct Counts {
  std::size_t templates = 0, locations = 0, edges = 0, uncontrollable = 0, queries = 0;
};

Counts structural_counts(const models::Network& n) {
  Counts c;
  c.templates = n.templates.size();
  for (const auto& t : n.templates) {
    c.locations += t.locations.size();
    c.edges += t.edges.size();
    for (const auto& e : t.edges) c.uncontrollable += e.controllable ? 0 : 1;
  }
  for (const auto& q : n.queries)
    if (q.formula.text.find_first_not_of(" \t\r\n") != std::string::npos) ++c.queries;
  return c;
}

int run_check(const po::variables_map& vm) {
  const auto model = vm["model"].as<std::string>();
  const std::string queries = vm.count("queries") ? vm["queries"].as<std::string>() : "";
  const bool json = vm.count("json") > 0;
  models::Diagnostics diagnostics;
  models::Network network = importers::read_model(model, queries, diagnostics);
  const Counts counts = structural_counts(network);
  // Meaning (declarations, labels, queries) only once the structure is sound.
  models::language::SystemSummary summary;
  bool checked = false;
  if (!diagnostics.has_errors()) {
    models::language::CheckedSystem system = models::language::check_network(network, diagnostics);
    if (!diagnostics.has_errors()) {
      (void)models::language::check_queries(system, network.queries, diagnostics);
      // A well-formed model the analyses refuse by size: say so (verify, solve and synth stop with it).
      if (auto limit = solver::clock_limit_exceeded(system))
        diagnostics.warning(limit->where, limit->message + "; verify, solve and synth refuse this model");
      summary = system.summary();
      summary.queries = counts.queries;
      checked = true;
    }
  }
  const bool ok = !diagnostics.has_errors();
  std::size_t warnings = 0;
  for (const auto& d : diagnostics.all()) warnings += d.severity == models::Severity::warning ? 1 : 0;

  if (json) {
    std::ostringstream out;
    out << "{\n  \"file\": " << models::json_quoted(model) << ",\n  \"ok\": " << (ok ? "true" : "false")
        << ",\n";
    out << "  \"templates\": " << counts.templates << ",\n";
    if (checked)
      out << "  \"processes\": " << summary.processes << ",\n  \"clocks\": " << summary.clocks
          << ",\n  \"variables\": " << summary.variables << ",\n  \"channels\": " << summary.channels
          << ",\n  \"process_locations\": " << summary.locations
          << ",\n  \"process_edges\": " << summary.edges << ",\n  \"unanalysed\": " << summary.unanalysed
          << ",\n";
    out << "  \"locations\": " << counts.locations << ",\n  \"edges\": " << counts.edges
        << ",\n  \"uncontrollable_edges\": " << counts.uncontrollable
        << ",\n  \"queries\": " << counts.queries << ",\n  \"warnings\": " << warnings << ",\n";
    out << "  \"diagnostics\": " << diagnostics_json(diagnostics.all()) << "\n}\n";
    std::cout << out.str();
  } else {
    print_diagnostics(diagnostics);
    if (ok) {
      std::cout << model << ": ok\n"
                << "  templates:   " << counts.templates << "\n"
                << "  processes:   " << summary.processes << "\n"
                << "  clocks:      " << summary.clocks << "\n"
                << "  variables:   " << summary.variables << " (state vector slots)\n"
                << "  channels:    " << summary.channels << "\n"
                << "  locations:   " << counts.locations << " in templates, " << summary.locations
                << " in processes\n"
                << "  edges:       " << counts.edges << " in templates (" << counts.uncontrollable
                << " uncontrollable), " << summary.edges << " in processes\n"
                << "  queries:     " << counts.queries << "\n"
                << "  unanalysed:  " << summary.unanalysed << " construct(s)\n"
                << "  warnings:    " << warnings << "\n";
    } else {
      std::cerr << model << ": " << diagnostics.error_count() << " error(s)\n";
    }
  }
  return ok ? exit_success : exit_bad_input;
}

const CommandRegistrar registrar{
    Command{"check", "read a UPPAAL model and its queries, check them and print a summary",
            "gotiga check MODEL.xml [QUERIES.q] [--json]",
            [](po::options_description& options, po::positional_options_description& positional) {
              options.add_options()("model", po::value<std::string>()->required(),
                                    "the model (UPPAAL XML, any version)")(
                  "queries", po::value<std::string>(),
                  "a .q query file; replaces embedded queries (default: embedded <queries>, else MODEL's "
                  "sibling .q)")("json", "print the summary and the diagnostics as JSON on stdout");
              positional.add("model", 1).add("queries", 1);
            },
            run_check}};

}  // namespace
}  // namespace gotiga::cli
