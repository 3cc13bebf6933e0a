#pragma once
// The controller of a won game, built and re-verified (docs/controller.md):
// the closed loop plant || controller is model-checked against the
// objective, and the encodings the re-check judges are tried in turn (the
// moves taken early at open starts dropped where they close a zero-time
// cycle; strict invariants where the strategy must act inside an open time
// interval, or where a take piece waited through to a later rule leaves a
// failure). A further, independent check of the closed loop may follow
// (synthesis: the constraints through fresh observers).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gotiga/solver/game/controller.hpp"

namespace gotiga::solver::game {

using IndependentCheck = std::function<RecheckResult(const ClosedLoop&)>;

struct VerifiedController {
  enum class Status {
    none,     // the game is lost: no controller
    refused,  // the strategy cannot be encoded (see `refusal`, or last().reason)
    passed,
    failed,  // a bug of gotiga's, never a verdict
    limit    // undecided: a re-check reached its state limit
  };
  Status status = Status::none;
  std::string refusal;  // why building the controller was refused (ControllerRefused)
  ClosedLoop loop;
  RecheckResult recheck;                     // of the closed loop against the objective
  std::optional<RecheckResult> independent;  // run when `recheck` passed and a check was given
  double export_seconds = 0;                 // building the first closed loop
  std::vector<std::string> rebuilds;         // the other encodings tried, and why (for the log)

  // The result that decided the status: the independent check's if it ran.
  [[nodiscard]] const RecheckResult& last() const { return independent ? *independent : recheck; }
  // A passed controller that a UPPAAL file can hold (no strict invariants).
  [[nodiscard]] bool writable() const { return status == Status::passed && loop.strict_invariants.empty(); }
};

// Builds and re-verifies the controller of `strategy` (extract_strategy of
// `result`, solved on `graph` against `objective`).
VerifiedController verify_controller(ZoneGraph& graph, const GameResult& result, const Strategy& strategy,
                                     const Objective& objective, const RecheckOptions& options,
                                     const IndependentCheck& independent_check = {});

}  // namespace gotiga::solver::game
