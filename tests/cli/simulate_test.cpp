// `gotiga simulate` end to end: the carrier bot's synthesised strategy and
// the strategies of TIGA models, played against a random environment and
// checked run by run; exit codes; reproducibility with a seed.

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "support/run_command.hpp"

using gotiga::testing::run_gotiga;

namespace {

std::string source(const std::string& rel) {
  return std::string("'") + GOTIGA_SOURCE_DIR + "/" + rel + "'";
}
std::string corpus(const std::string& rel) {
  return std::string("'") + GOTIGA_SHARED_DIR + "/uppaal-corpus/" + rel + "'";
}
std::string carrier_bot() {
  return "--program " + source("examples/carrier-bot/program.golog") + " --platform " +
         source("examples/carrier-bot/arm.xml") + " --constraints " +
         source("examples/carrier-bot/constraints.mtl");
}
bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST(Simulate, CarrierBotRunsKeepEveryConstraintAndFollowTheProgram) {
  auto r = run_gotiga("simulate " + carrier_bot() + " --runs 300 --seed 4");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(has(r.out, "Simulated 300 runs (seed 4)")) << r.out;
  EXPECT_TRUE(has(r.out, "objective: 300 reached the goal, 0 failed")) << r.out;
  EXPECT_TRUE(has(r.out, "0 violations (no_uncalibrated_pick: 0, calibrate_where_spacious: 0)")) << r.out;
  EXPECT_TRUE(has(r.out, "0 runs not a program trace, 0 with final fluents different")) << r.out;
  EXPECT_TRUE(has(r.out, "All runs pass.")) << r.out;
}

TEST(Simulate, EveryExample) {
  // The deadline variant: only calibrating at m1 first wins; every run does.
  auto deadline =
      run_gotiga("simulate --program " + source("examples/carrier-bot/program.golog") + " --platform " +
                 source("examples/carrier-bot/arm.xml") + " --platform " +
                 source("examples/carrier-bot-deadline/watchdog.xml") + " --constraints " +
                 source("examples/carrier-bot-deadline/constraints.mtl") + " --runs 200 --show 1");
  ASSERT_EQ(deadline.exit_code, 0) << deadline.out << deadline.err;
  EXPECT_TRUE(has(deadline.out, "200 reached the goal, 0 failed")) << deadline.out;
  EXPECT_TRUE(has(deadline.out, "0 violations")) << deadline.out;
  const auto word = deadline.out.find("timed word:");
  ASSERT_NE(word, std::string::npos);
  EXPECT_LT(deadline.out.find("{Calibrated", word), deadline.out.find("s_goto(m1,m2)", word)) << deadline.out;
  // The slow arm under the deadline: lost, nothing to play.
  auto slow = run_gotiga("simulate --program " + source("examples/carrier-bot/program.golog") +
                         " --platform " + source("examples/carrier-bot-slow-arm/arm.xml") + " --platform " +
                         source("examples/carrier-bot-deadline/watchdog.xml") + " --constraints " +
                         source("examples/carrier-bot-deadline/constraints.mtl"));
  EXPECT_EQ(slow.exit_code, 1) << slow.out << slow.err;
  EXPECT_TRUE(has(slow.out, "The game is lost")) << slow.out;
  // TACoS' robot with the camera.
  auto camera =
      run_gotiga("simulate --program " + source("examples/tacos-camera/program.golog") + " --constraints " +
                 source("examples/tacos-camera/constraints.mtl") + " --runs 200");
  ASSERT_EQ(camera.exit_code, 0) << camera.out << camera.err;
  EXPECT_TRUE(has(camera.out, "0 violations (camera_on_while_grasping: 0)")) << camera.out;
  EXPECT_TRUE(has(camera.out, "0 runs not a program trace, 0 with final fluents different")) << camera.out;
}

TEST(Simulate, ShowsARunAsPlantStepsAndTimedWord) {
  auto r = run_gotiga("simulate " + carrier_bot() + " --runs 5 --show 2");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(has(r.out, "Run 2:\nplant steps:")) << r.out;
  // The program's four steps, in the program's order, as timed-word actions.
  const auto word = r.out.find("timed word:");
  ASSERT_NE(word, std::string::npos) << r.out;
  const auto s_goto = r.out.find("s_goto(m1,m2)", word), e_goto = r.out.find("e_goto(m1,m2)", word),
             s_pick = r.out.find("s_pick(o1)", word), e_pick = r.out.find("e_pick(o1)", word);
  ASSERT_NE(e_pick, std::string::npos) << r.out;
  EXPECT_LT(s_goto, e_goto);
  EXPECT_LT(e_goto, s_pick);
  EXPECT_LT(s_pick, e_pick);
  EXPECT_TRUE(has(r.out, "  0. t=0 {RAt(m1), Spacious(m1)}")) << r.out;
}

TEST(Simulate, SameSeedSameOutputOtherSeedOtherRuns) {
  auto a = run_gotiga("simulate " + carrier_bot() + " --runs 20 --seed 7 --show 3");
  auto b = run_gotiga("simulate " + carrier_bot() + " --runs 20 --seed 7 --show 3");
  ASSERT_EQ(a.exit_code, 0) << a.out << a.err;
  EXPECT_EQ(a.out, b.out);
  // The door's random opening times differ from seed to seed.
  auto door = [](int seed) {
    auto r = run_gotiga("simulate " + source("examples/uppaal/robot-door.xml") +
                        " --runs 5 --show 5 --seed " + std::to_string(seed));
    return r.out.substr(0, r.out.find("Query:"));
  };
  EXPECT_EQ(door(7), door(7));
  EXPECT_NE(door(7), door(8));
}

TEST(Simulate, JsonSummary) {
  auto r = run_gotiga("simulate " + carrier_bot() + " --runs 50 --json");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(has(r.out, "\"runs\": 50")) << r.out;
  EXPECT_TRUE(has(r.out, "\"goal_reached\": 50")) << r.out;
  EXPECT_TRUE(has(r.out, "\"failed_runs\": 0")) << r.out;
  EXPECT_TRUE(has(r.out, "\"constraint_violations\": {}")) << r.out;
  EXPECT_TRUE(has(r.out, "\"exit_code\": 0")) << r.out;
}

TEST(Simulate, TigaModelsWithAControlQuery) {
  auto door = run_gotiga("simulate " + source("examples/uppaal/robot-door.xml") + " --runs 300");
  EXPECT_EQ(door.exit_code, 0) << door.out << door.err;
  EXPECT_TRUE(has(door.out, "objective: 300 reached the goal, 0 failed")) << door.out;
  auto safe = run_gotiga("simulate " + source("examples/uppaal/robot-door.xml") +
                         " --query 2 --runs 50 --max-steps 40");
  EXPECT_EQ(safe.exit_code, 0) << safe.out << safe.err;
  EXPECT_TRUE(has(safe.out, "50 stayed safe")) << safe.out;
  auto concur = run_gotiga("simulate " + corpus("tiga/concur05.xml") + " " + corpus("tiga/concur05.q") +
                           " --query 4 --runs 200");
  EXPECT_EQ(concur.exit_code, 0) << concur.out << concur.err;
  EXPECT_TRUE(has(concur.out, "control: A[ not Main.L4 U Main.goal ]")) << concur.out;
}

TEST(Simulate, ALostGameHasNoStrategyToPlay) {
  // concur05 query 5: L2 and L4 both losing, NOT satisfied.
  auto r =
      run_gotiga("simulate " + corpus("tiga/concur05.xml") + " " + corpus("tiga/concur05.q") + " --query 5");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(has(r.out, "The game is lost")) << r.out;
}

TEST(Simulate, AFailingRunIsReportedWithExitOne) {
  // Two steps are not enough for the robot to get through the door.
  auto r = run_gotiga("simulate " + source("examples/uppaal/robot-door.xml") + " --runs 10 --max-steps 2");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(has(r.out, "10 of 10 runs FAIL. First failing run: #1")) << r.out;
  EXPECT_TRUE(has(r.out, "goal not reached within the step limit")) << r.out;
  EXPECT_TRUE(has(r.out, "start (Robot.Idle, Door.Closed)")) << r.out;
}

TEST(Simulate, SafetyWithoutAGoalNeverHidesAViolation) {
  // The robot at the door, no program and no goal: control: A[] !violated.
  // Every run must either keep both constraints, or, if the strategy lets the
  // robot be crushed and then blocks the observers (a timelock in their
  // committed chain, which a safety objective alone does not forbid), the
  // simulation must say so: the crushing step is the word's last position.
  const std::string mtl =
      std::string(::testing::TempDir()) + "simulate_door_" + std::to_string(::getpid()) + ".mtl";
  std::ofstream(mtl) << "never_crushed: G !{Robot.Crushed}\n";
  auto r = run_gotiga("simulate --platform " + source("examples/uppaal/robot-door.xml") + " --constraints '" +
                      mtl + "' --runs 40 --max-steps 300");
  std::remove(mtl.c_str());
  if (r.exit_code == 0) {
    EXPECT_TRUE(has(r.out, "0 violations")) << r.out;
  } else {
    ASSERT_EQ(r.exit_code, 1) << r.out << r.err;
    EXPECT_TRUE(has(r.out, "constraint never_crushed is violated by the timed word")) << r.out;
    EXPECT_TRUE(has(r.out, "timelock inside the observers' zero-time evaluation")) << r.out;
    EXPECT_TRUE(has(r.out, "Robot.Passing->Robot.Crushed")) << r.out;
  }
}

TEST(Simulate, BadInputExitsTwo) {
  EXPECT_EQ(run_gotiga("simulate").exit_code, 2);
  EXPECT_EQ(run_gotiga("simulate /no/such/model.xml").exit_code, 2);
  auto r = run_gotiga("simulate " + source("examples/uppaal/robot-door.xml") + " --query 3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "is not a control: query")) << r.err;
  EXPECT_EQ(run_gotiga("simulate " + source("examples/uppaal/robot-door.xml") + " --runs 0").exit_code, 2);
  EXPECT_EQ(
      run_gotiga("simulate " + source("examples/uppaal/robot-door.xml") + " " + carrier_bot()).exit_code, 2);
  const std::string bad =
      std::string(::testing::TempDir()) + "simulate_bad_" + std::to_string(::getpid()) + ".mtl";
  std::ofstream(bad) << "G (Unknown -> F[0,2] RAt(m1))\n";
  auto u = run_gotiga("simulate --program " + source("examples/carrier-bot/program.golog") + " --platform " +
                      source("examples/carrier-bot/arm.xml") + " --constraints '" + bad + "'");
  EXPECT_EQ(u.exit_code, 2) << u.out << u.err;
  EXPECT_TRUE(has(u.err, "Unknown")) << u.err;
  std::remove(bad.c_str());
}
