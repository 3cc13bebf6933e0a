#pragma once
// `gotiga solve`'s answer to one query: a control: query solved as a timed
// game (the plain game solver, or the kind's own solver: query_kinds.hpp), a
// plain query model-checked, an unsupported one refused; with the strategy
// and the controller's re-verification as requested. What is printed and the
// exit code are the caller's.

#include <string>

#include "gotiga/exporters/uppaal_xml.hpp"
#include "gotiga/models/language/checked_system.hpp"
#include "gotiga/report/query_answer.hpp"
#include "gotiga/solver/game/solve_query.hpp"

namespace gotiga::report {

struct AnswerRequest {
  solver::game::QueryOptions options;  // its max_states and max_successors also bound plain queries
  std::string strategy_format;         // "" (none), "text", "json" or "dot"
  bool recheck = false;                // build and re-verify the controller of a won game
  std::string controller_file;         // write the closed loop here (after a passed re-verification)
  exporters::Profile controller_profile = exporters::Profile::uppaal5;
};

// Model errors met while answering (solver::ModelError) make the answer
// "refused" with the error line; resource limits make it "limit" with
// limit_kind set. Throws models::InputError for a game the solver refuses
// (solver::game::check_game_restrictions).
QueryAnswer answer_query(const models::language::CheckedSystem& system,
                         const models::language::CheckedQuery& query, const AnswerRequest& request);

}  // namespace gotiga::report
