// `gotiga solve M.xml [Q.q]`: answers UPPAAL-TIGA `control:` queries with the
// embedded timed-game solver (and plain symbolic queries with the model
// checker), printing "Property is satisfied." / "Property is NOT satisfied."
// as verifytga does, and on request the strategy (or the environment's
// counter-strategy when the controller cannot win).

#include <spdlog/spdlog.h>

#include <chrono>
#include <ctime>
#include <iostream>

#include "gotiga/cli/command.hpp"
#include "gotiga/cli/controller_report.hpp"
#include "gotiga/cli/game_options.hpp"
#include "gotiga/cli/limit_options.hpp"
#include "gotiga/cli/logging.hpp"
#include "gotiga/cli/model_input.hpp"
#include "gotiga/cli/progress.hpp"
#include "gotiga/cli/query_kinds.hpp"
#include "gotiga/exporters/file_roles.hpp"
#include "gotiga/exporters/uppaal_xml.hpp"
#include "gotiga/models/stopwatch.hpp"
#include "gotiga/models/text.hpp"
#include "gotiga/report/query_answer.hpp"
#include "gotiga/report/strategy.hpp"
#include "gotiga/report/verification.hpp"
#include "gotiga/solver/checker/model_checker.hpp"
#include "gotiga/solver/game/controller.hpp"
#include "gotiga/solver/game/solve_query.hpp"
#include "gotiga/solver/game/strategy.hpp"

namespace gotiga::cli {
namespace {

namespace lang = models::language;
namespace game = solver::game;

using Answer = report::QueryAnswer;

Answer solve_control(const lang::CheckedSystem& system, const lang::CheckedQuery& query,
                     game::QueryOptions options, const std::string& strategy_format,
                     const ControllerRequest& controller) {
  Answer answer;
  answer.query = &query;
  const auto start = std::chrono::steady_clock::now();
  const game::SolvedQuery solved = [&] {
    const ProgressOnStderr progress(options.solver.progress);
    return game::solve_query(system, query, options);
  }();
  const game::GameResult& result = solved.result;
  answer.states = result.states;
  if (result.limit) {
    answer.status = "limit";
    answer.message = with_limit_option(result.limit->message, result.limit->kind);
    answer.seconds = models::seconds_since(start);
    return answer;
  }
  solver::ZoneGraph& graph = *solved.graph;
  answer.status = result.winning ? "satisfied" : "not_satisfied";
  if (!strategy_format.empty() || controller.recheck) {
    game::Strategy strategy = game::extract_strategy(graph, result);
    if (strategy_format == "text") answer.strategy_text = report::strategy_text(graph, strategy);
    if (strategy_format == "dot") answer.strategy_text = report::strategy_dot(graph, strategy);
    if (!strategy_format.empty()) answer.strategy_json = report::strategy_json(graph, strategy);
    if (controller.recheck) {
      report::ControllerReport report =
          report_controller(graph, result, strategy, solved.objective, controller, options.solver.max_states);
      answer.controller_status = std::move(report.status);
      answer.controller_message = std::move(report.text);
      answer.controller_json = std::move(report.json);
    }
  }
  answer.seconds = models::seconds_since(start);
  return answer;
}

Answer check_plain(const lang::CheckedSystem& system, const lang::CheckedQuery& query, std::size_t max_states,
                   std::size_t max_successors) {
  Answer answer;
  answer.query = &query;
  solver::CheckOptions options;
  options.max_states = max_states;
  options.max_successors = max_successors;
  solver::CheckResult result = solver::check_query(system, query, options);
  answer.states = result.statistics.stored;
  answer.seconds = result.statistics.seconds;
  answer.status = report::verdict_status(result.verdict);
  if (result.limit) answer.message = with_limit_option(result.limit->message, result.limit->kind);
  return answer;
}

int run_solve(const po::variables_map& vm) {
  const auto model_path = vm["model"].as<std::string>();
  const std::string query_path = vm.count("queries") ? vm["queries"].as<std::string>() : "";
  const bool json = vm.count("json") > 0;
  std::string strategy_format = cli::strategy_format(vm);
  if (json && strategy_format == "text") strategy_format = "json";
  const game::QueryOptions options = game_query_options(vm);
  ControllerRequest controller;
  if (vm.count("controller")) controller.file = vm["controller"].as<std::string>();
  controller.recheck = vm.count("recheck") > 0 || !controller.file.empty();
  controller.profile = exporters::parse_profile(vm["controller-profile"].as<std::string>());
  exporters::FileRoles files;
  add_model_input(files, "MODEL", model_path, "QUERIES", query_path);
  if (!controller.file.empty()) files.xml_output("--controller", controller.file, controller.profile);
  files.check();

  auto model = load_checked_model(model_path, query_path);
  std::optional<int> number;
  if (vm.count("query")) number = vm["query"].as<int>();
  auto selected = select_queries(*model, number, model_path);
  if (!controller.file.empty()) {
    std::size_t control = 0;
    for (const auto* q : selected) control += lang::is_control_query(q->kind) ? 1 : 0;
    if (control != 1)
      throw models::InputError(
          {}, "--controller writes one controller: select one control: query with --query N (" +
                  std::to_string(control) + " selected)");
  }

  bool restrictions_checked = false;
  std::vector<Answer> answers;
  for (const auto* q : selected) {
    spdlog::info("query {}: {}", q->index + 1, models::one_line(q->formula));
    Answer answer;
    answer.query = q;
    const std::clock_t cpu_start = std::clock();
    try {
      if (lang::is_control_query(q->kind)) {
        if (!restrictions_checked) {
          game::check_game_restrictions(model->system);
          restrictions_checked = true;
        }
        answer = has_own_solver(q->kind)
                     ? answer_query_kind(model->system, *q, options, strategy_format, controller.recheck)
                     : solve_control(model->system, *q, options, strategy_format, controller);
      } else if (q->kind == lang::QueryKind::unsupported) {
        answer.status = "refused";
        answer.message = q->refusal;
        answer.error_line = models::Diagnostic{models::Severity::error, q->where, q->refusal}.format();
      } else {
        answer = check_plain(model->system, *q, options.solver.max_states, options.max_successors);
      }
    } catch (const solver::ModelError& e) {
      answer.status = "refused";
      answer.message = model_error_text(e);
      answer.error_line = model_error_diagnostic(e).format();
    } catch (const models::ResourceLimit& e) {
      answer.status = "limit";
      answer.message = with_limit_option(e.what(), e.kind());
    }
    answer.cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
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
    any_limit |= a.status == "limit" || a.controller_status == "failed" || a.controller_status == "limit";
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
