// `gotiga solve M.xml [Q.q]`: answers UPPAAL-TIGA `control:` queries with the
// embedded timed-game solver (and plain symbolic queries with the model
// checker), printing "Property is satisfied." / "Property is NOT satisfied."
// as verifytga does, and on request the strategy (or the environment's
// counter-strategy when the controller cannot win).

#include <spdlog/spdlog.h>

#include <iostream>

#include "gotiga/cli/command.hpp"
#include "gotiga/cli/game_options.hpp"
#include "gotiga/cli/limit_options.hpp"
#include "gotiga/cli/model_input.hpp"
#include "gotiga/cli/progress.hpp"
#include "gotiga/exporters/file_roles.hpp"
#include "gotiga/models/text.hpp"
#include "gotiga/report/query_kinds.hpp"
#include "gotiga/report/solve_answer.hpp"
#include "gotiga/report/verification.hpp"

namespace gotiga::cli {
namespace {

namespace lang = models::language;

using Answer = report::QueryAnswer;

int run_solve(const po::variables_map& vm) {
  const auto model_path = vm["model"].as<std::string>();
  const std::string query_path = vm.count("queries") ? vm["queries"].as<std::string>() : "";
  const bool json = vm.count("json") > 0;
  std::string strategy_format = cli::strategy_format(vm);
  if (json && strategy_format == "text") strategy_format = "json";
  report::AnswerRequest request;
  request.options = game_query_options(vm);
  request.strategy_format = strategy_format;
  if (vm.count("controller")) request.controller_file = vm["controller"].as<std::string>();
  request.recheck = vm.count("recheck") > 0 || !request.controller_file.empty();
  request.controller_profile = exporters::parse_profile(vm["controller-profile"].as<std::string>());
  exporters::FileRoles files;
  add_model_input(files, "MODEL", model_path, "QUERIES", query_path);
  if (!request.controller_file.empty())
    files.xml_output("--controller", request.controller_file, request.controller_profile);
  files.check();

  auto model = load_checked_model(model_path, query_path);
  std::optional<int> number;
  if (vm.count("query")) number = vm["query"].as<int>();
  auto selected = select_queries(*model, number, model_path);
  if (!request.controller_file.empty()) {
    std::size_t control = 0;
    for (const auto* q : selected) control += lang::is_control_query(q->kind) ? 1 : 0;
    if (control != 1)
      throw models::InputError(
          {}, "--controller writes one controller: select one control: query with --query N (" +
                  std::to_string(control) + " selected)");
  }

  std::vector<Answer> answers;
  for (const auto* q : selected) {
    spdlog::info("query {}: {}", q->index + 1, models::one_line(q->formula));
    if (strategy_format == "dot" && report::has_own_solver(q->kind))
      throw models::InputError(q->where, std::string("--strategy dot is not available for ") +
                                             (q->kind == lang::QueryKind::control_buchi ? "Büchi queries"
                                              : q->kind == lang::QueryKind::control_time_optimal
                                                  ? "time-optimal queries (control_t*)"
                                                  : "cooperative queries (E<> control:)") +
                                             "; use text or json");
    Answer answer = [&] {
      const ProgressOnStderr progress(request.options.solver.progress);
      return report::answer_query(model->system, *q, request);
    }();
    if (answer.limit_kind) answer.message = with_limit_option(answer.message, *answer.limit_kind);
    for (const auto& line : answer.controller_log) spdlog::debug("{}", line);
    if (!json) {
      // With --strategy dot or json stdout is the strategy alone; the verdicts go to stderr.
      std::ostream& out = strategy_format == "dot" || strategy_format == "json" ? std::cerr : std::cout;
      out << report::answer_verdict_text(answer);
      if (!answer.strategy_text.empty())
        std::cout << answer.strategy_text << "\n";
      else if (strategy_format == "json" && !answer.strategy_json.empty())
        std::cout << answer.strategy_json;
      out << report::answer_controller_text(answer);
    }
    if (answer.controller_status == "refused") std::cerr << "error: " << answer.controller_message << "\n";
    if (answer.controller_status == "failed")
      std::cerr << "error: internal error: the strategy's controller fails its re-verification\n";
    if (!answer.error_line.empty()) std::cerr << answer.error_line << "\n";
    answers.push_back(std::move(answer));
  }

  bool any_false = false, any_limit = false, any_refused = false;
  for (const auto& a : answers) {
    any_false |= a.status == "not_satisfied";
    // A controller that fails its recheck is an internal error (exit 3).
    any_limit |= a.status == "limit" || a.controller_status == "failed" || a.controller_status == "limit" ||
                 a.internal_error;
    any_refused |= a.status == "refused" || a.controller_status == "refused";
  }
  const int code = any_limit     ? exit_internal
                   : any_refused ? exit_bad_input
                   : any_false   ? exit_not_satisfied
                                 : exit_success;
  if (json) {
    std::vector<std::string> objects;
    for (const auto& a : answers) objects.push_back(report::answer_json(a));
    std::cout << report::queries_json(model_path, objects, code);
  }
  return code;
}

const CommandRegistrar registrar{Command{
    "solve", "solve the control: queries of a UPPAAL-TIGA model (timed games) and print strategies",
    "gotiga solve MODEL.xml [QUERIES.q] [--query N] [--strategy text|json|dot] [--algorithm otf|backward] "
    "[--recheck] [--controller CTRL.xml] [--json]",
    [](po::options_description& options, po::positional_options_description& positional) {
      options.add_options()("model", po::value<std::string>()->required(),
                            "the model (UPPAAL XML, any version)")(
          "queries", po::value<std::string>(),
          "a .q query file; replaces embedded queries (default: embedded <queries>, else MODEL's sibling "
          ".q)")("query", po::value<int>(), "solve only query number N (numbered from 1 as in the input)")(
          "strategy", po::value<std::string>(),
          "print the strategy (the environment's counter-strategy if the game is lost): text, json or dot")(
          "recheck",
          "build the controller automaton of a won game and re-verify plant || controller with the model "
          "checker against the objective (docs/controller.md); a failed re-verification is exit 3")(
          "controller", po::value<std::string>(),
          "write the closed loop (plant, instrumented, || Controller) as UPPAAL XML to FILE; implies "
          "--recheck and writes only if it passes; needs one control: query (--query N)")(
          "controller-profile", po::value<std::string>()->default_value("uppaal5"),
          "XML profile of --controller: uppaal5, uppaal4 or tiga017")(
          "algorithm", po::value<std::string>()->default_value("otf"),
          "otf (on-the-fly, stops as soon as the initial state is decided) or backward (naive fixed point)")(
          "order", po::value<std::string>()->default_value("bfs"), "forward search order: bfs or dfs")(
          "priority", po::value<std::string>()->default_value("auto"),
          "backward (re-evaluate first), forward (explore first) or auto (backward for reachability, "
          "forward for safety, as TIGA)")("max-states", po::value<std::size_t>()->default_value(0),
                                          "stop with exit 3 beyond this many symbolic states (0: no limit)")(
          "max-successors", max_successors_value(), max_successors_help)(
          "json", "print the results as JSON on stdout");
      positional.add("model", 1).add("queries", 1);
    },
    run_solve}};

}  // namespace
}  // namespace gotiga::cli
