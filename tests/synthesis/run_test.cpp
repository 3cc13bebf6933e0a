// synthesis::run, linked directly: one solve of a built game and what the
// request asks for, on a won, a lost and an undecided game.

#include "gotiga/synthesis/run.hpp"

#include <gtest/gtest.h>

namespace gotiga::synthesis {
namespace {

namespace game = solver::game;
using Status = game::VerifiedController::Status;

const std::string examples = std::string(GOTIGA_SOURCE_DIR) + "/examples/";

Game build(const std::string& arm, bool deadline) {
  Inputs in;
  in.program_file = examples + "carrier-bot/program.golog";
  in.platform_files = {examples + arm};
  if (deadline) in.platform_files.push_back(examples + "carrier-bot-deadline/watchdog.xml");
  in.constraints_file = examples + (deadline ? "carrier-bot-deadline" : "carrier-bot") + "/constraints.mtl";
  models::Diagnostics diagnostics;
  return build_game(in, diagnostics);
}

TEST(SynthesisRun, AWonGameHasAVerifiedControllerAndAnExactVerdict) {
  Game g = build("carrier-bot/arm.xml", false);
  Request request;
  request.controller = true;
  const Outcome outcome = run(g, request);
  ASSERT_FALSE(outcome.solved.result.limit);
  EXPECT_TRUE(outcome.solved.result.winning);
  ASSERT_TRUE(outcome.strategy);  // the controller comes with its strategy
  EXPECT_EQ(outcome.strategy->player, game::Strategy::Player::controller);
  ASSERT_TRUE(outcome.controller);
  EXPECT_EQ(outcome.controller->status, Status::passed);
  // The constraints were re-checked through fresh observers too.
  ASSERT_TRUE(outcome.controller->independent);
  EXPECT_TRUE(outcome.controller->independent->passed());
  ASSERT_TRUE(outcome.exactness);
  EXPECT_TRUE(outcome.exactness->verdict_is_final(true));
}

TEST(SynthesisRun, ALostGameHasTheEnvironmentsStrategyAndNoController) {
  // The slow arm cannot finish before the watchdog's deadline.
  Game g = build("carrier-bot-slow-arm/arm.xml", true);
  Request request;
  request.strategy = true;
  request.controller = true;
  const Outcome outcome = run(g, request);
  ASSERT_FALSE(outcome.solved.result.limit);
  EXPECT_FALSE(outcome.solved.result.winning);
  ASSERT_TRUE(outcome.strategy);
  EXPECT_EQ(outcome.strategy->player, game::Strategy::Player::environment);
  ASSERT_TRUE(outcome.controller);
  EXPECT_EQ(outcome.controller->status, Status::none);
  ASSERT_TRUE(outcome.exactness);
  EXPECT_EQ(outcome.exactness->verdict_is_final(false),
            outcome.exactness->status == Exactness::Status::exact);
}

TEST(SynthesisRun, OnlyWhatIsRequestedIsComputed) {
  Game g = build("carrier-bot/arm.xml", false);
  const Outcome outcome = run(g, Request{});
  EXPECT_TRUE(outcome.solved.result.winning);
  EXPECT_FALSE(outcome.strategy);
  EXPECT_FALSE(outcome.controller);
  EXPECT_TRUE(outcome.exactness);
}

TEST(SynthesisRun, AStateLimitLeavesTheGameUndecided) {
  Game g = build("carrier-bot/arm.xml", false);
  Request request;
  request.options.solver.max_states = 5;
  request.controller = true;
  const Outcome outcome = run(g, request);
  ASSERT_TRUE(outcome.solved.result.limit);
  EXPECT_FALSE(outcome.strategy);
  EXPECT_FALSE(outcome.controller);
  EXPECT_FALSE(outcome.exactness);
}

}  // namespace
}  // namespace gotiga::synthesis
