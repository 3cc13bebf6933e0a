// gotiga solve/synth --recheck / --controller: exit codes, output, the
// written closed loop (it loads with `gotiga check` and verifies with
// `gotiga verify`), and the closed loops of the bench/tacos problems and the
// examples.

#include <gtest/gtest.h>

#include <cstdio>

#include "support/run_command.hpp"

using namespace gotiga::testing;

namespace {

std::string corpus(const std::string& name) {
  return std::string(GOTIGA_SHARED_DIR) + "/uppaal-corpus/tiga/" + name;
}

std::string source(const std::string& path) {
  return std::string(GOTIGA_SOURCE_DIR) + "/" + path;
}

std::string temp(const std::string& name) {
  return std::string(::testing::TempDir()) + "gotiga_ctl_" + std::to_string(::getpid()) + "_" + name;
}

}  // namespace

TEST(SolveController, WonGameWritesACheckedController) {
  const std::string out = temp("concur05.xml");
  std::remove(out.c_str());
  auto r = run_gotiga("solve '" + corpus("concur05.xml") + "' --query 1 --controller '" + out + "'");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("Property is satisfied."), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Re-verification: passed"), std::string::npos) << r.out;
  const std::string xml = slurp(out);
  EXPECT_NE(xml.find(">Controller</name>"), std::string::npos);
  auto check = run_gotiga("check '" + out + "'");
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  auto verify = run_gotiga("verify '" + out + "'");
  EXPECT_EQ(verify.exit_code, 0) << verify.out << verify.err;
  EXPECT_EQ(verify.out.find("NOT satisfied"), std::string::npos) << verify.out;
}

TEST(SolveController, RecheckAloneWritesNothingAndReportsJson) {
  auto r = run_gotiga("solve '" + corpus("concur05.xml") + "' --query 2 --recheck --json");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("\"recheck\": {\"status\": \"passed\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"checks\": ["), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("], \"file\": "), std::string::npos) << r.out;  // nothing written
}

TEST(SolveController, LostGameHasNoControllerAndExitsOne) {
  const std::string out = temp("lost.xml");
  std::remove(out.c_str());
  auto r = run_gotiga("solve '" + corpus("concur05.xml") + "' --query 12 --controller '" + out + "'");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("no controller"), std::string::npos) << r.out;
  EXPECT_TRUE(slurp(out).empty());
}

TEST(SolveController, ControllerNeedsOneControlQuery) {
  auto r = run_gotiga("solve '" + corpus("concur05.xml") + "' --controller '" + temp("many.xml") + "'");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("--query N"), std::string::npos) << r.err;
}

TEST(SolveController, HelpSaysControllerImpliesRecheck) {
  auto r = run_gotiga("solve --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("implies"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--recheck"), std::string::npos) << r.out;
}

namespace {

// `synth --controller` of a bench/tacos problem: the result and the file's text.
std::pair<CommandResult, std::string> export_tacos(const std::string& problem) {
  const std::string out = temp(problem + ".xml");
  std::remove(out.c_str());
  auto r = run_gotiga("synth --platform '" + source("bench/tacos/" + problem + "/platform.xml") +
                      "' --constraints '" + source("bench/tacos/" + problem + "/constraints.mtl") +
                      "' --controller '" + out + "'");
  std::string xml = slurp(out);
  std::remove(out.c_str());
  return {r, xml};
}

}  // namespace

// The robot with a camera: 5,400 strategy states over 60 variables. Every
// state used to be tested variable by variable (tens of MB of guards: the
// export was killed past 2 GB).
TEST(SynthController, RobotCameraClosedLoopStaysSmall) {
  auto [r, xml] = export_tacos("robot-camera");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("Re-verification: passed"), std::string::npos) << r.out;
  EXPECT_GT(xml.size(), 0u);
  EXPECT_LT(xml.size(), 5u << 20) << "closed loop of " << xml.size() << " bytes";
}

// The railroad (distances 2 and 2): a wait zone ended where the next instants
// had a rule for some valuations and none for others, and the export stopped
// with "cannot export the controller exactly" (exit 3).
TEST(SynthController, RailroadExports) {
  auto [r, xml] = export_tacos("railroad");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("Re-verification: passed"), std::string::npos) << r.out;
  EXPECT_FALSE(xml.empty());
}

