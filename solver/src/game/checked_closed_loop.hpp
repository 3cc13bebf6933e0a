#pragma once
// A closed loop together with the type-checked system of its network, as
// build_controller checked it (it refuses a closed loop that does not
// type-check). verify_controller re-checks the loop it has just built, so it
// reuses that system instead of type-checking the same network again.

#include <memory>

#include "gotiga/models/language/checked_system.hpp"
#include "gotiga/solver/game/controller.hpp"

namespace gotiga::solver::game {

struct CheckedClosedLoop {
  ClosedLoop loop;
  // A copy of loop.network as built: `system` refers to it, and it does not
  // move when `loop` does.
  std::shared_ptr<const models::Network> network;
  std::shared_ptr<models::language::CheckedSystem> system;  // compiling the queries adds to it
};

CheckedClosedLoop build_checked_controller(ZoneGraph& graph, const GameResult& result,
                                           const Strategy& strategy, const Objective& objective,
                                           const ControllerOptions& options);

// recheck(loop, options) with `system` the type-checked loop.network.
RecheckResult recheck_checked(const ClosedLoop& loop, models::language::CheckedSystem& system,
                              const RecheckOptions& options);

}  // namespace gotiga::solver::game
