#pragma once
// `gotiga solve` (report/solve_answer.hpp) for the query kinds beyond the plain control: games
// (cooperative E<> control:, ...): each solved by its own solver and
// reported in the same QueryAnswer as the others.

#include <string>

#include "gotiga/models/language/checked_system.hpp"
#include "gotiga/report/query_answer.hpp"
#include "gotiga/solver/game/solve_query.hpp"

namespace gotiga::report {

// Whether `kind` is answered by answer_query_kind (not by the plain game solver).
bool has_own_solver(models::language::QueryKind kind);

// The answer of a query with has_own_solver(query.kind). `strategy_format`:
// "" (none), "text" or "json" (these solvers draw no dot); `recheck`: the
// controller's re-check was asked for (it is refused).
QueryAnswer answer_query_kind(const models::language::CheckedSystem& system,
                              const models::language::CheckedQuery& query, solver::game::QueryOptions options,
                              const std::string& strategy_format, bool recheck);

}  // namespace gotiga::report
