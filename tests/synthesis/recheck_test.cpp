// The controller's independent re-check (synthesis/recheck.hpp): fresh
// observers on the closed loop and a query derived from the semantics. A
// deliberately wrong objective is solved ("won"), its controller passes the
// re-check against that same objective, and the independent check must
// fail it; the right objective's controllers pass both.

#include "gotiga/synthesis/recheck.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <memory>

#include "gotiga/solver/game/solve_query.hpp"
#include "gotiga/solver/game/strategy.hpp"
#include "support/run_command.hpp"
#include "support/step_to_goal.hpp"

namespace gotiga::synthesis {
namespace {

namespace game = solver::game;
using gotiga::testing::write_temp;

const std::string examples = std::string(GOTIGA_SOURCE_DIR) + "/examples/";

// A solved synthesis game and, if won, its closed loop.
struct Solved {
  std::unique_ptr<Game> game;  // the solved query points into its system
  game::SolvedQuery solved;
  std::optional<game::ClosedLoop> loop;
};

Solved solve(const Inputs& inputs) {
  Solved s;
  models::Diagnostics diagnostics;
  s.game = std::make_unique<Game>(build_game(inputs, diagnostics));
  s.solved = game::solve_query(s.game->system(), s.game->objective());
  if (s.solved.result.winning) {
    const game::Strategy strategy = game::extract_strategy(*s.solved.graph, s.solved.result);
    s.loop = game::build_controller(*s.solved.graph, s.solved.result, strategy, s.solved.objective);
  }
  return s;
}

Inputs carrier_bot(const std::string& constraints) {
  Inputs in;
  in.program_file = examples + "carrier-bot/program.golog";
  in.platform_files = {examples + "carrier-bot/arm.xml"};
  in.constraints_file = write_temp(constraints.substr(0, constraints.find(':')) + ".mtl", constraints + "\n");
  return in;
}

Inputs step_platform(const std::string& constraints, const std::string& goal) {
  Inputs in;
  in.platform_files = {write_temp("step_to_goal.xml", gotiga::testing::step_to_goal_platform())};
  in.constraints_file = write_temp(constraints.substr(0, constraints.find(':')) + ".mtl", constraints + "\n");
  in.goal = goal;
  return in;
}

void expect_caught(const Solved& wrong) {
  ASSERT_TRUE(wrong.solved.result.winning) << "the wrong objective should be won";
  ASSERT_TRUE(wrong.loop);
  // The re-check against the game's own objective cannot see the mistake ...
  const game::RecheckResult same = game::recheck(*wrong.loop);
  EXPECT_TRUE(same.passed()) << same.reason << "\n" << same.trace;
  // ... the fresh observers do, with a counterexample.
  const game::RecheckResult fresh = recheck_constraints(*wrong.game, *wrong.loop, 0);
  EXPECT_EQ(fresh.status, game::RecheckResult::Status::failed) << fresh.reason;
  EXPECT_NE(fresh.reason.find("is not satisfied"), std::string::npos) << fresh.reason;
  EXPECT_FALSE(fresh.trace.empty());
}

void expect_passes(const Solved& right) {
  ASSERT_TRUE(right.solved.result.winning);
  ASSERT_TRUE(right.loop);
  const game::RecheckResult same = game::recheck(*right.loop);
  EXPECT_TRUE(same.passed()) << same.reason;
  const game::RecheckResult fresh = recheck_constraints(*right.game, *right.loop, 0);
  EXPECT_TRUE(fresh.passed()) << fresh.reason << "\n" << fresh.trace;
}

}  // namespace

// The objective before the fix: the goal did not exclude a violation, so
// the program's last step e_pick(o1), which makes Holding(o1) true and
// violates the constraint, reached the goal.
TEST(SynthRecheck, OldObjectiveOnTheProgramsLastStepIsCaught) {
  Inputs in = carrier_bot("never_hold: G !Holding(o1)");
  EXPECT_FALSE(solve(in).solved.result.winning);  // the right objective: lost
  in.objective_override = "control: A[ !(obs_never_hold_violated) U (program_final && obs_turn == 0) ]";
  expect_caught(solve(in));
}

TEST(SynthRecheck, OldObjectiveWithAGoalIsCaught) {
  Inputs in = step_platform("never_q: G !q", "W.w1");
  EXPECT_FALSE(solve(in).solved.result.winning);
  in.objective_override = "control: A[ !(obs_never_q_violated) U ((W.w1) && obs_turn == 0) ]";
  expect_caught(solve(in));
  // A constraint the step keeps: both checks pass the right objective's controller.
  expect_passes(solve(step_platform("never_r: G !r", "W.w1")));
}

TEST(SynthRecheck, WrongSafetyObjectiveIsCaught) {
  Inputs in = step_platform("never_q: G !q", "");
  expect_passes(solve(in));  // the controller never takes the step
  // "Anything is safe": the permissive strategy takes the step.
  in.objective_override = "control: A[] true";
  expect_caught(solve(in));
}

// The fresh observers are a second encoding: other names, the chain shape,
// only the plant's templates instrumented.
TEST(SynthRecheck, FreshObserversAreASecondEncodingOfThePlantOnly) {
  Inputs in = carrier_bot("keep: G (Holding(o1) -> !RAt(m1))");
  const Solved s = solve(in);
  ASSERT_TRUE(s.loop);
  const game::ClosedLoop check = closed_loop_with_fresh_observers(*s.game, *s.loop);
  const auto& templates = check.network.templates;
  ASSERT_EQ(templates.size(), s.loop->network.templates.size() + 1);
  EXPECT_EQ(templates.back().name.text, "Chk_keep");
  bool chain = false;
  for (const auto& l : templates.back().locations) chain = chain || l.internal_name == "check";
  EXPECT_TRUE(chain) << "the fresh observer should have the chain shape";
  for (std::size_t t = 0; t + 1 < templates.size(); ++t) {
    const bool plant =
        s.game->template_origins().size() > t && (s.game->template_origins()[t] == TemplateOrigin::program ||
                                                  s.game->template_origins()[t] == TemplateOrigin::platform);
    const bool observer =
        s.game->template_origins().size() > t && s.game->template_origins()[t] == TemplateOrigin::observer;
    bool guarded = false, waits = false;
    for (const auto& e : templates[t].edges) {
      guarded = guarded || e.guard.text.find("chk_turn == 0") != std::string::npos;
      waits = waits || e.guard.text.find("chk_turn") != std::string::npos;
    }
    // The plant is instrumented; the game's observers only wait for the
    // fresh ones; the controller is left alone.
    EXPECT_EQ(guarded, plant || observer) << templates[t].name.text;
    EXPECT_EQ(waits, plant || observer) << templates[t].name.text;
  }
  ASSERT_EQ(check.queries.size(), 1u);
  EXPECT_EQ(check.queries[0].formula, "A<> (program_final && chk_turn == 0 && !(chk_keep_violated))");
  EXPECT_TRUE(game::recheck(check).passed());
}

// The two observer sets observe each step one after the other (the fresh
// ones first), not interleaved: interleaving them multiplied the closed
// loop's states (TACoS's robot with camera: 1.7 million instead of 0.34).
// obs_turn == 2 means the game's first observer has evaluated the position.
TEST(SynthRecheck, FreshObserversRunBeforeTheGamesObservers) {
  Inputs in;
  in.program_file = examples + "carrier-bot/program.golog";
  in.platform_files = {examples + "carrier-bot/arm.xml"};
  in.constraints_file = examples + "carrier-bot/constraints.mtl";
  const Solved s = solve(in);
  ASSERT_TRUE(s.loop);
  ASSERT_EQ(s.game->observers().observers.size(), 2u);
  game::ClosedLoop check = closed_loop_with_fresh_observers(*s.game, *s.loop);
  ASSERT_EQ(check.queries.size(), 1u);
  const game::RecheckQuery verdicts = check.queries[0];
  game::RecheckQuery sequenced;
  sequenced.formula = "A[] !(chk_turn != 0 && obs_turn == 2)";
  check.queries = {sequenced};
  const game::RecheckResult r = game::recheck(check);
  EXPECT_TRUE(r.passed()) << r.reason << "\n" << r.trace;
  // Still a maximal run through every observer: the verdict query holds.
  check.queries = {verdicts};
  EXPECT_TRUE(game::recheck(check).passed());
}

}  // namespace gotiga::synthesis
