// `gotiga verify M.xml [Q.q]`: zone-based model checking of UPPAAL's symbolic
// queries (E<>, A[], E[], A<>, -->, deadlock). Prints "Property is
// satisfied." / "Property is NOT satisfied." per query (as UPPAAL does), with
// statistics and, on request, a diagnostic trace. Exit 0 if every checked
// query holds, 1 if one does not, 2 on bad input (model errors, refused
// queries), 3 on a resource limit. Timed-game (`control:`) queries are left
// to `gotiga solve` with a warning saying so; they do not change the exit code
// unless they are all there is to answer (then 2: nothing was checked).

#include <spdlog/spdlog.h>

#include <iostream>
#include <string>

#include "gotiga/cli/choice_option.hpp"
#include "gotiga/cli/command.hpp"
#include "gotiga/cli/diagnostic_output.hpp"
#include "gotiga/cli/game_options.hpp"
#include "gotiga/cli/limit_options.hpp"
#include "gotiga/cli/logging.hpp"
#include "gotiga/cli/model_input.hpp"
#include "gotiga/cli/progress.hpp"
#include "gotiga/models/language/checked_system.hpp"
#include "gotiga/models/text.hpp"
#include "gotiga/report/verification.hpp"
#include "gotiga/solver/checker/model_checker.hpp"

namespace gotiga::cli {
namespace {

namespace lang = models::language;

int run_verify(const po::variables_map& vm) {
  const auto model = vm["model"].as<std::string>();
  const std::string query_path = vm.count("queries") ? vm["queries"].as<std::string>() : "";
  const bool json = vm.count("json") > 0;
  const bool with_trace = vm.count("trace") > 0;

  solver::CheckOptions options;
  options.order = search_order(vm);
  if (vm.count("extrapolation"))
    options.extrapolation = choice<solver::Extrapolation>(vm, "extrapolation",
                                                          {{"none", solver::Extrapolation::none},
                                                           {"max", solver::Extrapolation::max_bounds},
                                                           {"lu", solver::Extrapolation::lu_bounds}});
  options.local_bounds = vm.count("global-bounds") == 0;
  options.max_states = vm["max-states"].as<std::size_t>();
  options.max_memory_mb = vm["max-memory"].as<std::size_t>();
  options.max_successors = vm["max-successors"].as<std::size_t>();
  // Only --trace asks for traces: keeping what a trace needs (the zones of
  // covered states) costs memory, and an output format must not change the search.
  options.want_trace = with_trace;

  const auto checked = load_checked_model(model, query_path);
  std::optional<int> number;
  if (vm.count("query")) number = vm["query"].as<int>();
  const std::vector<const lang::CheckedQuery*> selected = select_queries(*checked, number, model);

  bool any_checked = false;
  std::vector<report::QueryOutcome> outcomes;
  for (const auto* q : selected) {
    report::QueryOutcome o;
    o.query = q;
    if (lang::is_control_query(q->kind)) {
      o.status = "needs_solve";
      o.message = std::string("'") + lang::query_kind_name(q->kind) +
                  "' is a timed-game query, answered by `gotiga solve " + models::shell_word(model) +
                  (query_path.empty() ? "" : " " + models::shell_word(query_path)) + " --query " +
                  std::to_string(q->index + 1) + "`";
      print_diagnostics({models::Diagnostic{models::Severity::warning, q->where, o.message}});
    } else {
      any_checked = true;
      spdlog::info("verifying query {}: {}", q->index + 1, models::one_line(q->formula));
      {
        const ProgressOnStderr progress(options.progress);
        o = report::verify_query(checked->system, *q, options);
      }
      if (o.result.limit) o.message = with_limit_option(o.message, o.result.limit->kind);
      if (o.error) print_diagnostics({*o.error});
    }
    if (!json) std::cout << report::outcome_text(o, with_trace);
    outcomes.push_back(std::move(o));
  }
  bool any_false = false, any_limit = false, any_refused = false;
  for (const auto& o : outcomes) {
    any_false |= o.status == "not_satisfied";
    any_limit |= o.status == "limit";
    any_refused |= o.status == "refused";
  }
  // Only control queries selected: nothing was checked, and exit 0 would read as "all hold".
  const bool nothing_checked = !any_checked && !outcomes.empty();
  const int code = any_limit                        ? exit_internal
                   : any_refused || nothing_checked ? exit_bad_input
                   : any_false                      ? exit_not_satisfied
                                                    : exit_success;
  if (json) {
    std::vector<std::string> objects;
    for (const auto& o : outcomes) objects.push_back(report::outcome_json(o));
    std::cout << report::queries_json(model, objects, code);
  }
  return code;
}

const CommandRegistrar registrar{Command{
    "verify", "model-check the symbolic queries (E<>, A[], E[], A<>, -->, deadlock) of a UPPAAL model",
    "gotiga verify MODEL.xml [QUERIES.q] [--query N] [--order bfs|dfs] [--max-states N] [--max-memory MB] "
    "[--max-successors N] "
    "[--trace] [--json]",
    [](po::options_description& options, po::positional_options_description& positional) {
      options.add_options()("model", po::value<std::string>()->required(),
                            "the model (UPPAAL XML, any version)")(
          "queries", po::value<std::string>(),
          "a .q query file; replaces embedded queries (default: embedded <queries>, else MODEL's sibling "
          ".q)")("query", po::value<int>(), "check only query number N (numbered from 1 as in the input)")(
          "order", po::value<std::string>()->default_value("bfs"), "search order: bfs or dfs")(
          "max-states", po::value<std::size_t>()->default_value(0),
          "stop with exit 3 when more symbolic states are stored (0: no limit)")(
          "max-memory", po::value<std::size_t>()->default_value(0),
          "stop with exit 3 when the state store exceeds this many MB (0: no limit)")(
          "max-successors", max_successors_value(), max_successors_help)(
          "extrapolation", po::value<std::string>(),
          "none, max or lu (default: lu for E<>/A[], max with deadlock and for liveness)")(
          "global-bounds", "extrapolate with global clock bounds instead of per-location ones")(
          "trace", "print a diagnostic trace (symbolic and concrete) for witnesses and counterexamples")(
          "json", "print the results as JSON on stdout (the trace only with --trace)");
      positional.add("model", 1).add("queries", 1);
    },
    run_verify}};

}  // namespace
}  // namespace gotiga::cli
