#pragma once
// The answer of a cooperative query (E<> control:) beyond its verdict: who
// can ensure the goal from the initial state, and per state where winning is
// guaranteed (the controller alone) and where it is only possible (the
// environment must help), with the strategy for both parts.

#include <string>

#include "gotiga/solver/game/cooperative.hpp"

namespace gotiga::report {

// "Winning is guaranteed ..." / "Winning is only possible ..." for the initial state.
std::string cooperative_verdict_text(const solver::game::SolvedCooperative& solved);
// JSON members (no braces): "guaranteed": bool, "possible": bool.
std::string cooperative_verdict_json(const solver::game::SolvedCooperative& solved);
// Per state: the guaranteed and the possible points, then the rules.
std::string cooperative_strategy_text(solver::game::SolvedCooperative& solved);
// {"states": [{"state", "guaranteed", "possible", "rules": [{"zone", "action", "player"}]}]}
std::string cooperative_strategy_json(solver::game::SolvedCooperative& solved);

}  // namespace gotiga::report
