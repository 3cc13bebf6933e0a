// synthesis::RunChecker on the time-optimal game's system (the synthesis
// game with gotiga_Time appended, solver/game/time_optimal.hpp): the fastest
// strategy's runs on the carrier bot pass the MTL and Golog checks, and the
// same runs corrupted are rejected (every step at time 0 violates Equation
// 10; a run without its first program step is no trace of the program).

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "gotiga/solver/game/time_optimal.hpp"
#include "gotiga/synthesis/run_checker.hpp"
#include "gotiga/synthesis/simulation.hpp"

namespace gotiga::synthesis {
namespace {

namespace game = solver::game;

Inputs carrier_bot() {
  const std::string dir = std::string(GOTIGA_SOURCE_DIR) + "/examples/carrier-bot/";
  Inputs in;
  in.program_file = dir + "program.golog";
  in.platform_files = {dir + "arm.xml"};
  in.constraints_file = dir + "constraints.mtl";
  return in;
}

TEST(FastestRunCheck, TheFastestRunsPassAndCorruptedOnesFail) {
  models::Diagnostics diagnostics;
  auto g = std::make_unique<Game>(build_game(carrier_bot(), diagnostics));
  std::unique_ptr<game::SolvedTimeOptimal> fastest = game::time_optimal_model(g->system(), g->objective());
  RunChecker checker(*g, fastest->system);
  game::solve_time_optimal(*fastest, g->objective());
  ASSERT_TRUE(fastest->winning);
  ASSERT_EQ(fastest->value, 12);
  solver::ZoneGraph& graph = *fastest->solved.graph;

  SimulationOptions options;
  options.runs = 5;
  options.seed = 3;
  options.max_steps = 1'000;
  options.keep_run = 1;
  const PlaySummary summary =
      play_strategy(graph, fastest->solved.objective, fastest->solved.result, &checker, options);
  EXPECT_EQ(summary.goal, options.runs);
  EXPECT_EQ(summary.failed_runs, 0u);
  EXPECT_GT(summary.positions, 0u);
  ASSERT_TRUE(summary.kept);
  ASSERT_TRUE(summary.kept->check);
  EXPECT_TRUE(summary.kept->check->ok());
  EXPECT_TRUE(summary.kept->check->program_checked);
  const game::PlayedRun& run = summary.kept->run;
  EXPECT_TRUE(checker.check(graph, run, true).ok());

  // Every step at time 0: the pick follows the uncalibrated start within 10.
  game::PlayedRun instant = run;
  for (auto& step : instant.steps) step.time = game::Rational{};
  instant.end_time = game::Rational{};
  const RunCheck at_zero = checker.check(graph, instant, true);
  EXPECT_FALSE(at_zero.ok());
  ASSERT_EQ(at_zero.violated.size(), 1u);
  EXPECT_EQ(at_zero.violated.front(), "no_uncalibrated_pick");
  EXPECT_TRUE(at_zero.program_trace_ok);

  // Without its first program step the actions are no trace of the program.
  game::PlayedRun skipped = run;
  for (auto it = skipped.steps.begin(); it != skipped.steps.end(); ++it)
    if (!checker.program_action(graph, it->target).empty() && !checker.is_observer_step(graph, *it)) {
      skipped.steps.erase(it);
      break;
    }
  ASSERT_EQ(skipped.steps.size() + 1, run.steps.size());
  const RunCheck dropped = checker.check(graph, skipped, true);
  EXPECT_FALSE(dropped.program_trace_ok);
  EXPECT_FALSE(dropped.ok());
}

TEST(FastestRunCheck, RefusesASystemThatIsNoExtension) {
  models::Diagnostics diagnostics;
  auto g = std::make_unique<Game>(build_game(carrier_bot(), diagnostics));
  models::language::CheckedSystem empty;  // none of the game's processes
  EXPECT_THROW(RunChecker(*g, empty), std::invalid_argument);
}

}  // namespace
}  // namespace gotiga::synthesis
