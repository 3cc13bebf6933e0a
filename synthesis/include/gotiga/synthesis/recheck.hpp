#pragma once
// The re-check of a synthesised controller that does not go through the
// game's objective (docs/controller.md, "The constraints, checked
// independently"). The closed loop plant || Controller contains the game's
// observers, which the strategy reads; a second, fresh set of observers for
// the same constraints is compiled with other names (prefix `chk_`) and the
// other observer shape (the chain of committed locations), composed onto the
// plant's templates only (the program and the platforms, not the game's
// observers nor the controller; the game's observers only wait until the
// fresh ones have judged a position), and the model checker checks one query
// derived from the semantics, not from the objective's text:
//   with a program:  A<> (program_final && settled && !(violated))
//   with a goal P:   A<> ((P) && settled && !(violated))
//   safety only:     A[] !(violated)
// over the fresh observers' `violated`/`settled` predicates. The violation
// bits are sticky, so the reachability form also says "no violation at or
// before that position", the position itself included.

#include <cstddef>

#include "gotiga/solver/game/controller.hpp"
#include "gotiga/synthesis/game.hpp"

namespace gotiga::synthesis {

// The fresh observers' names: nothing the game's observers (obs_, Obs_) or
// the controller (gotiga_) generate; build_game refuses inputs that
// use these prefixes.
inline const mtl2ta::ObserverNames fresh_observer_names{"chk_", "Chk_"};

// The closed loop with the fresh observers, and the query to check on it
// (as ClosedLoop::queries[0], checked by solver::game::recheck). Throws
// ControllerRefused if the closed loop is not the game's plant plus a
// controller, or the fresh observers do not compose.
solver::game::ClosedLoop closed_loop_with_fresh_observers(const Game& game,
                                                          const solver::game::ClosedLoop& loop);

// Builds that network and checks its query (a state limit of `max_states`,
// 0 for none).
solver::game::RecheckResult recheck_constraints(const Game& game, const solver::game::ClosedLoop& loop,
                                                std::size_t max_states);

}  // namespace gotiga::synthesis
