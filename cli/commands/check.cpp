// `gotiga check M.xml [Q.q]`: reads a UPPAAL model (every format version) and
// its queries, checks structure, declarations, labels and queries, and prints
// a summary. Exit 0 when the model is fine (warnings allowed, e.g. constructs
// the solver does not analyse), 2 with diagnostics on errors.

#include <iostream>
#include <string>

#include "gotiga/cli/command.hpp"
#include "gotiga/cli/diagnostic_output.hpp"
#include "gotiga/report/model_summary.hpp"

namespace gotiga::cli {
namespace {

int run_check(const po::variables_map& vm) {
  const auto model = vm["model"].as<std::string>();
  const std::string queries = vm.count("queries") ? vm["queries"].as<std::string>() : "";
  const bool json = vm.count("json") > 0;
  models::Diagnostics diagnostics;
  const report::ModelSummary summary = report::check_model(model, queries, diagnostics);
  const bool ok = summary.ok;

  if (json) {
    std::cout << report::model_summary_json(summary, diagnostics_json(diagnostics.all()));
  } else {
    print_diagnostics(diagnostics);
    if (ok)
      std::cout << report::model_summary_text(summary);
    else
      std::cerr << model << ": " << diagnostics.error_count() << " error(s)\n";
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
