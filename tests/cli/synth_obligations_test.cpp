// Bounded-obligation observers through synth: --obligations K, the exactness
// line and its JSON, and a lost game whose verdict is not final because an
// observer can overflow (K = 1), won with K = 2 and re-verified.

#include <gtest/gtest.h>

#include "support/run_command.hpp"

using gotiga::testing::run_gotiga;
using gotiga::testing::write_temp;

namespace {

const std::string examples = std::string(GOTIGA_SOURCE_DIR) + "/examples/";
const std::string carrier_plant =
    "--program '" + examples + "carrier-bot/program.golog' --platform '" + examples + "carrier-bot/arm.xml'";

std::string with(const std::string& name, const std::string& constraints) {
  return carrier_plant + " --constraints '" + write_temp(name, constraints) + "'";
}

// Every position before the pick (the drive's start and end, the pick's
// start, at distinct time stamps) requests the pick within 1 to 8.
const std::string hold_soon = "hold_soon: G (!Holding(o1) -> F[1,8] Holding(o1))\n";

}  // namespace

// A loss that a larger K might turn into a win is no verdict: undecided, exit 3
// (as a state limit), naming the flag that raises K.
TEST(SynthObligations, OverflowMakesALostVerdictUndecided) {
  auto r = run_gotiga("synth " + with("hold1.mtl", hold_soon) + " --obligations 1");
  EXPECT_EQ(r.exit_code, 3) << r.err << r.out;
  EXPECT_NE(r.out.find("exactness   sound with K = 1; overflow reachable"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Property is UNDECIDED: no controller with K = 1"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("Property is NOT satisfied"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("raise K with --obligations 2"), std::string::npos) << r.err;
  auto j = run_gotiga("synth " + with("hold1j.mtl", hold_soon) + " --obligations 1 --json");
  EXPECT_EQ(j.exit_code, 3);
  EXPECT_NE(j.out.find("\"verdict\": \"undecided\""), std::string::npos) << j.out;
  EXPECT_NE(j.out.find("\"status\": \"overflow_reachable\""), std::string::npos) << j.out;
  EXPECT_NE(j.out.find("\"obligations\": 1, \"obligations_default\": false"), std::string::npos) << j.out;
  EXPECT_NE(j.out.find("\"verdict_final\": false"), std::string::npos) << j.out;
  EXPECT_NE(
      j.out.find("\"advice\": \"the verdict 'no controller' is not final: raise K with --obligations 2"),
      std::string::npos)
      << j.out;
}

TEST(SynthObligations, TheDefaultKWinsAndTheControllerIsReverified) {
  auto r = run_gotiga("synth " + with("hold2.mtl", hold_soon) + " --recheck");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("exactness   exact: the controller's plays never overflow"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("K = 2, the default"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Re-verification: passed"), std::string::npos) << r.out;
  auto j = run_gotiga("synth " + with("hold2j.mtl", hold_soon) + " --recheck --json");
  // The fresh observers of the re-check have the same slots; their overflow fails it.
  EXPECT_NE(
      j.out.find("no constraint was violated at or before it (an observer overflow counts as a violation)"),
      std::string::npos)
      << j.out;
  EXPECT_NE(j.out.find("\"exactness\": {\"status\": \"exact\""), std::string::npos) << j.out;
  EXPECT_NE(j.out.find("\"obligations\": 2, \"obligations_default\": true"), std::string::npos) << j.out;
}

TEST(SynthObligations, ALostGameWithoutReachableOverflowIsExact) {
  // A drive never lasts into a window [1,3] after its own start with a second drive: lost for good.
  auto r =
      run_gotiga("synth " + with("again.mtl", "again: G (Perf(goto(m1,m2)) -> F[1,3] Perf(goto(m1,m2)))\n"));
  EXPECT_EQ(r.exit_code, 1) << r.err << r.out;
  EXPECT_NE(r.out.find("exactness   exact: no play of the game needs more than 2 obligations"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("not final"), std::string::npos) << r.out;
}

TEST(SynthObligations, WithoutWindowsThereIsNoExactnessLine) {
  auto r = run_gotiga("synth " + with("plain.mtl", "G (Calibrating -> RAt(m1))\n") + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"bounded_obligations\": false"), std::string::npos) << r.out;
  auto t = run_gotiga("synth " + with("plain2.mtl", "G (Calibrating -> RAt(m1))\n"));
  EXPECT_EQ(t.out.find("exactness"), std::string::npos) << t.out;
}

TEST(SynthObligations, KOutOfRangeIsBadInput) {
  for (const char* k : {"0", "65", "-1"}) {
    auto r = run_gotiga("synth " + with("k.mtl", hold_soon) + " --obligations " + k);
    EXPECT_EQ(r.exit_code, 2) << k;
    EXPECT_NE(r.err.find("--obligations must be between 1 and 64"), std::string::npos) << k << r.err;
  }
}
