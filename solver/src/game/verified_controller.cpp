#include "gotiga/solver/game/verified_controller.hpp"

#include "checked_closed_loop.hpp"
#include "gotiga/models/stopwatch.hpp"

namespace gotiga::solver::game {

VerifiedController verify_controller(ZoneGraph& graph, const GameResult& result, const Strategy& strategy,
                                     const Objective& objective, const RecheckOptions& options,
                                     const IndependentCheck& independent_check) {
  VerifiedController answer;
  if (!result.winning) return answer;
  const auto export_start = std::chrono::steady_clock::now();
  // Each closed loop is type-checked once, by build_checked_controller; the
  // recheck uses that checked system.
  CheckedClosedLoop built;
  try {
    built = build_checked_controller(graph, result, strategy, objective, {});
  } catch (const ControllerRefused& e) {
    answer.status = VerifiedController::Status::refused;
    answer.refusal = e.what();
    return answer;
  }
  answer.export_seconds = models::seconds_since(export_start);
  // A rebuild is export time too (the strict-invariant variants).
  auto rebuild_and_recheck = [&](const ControllerOptions& variant) {
    const auto rebuild_start = std::chrono::steady_clock::now();
    built = build_checked_controller(graph, result, strategy, objective, variant);
    answer.export_seconds += models::seconds_since(rebuild_start);
    return recheck_checked(built.loop, *built.system, options);
  };
  RecheckResult& r = answer.recheck;
  r = recheck_checked(built.loop, *built.system, options);
  // The recheck judges every encoding: where the moves taken early at open
  // starts close a zero-time cycle, build without them; where the strategy
  // must act inside an open time interval, re-verify the closed loop with
  // strict invariants (only a file cannot have them).
  using Status = RecheckResult::Status;
  ControllerOptions variant;
  if (r.status == Status::failed || r.status == Status::refused) {
    variant.take_at_open_starts = false;
    answer.rebuilds.push_back("rebuilt without moves taken early at open starts (" + r.reason + ")");
    r = rebuild_and_recheck(variant);
  }
  if (r.status == Status::refused) {
    variant.strict_invariants = true;
    answer.rebuilds.push_back("rebuilt with strict invariants (" + r.reason + ")");
    r = rebuild_and_recheck(variant);
  }
  // A failure left: the closed loop may still let time run through a take
  // piece to a later rule (a run the strategy does not have, which can close
  // a cycle). Force those moves before their strict bounds; the result
  // follows the layered strategy exactly, and its recheck is the witness.
  if (r.status == Status::failed) {
    variant.strict_invariants = true;
    variant.strict_take_deadlines = true;
    answer.rebuilds.push_back("rebuilt with strict invariants at the deadlines of moves in open intervals (" +
                              r.reason + ")");
    r = rebuild_and_recheck(variant);
  }
  answer.loop = std::move(built.loop);
  if (r.passed() && independent_check) {
    try {
      answer.independent = independent_check(answer.loop);
    } catch (const ControllerRefused& e) {
      answer.independent.emplace();
      answer.independent->reason = e.what();
    }
  }
  const RecheckResult& last = answer.last();
  answer.status = last.passed()                          ? VerifiedController::Status::passed
                  : last.status == Status::limit_reached ? VerifiedController::Status::limit
                  : last.status == Status::refused       ? VerifiedController::Status::refused
                                                         : VerifiedController::Status::failed;
  return answer;
}

}  // namespace gotiga::solver::game
