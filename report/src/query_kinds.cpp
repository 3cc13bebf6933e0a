#include "gotiga/report/query_kinds.hpp"

#include "gotiga/models/diagnostics.hpp"
#include "gotiga/report/buchi.hpp"
#include "gotiga/report/cooperative.hpp"
#include "gotiga/report/time_optimal.hpp"
#include "gotiga/solver/game/time_optimal.hpp"

namespace gotiga::report {

namespace lang = models::language;
namespace game = solver::game;

bool has_own_solver(lang::QueryKind kind) {
  return lang::is_cooperative_query(kind) || kind == lang::QueryKind::control_buchi ||
         kind == lang::QueryKind::control_time_optimal;
}

namespace {

QueryAnswer answer_cooperative(const lang::CheckedSystem& system, const lang::CheckedQuery& query,
                               game::QueryOptions options, const std::string& strategy_format, bool recheck) {
  QueryAnswer answer;
  answer.query = &query;
  game::SolvedCooperative solved = game::solve_cooperative(system, query, options);
  answer.states = solved.states;
  answer.seconds = solved.seconds;
  if (solved.limit) {
    answer.status = "limit";
    answer.message = solved.limit->message;
    answer.limit_kind = solved.limit->kind;
    return answer;
  }
  answer.status = solved.possible ? "satisfied" : "not_satisfied";
  answer.detail_text = cooperative_verdict_text(solved);
  answer.detail_json = cooperative_verdict_json(solved);
  if (strategy_format == "text") answer.strategy_text = cooperative_strategy_text(solved);
  if (!strategy_format.empty()) answer.strategy_json = cooperative_strategy_json(solved);
  if (recheck) {
    answer.controller_status = "refused";
    answer.controller_message =
        "a cooperative query (E<> control:) has no controller to re-check: it may rely on the environment's "
        "help";
  }
  answer.seconds = solved.seconds;
  return answer;
}

QueryAnswer answer_buchi(const lang::CheckedSystem& system, const lang::CheckedQuery& query,
                         game::QueryOptions options, const std::string& strategy_format, bool recheck) {
  QueryAnswer answer;
  answer.query = &query;
  const std::unique_ptr<game::SolvedBuchi> solved = game::solve_buchi(system, query, options);
  answer.states = solved->states;
  answer.seconds = solved->seconds;
  if (solved->limit) {
    answer.status = "limit";
    answer.message = solved->limit->message;
    answer.limit_kind = solved->limit->kind;
    return answer;
  }
  answer.status = solved->winning ? "satisfied" : "not_satisfied";
  answer.detail_text = buchi_verdict_text(*solved);
  answer.detail_json = buchi_verdict_json(*solved);
  if (strategy_format == "text") answer.strategy_text = buchi_winning_text(*solved);
  if (!strategy_format.empty()) answer.strategy_json = buchi_winning_json(*solved);
  if (recheck) {
    answer.controller_status = "refused";
    answer.controller_message = "the controller export and its re-check do not handle Büchi objectives yet";
  }
  answer.seconds = solved->seconds;
  return answer;
}

}  // namespace

QueryAnswer answer_query_kind(const lang::CheckedSystem& system, const lang::CheckedQuery& query,
                              game::QueryOptions options, const std::string& strategy_format, bool recheck) {
  if (query.kind == lang::QueryKind::control_time_optimal) {
    const auto solved = game::solve_time_optimal(system, query, options);
    QueryAnswer answer = time_optimal_answer(query, *solved, strategy_format);
    if (solved->limit) answer.limit_kind = solved->limit->kind;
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

}  // namespace gotiga::report
