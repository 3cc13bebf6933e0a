#pragma once
// One synthesis run on a built game: the timed game solved against the
// game's objective, then what the request asks for (the strategy, the
// controller built and re-verified, the constraints through fresh observers
// included), and whether the verdict is exact despite bounded obligations.
// What is printed or written is the caller's.

#include <optional>

#include "gotiga/solver/game/solve_query.hpp"
#include "gotiga/solver/game/strategy.hpp"
#include "gotiga/solver/game/verified_controller.hpp"
#include "gotiga/synthesis/exactness.hpp"
#include "gotiga/synthesis/game.hpp"
#include "gotiga/synthesis/loss_explanation.hpp"

namespace gotiga::synthesis {

struct Request {
  solver::game::QueryOptions options;  // its max_states also bounds the re-checks
  bool strategy = false;               // extract the strategy (the environment's if the game is lost)
  bool controller = false;             // build and re-verify the controller (implies the strategy)
  bool explain_loss = false;           // a lost game: a confirmed counter-play (loss_explanation.hpp)
};

// When the solve met a limit (solved.result.limit) the game is undecided and
// nothing else is computed.
struct Outcome {
  solver::game::SolvedQuery solved;
  std::optional<solver::game::Strategy> strategy;
  std::optional<solver::game::VerifiedController> controller;
  std::optional<Exactness> exactness;
  std::optional<LossExplanation> loss;  // explain_loss and the game is lost
};

// The game must outlive the outcome (the zone graph refers to it);
// check_game_restrictions is the caller's. Throws what solve_query throws.
Outcome run(Game& game, const Request& request);

}  // namespace gotiga::synthesis
