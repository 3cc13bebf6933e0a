#pragma once
// The part of a synthesis game's strategy a user reads: the plant states.
// The observers' zero-time bookkeeping states and the states where a
// constraint is already violated (lost whatever happens next) are left out
// (report/synthesis_strategy.hpp prints what is left in the user's terms).

#include <cstddef>

#include "gotiga/solver/game/strategy.hpp"
#include "gotiga/synthesis/game.hpp"

namespace gotiga::synthesis {

// The strategy without those states, within the invariants; `omitted`
// counts the states left out.
solver::game::Strategy plant_states_only(solver::ZoneGraph& graph, const Game& game,
                                         const solver::game::Strategy& strategy, std::size_t& omitted);

}  // namespace gotiga::synthesis
