#include "gotiga/cli/query_kinds.hpp"

#include "gotiga/cli/game_options.hpp"
#include "gotiga/cli/limit_options.hpp"
#include "gotiga/models/diagnostics.hpp"
#include "gotiga/report/buchi.hpp"
#include "gotiga/report/cooperative.hpp"
#include "gotiga/report/time_optimal.hpp"

namespace gotiga::cli {

namespace lang = models::language;
namespace game = solver::game;

bool has_own_solver(lang::QueryKind kind) {
  return lang::is_cooperative_query(kind) || kind == lang::QueryKind::control_buchi ||
         kind == lang::QueryKind::control_time_optimal;
}

namespace {

report::QueryAnswer answer_cooperative(const lang::CheckedSystem& system, const lang::CheckedQuery& query,
                                       game::QueryOptions options, const std::string& strategy_format,
                                       bool recheck) {
  if (strategy_format == "dot")
    throw models::InputError(query.where,
                             "--strategy dot is not available for cooperative queries (E<> "
                             "control:); use text or json");
  report::QueryAnswer answer;
  answer.query = &query;
  game::SolvedCooperative solved = [&] {
    const SolveProgress progress(options, true);
    return game::solve_cooperative(system, query, options);
  }();
  answer.states = solved.states;
  answer.seconds = solved.seconds;
  if (solved.limit) {
    answer.status = "limit";
    answer.message = with_limit_option(solved.limit->message, solved.limit->kind);
    return answer;
  }
  answer.status = solved.possible ? "satisfied" : "not_satisfied";
  answer.detail_text = report::cooperative_verdict_text(solved);
  answer.detail_json = report::cooperative_verdict_json(solved);
  if (strategy_format == "text") answer.strategy_text = report::cooperative_strategy_text(solved);
  if (!strategy_format.empty()) answer.strategy_json = report::cooperative_strategy_json(solved);
  if (recheck) {
    answer.controller_status = "refused";
    answer.controller_message =
        "a cooperative query (E<> control:) has no controller to re-check: it may rely on the environment's "
        "help";
  }
  answer.seconds = solved.seconds;
  return answer;
}

report::QueryAnswer answer_buchi(const lang::CheckedSystem& system, const lang::CheckedQuery& query,
                                 game::QueryOptions options, const std::string& strategy_format,
                                 bool recheck) {
  if (strategy_format == "dot")
    throw models::InputError(query.where,
                             "--strategy dot is not available for Büchi queries; use text or json");
  report::QueryAnswer answer;
  answer.query = &query;
  const std::unique_ptr<game::SolvedBuchi> solved = [&] {
    const SolveProgress progress(options, true);
    return game::solve_buchi(system, query, options);
  }();
  answer.states = solved->states;
  answer.seconds = solved->seconds;
  if (solved->limit) {
    answer.status = "limit";
    answer.message = with_limit_option(solved->limit->message, solved->limit->kind);
    return answer;
  }
  answer.status = solved->winning ? "satisfied" : "not_satisfied";
  answer.detail_text = report::buchi_verdict_text(*solved);
  answer.detail_json = report::buchi_verdict_json(*solved);
  if (strategy_format == "text") answer.strategy_text = report::buchi_winning_text(*solved);
  if (!strategy_format.empty()) answer.strategy_json = report::buchi_winning_json(*solved);
  if (recheck) {
    answer.controller_status = "refused";
    answer.controller_message = "the controller export and its re-check do not handle Büchi objectives yet";
  }
  answer.seconds = solved->seconds;
  return answer;
}

}  // namespace

report::QueryAnswer answer_query_kind(const lang::CheckedSystem& system, const lang::CheckedQuery& query,
                                      game::QueryOptions options, const std::string& strategy_format,
                                      bool recheck) {
  if (query.kind == lang::QueryKind::control_time_optimal) {
    const auto solved = [&] {
      const SolveProgress progress(options, true);
      return game::solve_time_optimal(system, query, options);
    }();
    report::QueryAnswer answer = report::time_optimal_answer(query, *solved, strategy_format);
    if (solved->limit) answer.message = with_limit_option(answer.message, solved->limit->kind);
    if (recheck) {
      answer.controller_status = "refused";
      answer.controller_message =
          "the controller export and its re-check do not handle time-optimal queries yet";
    }
    return answer;
  }
  if (query.kind == lang::QueryKind::control_buchi)
    return answer_buchi(system, query, std::move(options), strategy_format, recheck);
  return answer_cooperative(system, query, std::move(options), strategy_format, recheck);
}

}  // namespace gotiga::cli
