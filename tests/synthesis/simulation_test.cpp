// synthesis::play_strategy and play_counter_strategy (synthesis/simulation.hpp)
// on the carrier bot with a deadline (won) and with the slow arm (lost): the
// counts add up over the runs, the kept run is run number K of the same
// seeded sequence (its steps summed over every K give the summary's), and
// with a run checker every run is checked.

#include "gotiga/synthesis/simulation.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "gotiga/solver/game/solve_query.hpp"

namespace gotiga::synthesis {
namespace {

namespace game = solver::game;

const std::string examples = std::string(GOTIGA_SOURCE_DIR) + "/examples/";

Inputs deadline(const std::string& arm) {
  Inputs in;
  in.program_file = examples + "carrier-bot/program.golog";
  in.platform_files = {examples + arm, examples + "carrier-bot-deadline/watchdog.xml"};
  in.constraints_file = examples + "carrier-bot-deadline/constraints.mtl";
  return in;
}

// A solved game with its run checker (compiled before the zone graph).
struct Solved {
  std::unique_ptr<Game> game;
  std::unique_ptr<RunChecker> checker;
  game::SolvedQuery solved;
};

Solved solve(const Inputs& inputs) {
  Solved s;
  models::Diagnostics diagnostics;
  s.game = std::make_unique<Game>(build_game(inputs, diagnostics));
  s.checker = std::make_unique<RunChecker>(*s.game);
  s.solved = game::solve_query(s.game->system(), s.game->objective());
  return s;
}

SimulationOptions options(std::size_t runs, std::optional<std::size_t> keep = std::nullopt) {
  SimulationOptions o;
  o.runs = runs;
  o.seed = 7;
  o.max_steps = 1'000;
  o.keep_run = keep;
  return o;
}

constexpr std::size_t runs = 5;

TEST(PlayStrategy, AWonGameCountsEveryRunAndKeepsRunK) {
  Solved s = solve(deadline("carrier-bot/arm.xml"));
  ASSERT_TRUE(s.solved.result.winning);
  auto play = [&](SimulationOptions o, RunChecker* checker) {
    return play_strategy(*s.solved.graph, s.solved.objective, s.solved.result, checker, o);
  };
  const PlaySummary all = play(options(runs), s.checker.get());
  EXPECT_EQ(all.runs, runs);
  EXPECT_EQ(all.goal, runs);
  EXPECT_EQ(all.safe, 0u);
  EXPECT_EQ(all.failed_runs, 0u);
  EXPECT_TRUE(all.objective_failures.empty());
  EXPECT_EQ(all.not_a_trace, 0u);
  EXPECT_EQ(all.fluent_mismatch, 0u);
  EXPECT_FALSE(all.kept);
  EXPECT_FALSE(all.first_failure);
  EXPECT_GT(all.steps, 0u);
  EXPECT_GE(all.environment_moves, runs);  // at least the environment's end of every drive

  std::size_t steps = 0, positions = 0;
  for (std::size_t k = 1; k <= runs; ++k) {
    const PlaySummary one = play(options(runs, k), s.checker.get());
    ASSERT_TRUE(one.kept) << k;
    EXPECT_EQ(one.kept->index, k - 1);
    EXPECT_EQ(one.kept->run.outcome, game::RunOutcome::goal_reached);
    ASSERT_TRUE(one.kept->check);
    EXPECT_TRUE(one.kept->check->ok());
    EXPECT_FALSE(one.kept->failed());
    EXPECT_EQ(one.steps, all.steps) << "keeping a run changed the runs";
    steps += one.kept->run.steps.size();
    positions += one.kept->check->word.size();
  }
  EXPECT_EQ(steps, all.steps);
  EXPECT_EQ(positions, all.positions);

  // Run K does not depend on how many runs follow it.
  const PlaySummary shorter = play(options(2, 2), s.checker.get());
  const PlaySummary longer = play(options(runs, 2), s.checker.get());
  ASSERT_TRUE(shorter.kept && longer.kept);
  EXPECT_EQ(shorter.kept->run.steps.size(), longer.kept->run.steps.size());
  EXPECT_EQ(shorter.kept->run.end_time, longer.kept->run.end_time);

  // Without a run checker: the same runs, nothing checked.
  const PlaySummary unchecked = play(options(runs, 1), nullptr);
  EXPECT_EQ(unchecked.steps, all.steps);
  EXPECT_EQ(unchecked.positions, 0u);
  ASSERT_TRUE(unchecked.kept);
  EXPECT_FALSE(unchecked.kept->check);
}

TEST(PlayCounterStrategy, ALostGameKeepsTheControllerFromWinningInEveryRun) {
  Solved s = solve(deadline("carrier-bot-slow-arm/arm.xml"));
  ASSERT_FALSE(s.solved.result.winning);
  auto play = [&](SimulationOptions o, RunChecker* checker) {
    return play_counter_strategy(*s.solved.graph, s.solved.objective, s.solved.result, checker, o);
  };
  const CounterPlaySummary all = play(options(runs), s.checker.get());
  EXPECT_EQ(all.runs, runs);
  EXPECT_EQ(all.refuted, 0u);
  EXPECT_FALSE(all.first_refutation);
  EXPECT_EQ(all.violated + all.goal_not_reached + all.zeno, runs);
  EXPECT_FALSE(all.kept);

  std::size_t steps = 0, positions = 0, violated = 0;
  for (std::size_t k = 1; k <= runs; ++k) {
    const CounterPlaySummary one = play(options(runs, k), s.checker.get());
    ASSERT_TRUE(one.kept) << k;
    EXPECT_EQ(one.kept->index, k - 1);
    ASSERT_TRUE(one.kept->check);
    EXPECT_FALSE(one.kept->refutes());
    steps += one.kept->play.run.steps.size();
    positions += one.kept->check->run.word.size();
    violated += one.kept->play.outcome == game::CounterPlayOutcome::violated;
  }
  EXPECT_EQ(steps, all.steps);
  EXPECT_EQ(positions, all.positions);
  EXPECT_EQ(violated, all.violated);

  const CounterPlaySummary unchecked = play(options(runs, 1), nullptr);
  EXPECT_EQ(unchecked.steps, all.steps);
  EXPECT_EQ(unchecked.positions, 0u);
  ASSERT_TRUE(unchecked.kept);
  EXPECT_FALSE(unchecked.kept->check);
}

}  // namespace
}  // namespace gotiga::synthesis
