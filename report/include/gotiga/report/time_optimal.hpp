#pragma once
// The answer of a time-optimal query (control_t*(u, g): A<> q): the verdict,
// the optimal time and whether it is attained, in text and JSON, and the
// strategy of the bounded game that achieves it.

#include <optional>
#include <string>

#include "gotiga/report/query_answer.hpp"
#include "gotiga/report/synthesis_strategy.hpp"
#include "gotiga/solver/game/strategy_player.hpp"
#include "gotiga/solver/game/time_optimal.hpp"

namespace gotiga::report {

// One paragraph: "Optimal time: 5 (attained ...)" or why there is none.
std::string optimal_time_text(const solver::game::SolvedTimeOptimal& solved);
// JSON members (no braces): "optimal_time": {"value": N, "attained": B} (null
// if q cannot be forced), "time_bound": u or null, "bounded_games": n.
std::string optimal_time_json(const solver::game::SolvedTimeOptimal& solved);

// The fastest controller of a synthesis game: one line, "fastest     ..." (the least worst-case
// completion time of the program), and the JSON member "fastest": {"value":
// N, "attained": B} (null if there is none: no controller, or a limit).
std::string completion_time_text(const solver::game::SolvedTimeOptimal& solved);
std::string completion_time_json(const solver::game::SolvedTimeOptimal& solved);

// The fastest controller's strategy as text or json: the time-optimal game's strategy in
// verifytga's shape (every state, the clock gotiga_Time.gotiga_time in the
// zones; the per-program-step table reads the synthesis game's own system).
ReadableStrategy fastest_strategy(solver::ZoneGraph& graph, const solver::game::Strategy& strategy,
                                  const std::string& format);

// After playing the fastest strategy: the optimal time and the latest instant at which a
// run reached the goal (the runs' goal includes the bound, so a run that
// exceeds it already failed).
std::string fastest_play_text(const solver::game::SolvedTimeOptimal& solved,
                              const std::optional<solver::game::Rational>& latest_goal);

// The whole answer of `query` (status, states, the paragraphs above and, for
// a non-empty `strategy_format` (text, json, dot), the strategy of the last
// bounded game: the controller's when won, else the environment's).
QueryAnswer time_optimal_answer(const models::language::CheckedQuery& query,
                                solver::game::SolvedTimeOptimal& solved, const std::string& strategy_format);

}  // namespace gotiga::report
