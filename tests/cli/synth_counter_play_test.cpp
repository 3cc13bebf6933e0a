// `gotiga synth` on a lost game says why: the confirmed counter-play (the
// constraint the environment breaks, where, the timed word) in text and in
// --json, and the program step that can never be taken with its position in
// the .golog file. The zone listing stays behind --strategy text.

#include <gtest/gtest.h>

#include <set>

#include "support/never_finishes.hpp"
#include "support/run_command.hpp"

using gotiga::testing::run_gotiga;
using gotiga::testing::write_temp;

namespace {

const std::string examples = std::string(GOTIGA_SOURCE_DIR) + "/examples/";
const std::string slow_arm = "--program " + examples + "carrier-bot/program.golog --platform " + examples +
                             "carrier-bot-slow-arm/arm.xml --platform " + examples +
                             "carrier-bot-deadline/watchdog.xml --constraints " + examples +
                             "carrier-bot-deadline/constraints.mtl";

bool has(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

TEST(SynthCounterPlay, TheSlowArmNamesTheDeadlineAndWhereItBreaks) {
  auto r = run_gotiga("synth " + slow_arm);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(has(r.out, "counter-play constraint deadline (" + examples +
                             "carrier-bot-deadline/constraints.mtl:6:1) fails at position "))
      << r.out;
  EXPECT_TRUE(has(r.out, "(t=13)")) << r.out;
  EXPECT_TRUE(has(r.out, "confirmed by the MTL reference evaluator and the Golog interpreter")) << r.out;
  EXPECT_TRUE(has(r.out, "<- deadline fails here")) << r.out;
  EXPECT_TRUE(has(r.out, "environment: Watchdog running -> expired")) << r.out;
  EXPECT_TRUE(has(r.out, "fluents: RAt(m1): true -> false")) << r.out;
  // The zone listing only when asked for.
  EXPECT_FALSE(has(r.out, "Counter-strategy of the environment")) << r.out;
  auto listed = run_gotiga("synth " + slow_arm + " --strategy text");
  EXPECT_TRUE(has(listed.out, "Counter-strategy of the environment")) << listed.out;
  EXPECT_TRUE(has(listed.out, "counter-play constraint deadline")) << listed.out;
}

TEST(SynthCounterPlay, JsonHasTheCounterPlay) {
  auto r = run_gotiga("synth " + slow_arm + " --json");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(has(r.out, "\"counter_play\": {\"violates\": \"deadline\"")) << r.out;
  EXPECT_TRUE(has(r.out, "\"time\": \"13\"")) << r.out;
  EXPECT_TRUE(has(r.out, "\"confirmed_by\": [\"mtl_reference_evaluator\", \"golog_interpreter\"]")) << r.out;
  EXPECT_TRUE(has(r.out,
                  "{\"by\": \"environment\", \"process\": \"Watchdog\", \"from\": \"running\", \"to\": "
                  "\"expired\"}"))
      << r.out;
  EXPECT_FALSE(has(r.out, "never_finishes")) << r.out;
  // The same every run.
  const std::string again = run_gotiga("synth " + slow_arm + " --json").out;
  EXPECT_EQ(again.substr(again.find("\"counter_play\"")), r.out.substr(r.out.find("\"counter_play\"")));
}

TEST(SynthCounterPlay, AProgramThatCanNeverFinishNamesTheStepAtItsStatement) {
  const std::string program = write_temp("never_drive.golog", gotiga::testing::drive_program);
  const std::string inputs = "--program '" + program + "' --platform '" +
                             write_temp("never_battery.xml", gotiga::testing::battery) + "' --constraints '" +
                             write_temp("never_cool.mtl", "cool: G !Hot\n") + "'";
  auto r = run_gotiga("synth " + inputs);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(has(r.out, "the program can never finish: step e_goto(m1,m2) at " + program + ":20:5"))
      << r.out;
  EXPECT_TRUE(has(r.out, "counter-play the program never finishes (program_final)")) << r.out;
  auto j = run_gotiga("synth " + inputs + " --json");
  EXPECT_TRUE(
      has(j.out, "\"never_finishes\": {\"step\": \"e_goto(m1,m2)\", \"location\": \"" + program + ":20:5\""))
      << j.out;
  EXPECT_TRUE(has(j.out, "\"counter_play\": {\"violates\": \"program_final\"")) << j.out;
}

}  // namespace

namespace {

// The readable strategies: states printed once, a per-program-step table.
TEST(SynthStrategyViews, TheTableHasOneRowPerProgramStepMove) {
  const std::string carrier = "--program " + examples + "carrier-bot/program.golog --platform " + examples +
                              "carrier-bot/arm.xml --constraints " + examples + "carrier-bot/constraints.mtl";
  auto r = run_gotiga("synth " + carrier + " --strategy table");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "Strategy for the controller, per program step")) << r.out;
  EXPECT_TRUE(has(r.out, "program step                    | platform")) << r.out;
  EXPECT_TRUE(has(r.out,
                  "Program L0 {RAt(m1), At(o1,m2)} | Arm uncalibrated, Calibrating=false, Calibrated=false | "
                  "Program: s_goto(m1,m2) | (true)\n"))
      << r.out;
  EXPECT_TRUE(has(r.out, "| Program: s_pick(o1)    | (10 < Obs_no_uncalibrated_pick.obs_x2)\n")) << r.out;
  // Forced moves and waiting are not rows.
  EXPECT_FALSE(has(r.out, "e_goto")) << r.out;
  auto bad = run_gotiga("synth " + carrier + " --strategy tables");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(has(bad.err + bad.out, "--strategy must be text, table, json or dot")) << bad.err;
}

TEST(SynthStrategyViews, EveryStateIsPrintedOnce) {
  auto r = run_gotiga("synth " + slow_arm + " --strategy text");
  const std::string listing = r.out.substr(r.out.find("Counter-strategy of the environment"));
  std::set<std::string> blocks;
  std::size_t start = listing.find("\nState ");
  while (start != std::string::npos) {
    const std::size_t next = listing.find("\nState ", start + 1);
    std::string block = listing.substr(start, next == std::string::npos ? std::string::npos : next - start);
    block = block.substr(block.find(':'));  // without its number
    EXPECT_TRUE(blocks.insert(block).second) << "printed twice:" << block;
    start = next;
  }
  EXPECT_GE(blocks.size(), 3u);
}

}  // namespace
