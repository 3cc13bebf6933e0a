#include "gotiga/report/solve_answer.hpp"

#include <chrono>
#include <ctime>

#include "gotiga/models/stopwatch.hpp"
#include "gotiga/report/controller.hpp"
#include "gotiga/report/diagnostics.hpp"
#include "gotiga/report/query_kinds.hpp"
#include "gotiga/report/solve_counter_play.hpp"
#include "gotiga/report/strategy.hpp"
#include "gotiga/report/verification.hpp"
#include "gotiga/solver/checker/model_checker.hpp"
#include "gotiga/solver/game/strategy.hpp"

namespace gotiga::report {

namespace lang = models::language;
namespace game = solver::game;

namespace {

QueryAnswer solve_control(const lang::CheckedSystem& system, const lang::CheckedQuery& query,
                          const AnswerRequest& request) {
  QueryAnswer answer;
  answer.query = &query;
  const auto start = std::chrono::steady_clock::now();
  const game::SolvedQuery solved = game::solve_query(system, query, request.options);
  const game::GameResult& result = solved.result;
  answer.states = result.states;
  if (result.limit) {
    answer.status = "limit";
    answer.message = result.limit->message;
    answer.limit_kind = result.limit->kind;
    answer.seconds = models::seconds_since(start);
    return answer;
  }
  solver::ZoneGraph& graph = *solved.graph;
  const std::string& strategy_format = request.strategy_format;
  answer.status = result.winning ? "satisfied" : "not_satisfied";
  if (!result.winning) {
    // Why there is no controller: one confirmed play of the environment's counter-strategy.
    const SolveLossExplanation loss = explain_lost_query(graph, solved.objective, result);
    answer.detail_text = solve_loss_text(loss);
    answer.detail_json = solve_loss_json(loss);
    if (loss.refuted) {
      answer.internal_error = true;
      answer.error_line = "error: internal error: " + loss.unconfirmed;
    }
  }
  if (!strategy_format.empty() || request.recheck) {
    game::Strategy strategy = game::extract_strategy(graph, result);
    if (strategy_format == "text") answer.strategy_text = strategy_text(graph, strategy);
    if (strategy_format == "dot") answer.strategy_text = strategy_dot(graph, strategy);
    if (!strategy_format.empty()) answer.strategy_json = strategy_json(graph, strategy);
    if (request.recheck) {
      game::RecheckOptions options;
      options.max_states = request.options.solver.max_states;
      ControllerReport report =
          write_controller(game::verify_controller(graph, result, strategy, solved.objective, options),
                           request.controller_file, request.controller_profile);
      answer.controller_status = std::move(report.status);
      answer.controller_message = std::move(report.text);
      answer.controller_json = std::move(report.json);
      answer.controller_log = std::move(report.log);
    }
  }
  answer.seconds = models::seconds_since(start);
  return answer;
}

QueryAnswer check_plain(const lang::CheckedSystem& system, const lang::CheckedQuery& query,
                        const game::QueryOptions& game_options) {
  QueryAnswer answer;
  answer.query = &query;
  solver::CheckOptions options;
  options.max_states = game_options.solver.max_states;
  options.max_successors = game_options.max_successors;
  solver::CheckResult result = solver::check_query(system, query, options);
  answer.states = result.statistics.stored;
  answer.seconds = result.statistics.seconds;
  answer.status = verdict_status(result.verdict);
  if (result.limit) {
    answer.message = result.limit->message;
    answer.limit_kind = result.limit->kind;
  }
  return answer;
}

}  // namespace

QueryAnswer answer_query(const lang::CheckedSystem& system, const lang::CheckedQuery& query,
                         const AnswerRequest& request) {
  QueryAnswer answer;
  answer.query = &query;
  const std::clock_t cpu_start = std::clock();
  try {
    if (lang::is_control_query(query.kind)) {
      game::check_game_restrictions(system);
      answer = has_own_solver(query.kind) ? answer_query_kind(system, query, request.options,
                                                              request.strategy_format, request.recheck)
                                          : solve_control(system, query, request);
    } else if (query.kind == lang::QueryKind::unsupported) {
      answer.status = "refused";
      answer.message = query.refusal;
      answer.error_line = models::Diagnostic{models::Severity::error, query.where, query.refusal}.format();
    } else {
      answer = check_plain(system, query, request.options);
    }
  } catch (const solver::ModelError& e) {
    answer.status = "refused";
    answer.message = model_error_text(e);
    answer.error_line = model_error_diagnostic(e).format();
  } catch (const models::ResourceLimit& e) {
    answer.status = "limit";
    answer.message = e.what();
    answer.limit_kind = e.kind();
  }
  answer.cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return answer;
}

}  // namespace gotiga::report
