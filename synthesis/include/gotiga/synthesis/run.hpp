#pragma once
// One synthesis run on a built game: the timed game solved against the
// game's objective, then what the request asks for (the strategy, the
// controller built and re-verified, the constraints through fresh observers
// included), and whether the verdict is exact despite bounded obligations.
// What is printed or written is the caller's.

#include <memory>
#include <optional>

#include "gotiga/solver/game/solve_query.hpp"
#include "gotiga/solver/game/strategy.hpp"
#include "gotiga/solver/game/time_optimal.hpp"
#include "gotiga/solver/game/verified_controller.hpp"
#include "gotiga/synthesis/exactness.hpp"
#include "gotiga/synthesis/game.hpp"
#include "gotiga/synthesis/loss_explanation.hpp"

namespace gotiga::synthesis {

struct Request {
  solver::game::QueryOptions options;  // its max_states also bounds the re-checks
  bool strategy = false;               // extract the strategy (the environment's if the game is lost)
  bool controller = false;             // build and re-verify the controller (implies the strategy)
  // Also solve the time-optimal game (the least worst-case completion time,
  // docs/synthesis.md); the strategy is then its strategy. Not with `controller`.
  bool fastest = false;
  bool explain_loss = false;  // a lost game: a confirmed counter-play (loss_explanation.hpp)
};

// When the solve met a limit (solved.result.limit) the game is undecided and
// nothing else is computed.
struct Outcome {
  solver::game::SolvedQuery solved;
  std::optional<solver::game::Strategy> strategy;
  std::optional<solver::game::VerifiedController> controller;
  std::optional<Exactness> exactness;
  // Request::fastest: the time-optimal game (a limit there is in fastest->limit).
  std::unique_ptr<solver::game::SolvedTimeOptimal> fastest;
  std::optional<LossExplanation> loss;  // explain_loss and the game is lost

  // The graph `strategy` refers to: the time-optimal game's when it was won.
  [[nodiscard]] solver::ZoneGraph& strategy_graph() const;
};

// The game must outlive the outcome (the zone graph refers to it);
// check_game_restrictions is the caller's. Throws what solve_query throws,
// and models::InputError for `fastest` with a safety objective or with `controller`.
Outcome run(Game& game, const Request& request);

}  // namespace gotiga::synthesis
