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

TEST(SynthObligations, K2WinsAndTheControllerIsReverified) {
  auto r = run_gotiga("synth " + with("hold2.mtl", hold_soon) + " --recheck --obligations 2");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("exactness   exact: the controller's plays never overflow"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("K = 2, given"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("obligations hold_soon: K = 2, given"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Re-verification: passed"), std::string::npos) << r.out;
  auto j = run_gotiga("synth " + with("hold2j.mtl", hold_soon) + " --recheck --json --obligations 2");
  // The fresh observers of the re-check have the same slots; their overflow fails it.
  EXPECT_NE(
      j.out.find("no constraint was violated at or before it (an observer overflow counts as a violation)"),
      std::string::npos)
      << j.out;
  EXPECT_NE(j.out.find("\"exactness\": {\"status\": \"exact\""), std::string::npos) << j.out;
  EXPECT_NE(j.out.find("\"obligations\": 2, \"obligations_default\": false"), std::string::npos) << j.out;
  EXPECT_NE(
      j.out.find("\"obligations\": {\"k\": 2, \"chosen\": \"given\", \"constraints\": [{\"constraint\": "
                 "\"hold_soon\", \"k\": 2, \"chosen\": \"given\""),
      std::string::npos)
      << j.out;
}

TEST(SynthObligations, ALostGameWithoutReachableOverflowIsExact) {
  // A drive never lasts into a window [1,3] after its own start with a second drive: lost for good.
  auto r =
      run_gotiga("synth " + with("again.mtl", "again: G (Perf(goto(m1,m2)) -> F[1,3] Perf(goto(m1,m2)))\n") +
                 " --obligations 2");
  EXPECT_EQ(r.exit_code, 1) << r.err << r.out;
  EXPECT_NE(r.out.find("exactness   exact: no play of the game needs more than 2 obligations"),
            std::string::npos)
      << r.out;
  // Chosen: two fit (the drive's start and a later position while it lasts), a third never does.
  auto chosen =
      run_gotiga("synth " + with("again2.mtl", "again: G (Perf(goto(m1,m2)) -> F[1,3] Perf(goto(m1,m2)))\n"));
  EXPECT_EQ(chosen.exit_code, 1) << chosen.err << chosen.out;
  EXPECT_NE(chosen.out.find("obligations again: K = 2, by model checking (no play needs more than 2 slots in "
                            "one window, and some play needs 2)"),
            std::string::npos)
      << chosen.out;
  EXPECT_NE(chosen.out.find("exactness   exact: each K was chosen by model checking"), std::string::npos)
      << chosen.out;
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

namespace {

// The environment requests (last = 1) at most three times, at least 1 apart;
// the controller acknowledges (last = 2) at most once per time unit (so that
// it cannot win by acknowledging forever at one instant). A request wants
// an acknowledgement 3 to 5 later, so three requests can be open at once (at
// 1, 2 and 3) and one acknowledgement can never answer two of them.
const std::string three_requests = R"(<?xml version="1.0" encoding="utf-8"?>
<nta>
<declaration>int[0,2] last = 0;
int[0,3] n = 0;</declaration>
<template><name>Env</name><declaration>clock x;</declaration>
<location id="e0"><name>idle</name></location>
<init ref="e0"/>
<transition controllable="false"><source ref="e0"/><target ref="e0"/>
<label kind="guard">x &gt;= 1 &amp;&amp; n &lt; 3</label><label kind="assignment">x = 0, n = n + 1, last = 1</label></transition>
</template>
<template><name>Ack</name><declaration>clock y;</declaration>
<location id="a0"><name>ready</name></location>
<init ref="a0"/>
<transition><source ref="a0"/><target ref="a0"/>
<label kind="guard">y &gt;= 1</label><label kind="assignment">y = 0, last = 2</label></transition>
</template>
<system>system Env, Ack;</system>
</nta>
)";
const std::string answer = "answer: G ({last == 1} -> F[3,5] {last == 2})\n";

}  // namespace

// K = 2 cannot follow three open requests: the safety game is lost only
// through the overflow, so the verdict is undecided.
TEST(SynthObligations, ThreeRequestsInOneWindowOverflowTwoSlots) {
  const std::string platform = write_temp("three_requests.xml", three_requests);
  auto r = run_gotiga("synth --platform '" + platform + "' --constraints '" +
                      write_temp("answer2.mtl", answer) + "' --obligations 2");
  EXPECT_EQ(r.exit_code, 3) << r.err << r.out;
  EXPECT_NE(r.out.find("exactness   sound with K = 2; overflow reachable"), std::string::npos) << r.out;
}

// Without --obligations gotiga finds by model checking that three requests fit
// in one window and four never do: K = 3, and the game is won, exactly.
TEST(SynthObligations, TheDefaultKIsTheLargestNumberOfRequestsInOneWindow) {
  const std::string platform = write_temp("three_requests_default.xml", three_requests);
  const std::string inputs =
      "synth --platform '" + platform + "' --constraints '" + write_temp("answer3.mtl", answer) + "'";
  auto r = run_gotiga(inputs);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("obligations answer: K = 3, by model checking (no play needs more than 3 slots in one "
                       "window, and some play needs 3)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("Property is satisfied"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("exactness   exact"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("K = 3, by model checking)"), std::string::npos) << r.out;
  auto j = run_gotiga(inputs + " --json");
  EXPECT_EQ(j.exit_code, 0) << j.err << j.out;
  EXPECT_NE(j.out.find(
                "\"obligations\": {\"k\": 3, \"chosen\": \"by model checking\", \"cap\": 4, "
                "\"constraints\": [{\"constraint\": \"answer\", \"k\": 3, \"chosen\": \"by model checking\""),
            std::string::npos)
      << j.out;
  EXPECT_NE(j.out.find("\"obligations\": 3, \"obligations_default\": true"), std::string::npos) << j.out;
}

// Requests any time apart and never answered: more than the cap fit in one
// window, and the choice says so; the lost verdict is then not final.
TEST(SynthObligations, UnboundedRequestsGetTheCap) {
  const std::string dense = R"(<?xml version="1.0" encoding="utf-8"?>
<nta>
<declaration>int[0,2] last = 0;</declaration>
<template><name>Env</name><declaration>clock x;</declaration>
<location id="e0"><name>idle</name></location>
<init ref="e0"/>
<transition controllable="false"><source ref="e0"/><target ref="e0"/>
<label kind="guard">x &gt; 0</label><label kind="assignment">x = 0, last = 1</label></transition>
</template>
<system>system Env;</system>
</nta>
)";
  const std::string platform = write_temp("dense_requests.xml", dense);
  auto r = run_gotiga("synth --platform '" + platform + "' --constraints '" +
                      write_temp("answer4.mtl", answer) + "' --json");
  EXPECT_EQ(r.exit_code, 3) << r.err << r.out;
  EXPECT_NE(r.out.find("\"obligations\": {\"k\": 4, \"chosen\": \"cap\", \"cap\": 4"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("some play needs more than 4 slots (the cap) in one window"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\"status\": \"overflow_reachable\""), std::string::npos) << r.out;
}
