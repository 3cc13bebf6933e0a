#pragma once
// The answer of a Büchi query (control: A[] A<> q) beyond its verdict: how
// time divergence was required, and the winning states.

#include <string>

#include "gotiga/solver/game/buchi.hpp"

namespace gotiga::report {

// One line saying that time must diverge and how (the tick observer).
std::string buchi_verdict_text(const solver::game::SolvedBuchi& solved);
// JSON members (no braces): "divergence": "...", "fixpoint_rounds": N.
std::string buchi_verdict_json(const solver::game::SolvedBuchi& solved);
// Per state (the observer's location and clock gotiga_tick included): where
// the controller wins.
std::string buchi_winning_text(solver::game::SolvedBuchi& solved);
// {"winning": [{"state", "zone"}]}
std::string buchi_winning_json(solver::game::SolvedBuchi& solved);

}  // namespace gotiga::report