// The carrier bot with a deadline must start the pick after 10 since the
// calibration started and before the watchdog reaches 11: an open interval
// with no closed instant in it. Without strict invariants no automaton can
// force that: refused (exit 2), naming the bound; the verdict stands.
TEST(SynthController, ActingInsideAnOpenIntervalIsRefusedWithExitTwo) {
  const std::string out = temp("deadline.xml");
  std::remove(out.c_str());
  auto r =
      run_gotiga("synth --program '" + source("examples/carrier-bot/program.golog") + "' --platform '" +
                 source("examples/carrier-bot/arm.xml") + "' --platform '" +
                 source("examples/carrier-bot-deadline/watchdog.xml") + "' --constraints '" +
                 source("examples/carrier-bot-deadline/constraints.mtl") + "' --controller '" + out + "'");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.out.find("a controller exists"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("open time interval"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("strict invariant"), std::string::npos) << r.err;
  EXPECT_TRUE(slurp(out).empty());
}

// Refused as a file, the closed loop with strict invariants was still
// re-verified: --json reports that re-verification (its times, checks and
// the fresh observers' check) under the status "refused", with the reason.
TEST(SynthController, RefusedFileStillReportsItsReVerificationInJson) {
  const std::string out = temp("deadline_json.xml");
  std::remove(out.c_str());
  auto r = run_gotiga("synth --program '" + source("examples/carrier-bot/program.golog") + "' --platform '" +
                      source("examples/carrier-bot/arm.xml") + "' --platform '" +
                      source("examples/carrier-bot-deadline/watchdog.xml") + "' --constraints '" +
                      source("examples/carrier-bot-deadline/constraints.mtl") + "' --controller '" + out +
                      "' --json");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.out.find("\"recheck\": {\"status\": \"refused\", \"export_seconds\": "), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\"reason\": \"cannot write the controller as a UPPAAL automaton"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\"strict_invariants\": "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"constraints\": {\"method\": \"fresh observers\", \"status\": \"passed\""),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find(out), std::string::npos) << r.out;  // not written, not named
  EXPECT_TRUE(slurp(out).empty());
}

// The same strategy is re-verified all the same: the closed loop with the
// strict invariants is exact and our checker handles them; only a file for
// UPPAAL cannot have them. (--recheck exited 2 with "cannot export".)
TEST(SynthController, ActingInsideAnOpenIntervalIsReVerifiedWithStrictInvariants) {
  auto r = run_gotiga("synth --program '" + source("examples/carrier-bot/program.golog") + "' --platform '" +
                      source("examples/carrier-bot/arm.xml") + "' --platform '" +
                      source("examples/carrier-bot-deadline/watchdog.xml") + "' --constraints '" +
                      source("examples/carrier-bot-deadline/constraints.mtl") + "' --recheck --json");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("\"recheck\": {\"status\": \"passed\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"strict_invariants\": "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"constraints\": {\"method\": \"fresh observers\", \"status\": \"passed\""),
            std::string::npos)
      << r.out;
}

namespace {

// A platform of a template R with the locations and edges given and its own
// clock x, and a lamp that R switches on through `sig`, with the globals both use.
std::string with_lamp(const std::string& r_body) {
  return std::string(R"XML(<?xml version="1.0" encoding="utf-8"?>
<nta>
<declaration>bool busy = false;
bool ok = false;
clock gc;
chan sig;</declaration>
<template><name>R</name><declaration>clock x;</declaration>
)XML") + r_body +
         R"XML(</template>
<template><name>Lamp</name>
<location id="off"><name>off</name></location>
<location id="on"><name>on</name></location>
<init ref="off"/>
<transition><source ref="off"/><target ref="on"/><label kind="synchronisation">sig?</label><label kind="assignment">ok = true</label></transition>
<transition controllable="false"><source ref="on"/><target ref="off"/><label kind="guard">gc &gt;= 1</label></transition>
</template>
<system>system R, Lamp;</system>
</nta>)XML";
}

}  // namespace

