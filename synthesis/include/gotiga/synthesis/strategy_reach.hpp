#pragma once
// The states of a strategy that a play following it can reach from the
// initial state: the strategy's own moves, and every move of the other
// player that is enabled somewhere in the region where the strategy has a
// rule (its waiting included). Discrete states are followed, zones only
// decide whether a move is enabled there, so the set is an
// over-approximation of the states that concrete plays reach: a state left
// out is never reached. Printed strategies list only these.

#include <cstddef>

#include "gotiga/solver/game/strategy.hpp"

namespace gotiga::synthesis {

// `strategy` without the states no play following it reaches; `omitted`
// counts them.
solver::game::Strategy reachable_states_only(solver::ZoneGraph& graph, const solver::game::Strategy& strategy,
                                             std::size_t& omitted);

}  // namespace gotiga::synthesis