// A reachability strategy whose take piece has an open lower end: the move
// taken early at the closed point before it (R's controllable self-loop
// x = 0) leads to another such point, and the closed loop could repeat it
// forever at one instant. The recheck found the zero-time cycle and synth
// exited 3 ("fails its re-verification"); the controller is built again
// without those early moves. Found by the pipeline differential test.
TEST(SynthController, EarlyMovesAtOpenStartsThatCycleAreBuiltAgainWithout) {
  const std::string program = write_temp(
      "open_start_cycle.golog",
      "bool fluent Busy() {\ninitially:\n    () = false;\n}\n"
      "bool fluent Ready() {\ninitially:\n    () = true;\n}\n"
      "action move() {\nduration: [0, 2]\nprecondition:\n    !Busy\neffect:\n    Ready() = false;\n}\n"
      "procedure main() { move(); }\n");
  const std::string platform = write_temp(
      "open_start_cycle.xml",
      with_lamp(R"XML(<location id="r0"><name>r0</name><label kind="invariant">x &lt;= 4</label></location>
<location id="r1"><name>r1</name></location>
<location id="r2"><name>r2</name><label kind="invariant">x &lt;= 3</label></location>
<location id="r3"><name>r3</name></location>
<init ref="r0"/>
<transition><source ref="r0"/><target ref="r0"/><label kind="assignment">x = 0</label></transition>
<transition controllable="false"><source ref="r2"/><target ref="r0"/><label kind="assignment">x = 0</label></transition>
<transition><source ref="r0"/><target ref="r3"/><label kind="assignment">busy = false, x = 0</label></transition>
<transition controllable="false"><source ref="r3"/><target ref="r2"/><label kind="guard">x &lt;= 2</label><label kind="assignment">ok = !ok</label></transition>
<transition controllable="false"><source ref="r1"/><target ref="r0"/><label kind="guard">x &gt; 3</label><label kind="assignment">busy = true</label></transition>
<transition controllable="false"><source ref="r1"/><target ref="r0"/><label kind="guard">x == 1</label><label kind="assignment">x = 0</label></transition>
<transition controllable="false"><source ref="r0"/><target ref="r0"/><label kind="guard">x &gt; 2</label></transition>
<transition><source ref="r0"/><target ref="r2"/><label kind="guard">x &gt;= 3</label><label kind="synchronisation">sig!</label><label kind="assignment">busy = true</label></transition>
<transition controllable="false"><source ref="r3"/><target ref="r2"/><label kind="guard">x == 3</label><label kind="assignment">busy = false, x = 0</label></transition>
)XML"));
  const std::string constraints =
      write_temp("open_start_cycle.mtl",
                 "c0: (((false & {R.r2}) -> F[2,3] !{R.r2}) & G (({R.r2} | false) -> ({R.r2} & true)))\n");
  auto r = run_gotiga("synth --program '" + program + "' --platform '" + platform + "' --constraints '" +
                      constraints + "' --recheck");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("Re-verification: passed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("constraints (fresh observers): passed"), std::string::npos) << r.out;
}

// A take piece (2 < R.x < 3: start work) whose strict bound R.x == 3 has a
// rule of its own (the controllable reset R.r0 -> R.r0 { x = 0 }, back to
// the start of the wait). The closed loop let time run through the piece to
// that rule, which the strategy never does, and could reset again and again
// with the program still at its start: A<> failed and synth exited 3 ("fails
// its re-verification"). The controller is built again with the strict
// invariant R_x < 3, which forces the move the way the strategy takes it.
TEST(SynthController, TakePiecesLetThroughToALaterRuleAreForcedBeforeTheirStrictBound) {
  const std::string program = write_temp("take_deadline_cycle.golog",
                                         "symbol domain Obj = { a }\n"
                                         "bool fluent Done(Obj o) {\n"
                                         "initially:\n"
                                         "    (o) = false;\n"
                                         "}\n"
                                         "bool fluent Ready() {\n"
                                         "initially:\n"
                                         "    () = true;\n"
                                         "}\n"
                                         "bool fluent Busy() {\n"
                                         "initially:\n"
                                         "    () = false;\n"
                                         "}\n"
                                         "action work(Obj o) {\n"
                                         "duration: [0, 1]\n"
                                         "precondition:\n"
                                         "    !Done(o)\n"
                                         "start_effect:\n"
                                         "    Busy() = true;\n"
                                         "effect:\n"
                                         "    Done(o) = true;\n"
                                         "    Busy() = false;\n"
                                         "}\n"
                                         "action move() {\n"
                                         "duration: [0, 1]\n"
                                         "precondition:\n"
                                         "    true\n"
                                         "effect:\n"
                                         "    Ready() = false;\n"
                                         "}\n"
                                         "instant action prep() {\n"
                                         "precondition:\n"
                                         "    !Ready\n"
                                         "effect:\n"
                                         "    Ready() = true;\n"
                                         "}\n"
                                         "procedure main() { pick (Obj x) { work(x); } }\n");
  const std::string platform =
      write_temp("take_deadline_cycle.xml", with_lamp(R"XML(<location id="r0"><name>r0</name></location>
<location id="r1"><name>r1</name></location>
<location id="r2"><name>r2</name></location>
<init ref="r0"/>
<transition controllable="false"><source ref="r2"/><target ref="r2"/><label kind="guard">x == 1</label><label kind="synchronisation">sig!</label><label kind="assignment">busy = false, x = 0</label></transition>
<transition controllable="false"><source ref="r0"/><target ref="r2"/><label kind="assignment">busy = false, x = 0</label></transition>
<transition controllable="false"><source ref="r2"/><target ref="r1"/><label kind="guard">x &gt; 1</label><label kind="assignment">busy = false, x = 0</label></transition>
<transition><source ref="r2"/><target ref="r1"/><label kind="guard">x == 2</label><label kind="assignment">busy = true</label></transition>
<transition controllable="false"><source ref="r1"/><target ref="r2"/><label kind="guard">x &lt;= 2</label><label kind="assignment">busy = false, x = 0</label></transition>
<transition><source ref="r0"/><target ref="r0"/><label kind="assignment">x = 0</label></transition>
)XML"));
  const std::string constraints = write_temp("take_deadline_cycle.mtl", "c0: G ({R.x > 2} -> !{R.x > 3})\n");
  const std::string inputs =
      "--program '" + program + "' --platform '" + platform + "' --constraints '" + constraints + "'";
  auto r = run_gotiga("synth " + inputs + " --recheck");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("a controller exists"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Re-verification: passed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("constraints (fresh observers): passed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("R_x < 3"), std::string::npos) << r.out;
  // A file cannot have the strict invariant: refused, nothing written.
  const std::string out = temp("take_deadline_cycle_ctrl.xml");
  std::remove(out.c_str());
  auto w = run_gotiga("synth " + inputs + " --controller '" + out + "'");
  EXPECT_EQ(w.exit_code, 2) << w.out << w.err;
  EXPECT_NE(w.err.find("open time interval"), std::string::npos) << w.err;
  EXPECT_TRUE(slurp(out).empty());
}
