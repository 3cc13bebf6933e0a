// Template-local clocks and variables in constraint atoms ({Arm.x > 3},
// {Arm.v == 2}) through mtl --platform, synth and simulate: their
// declarations move to the global scope, so the observers read the same
// values the template writes; unknown names are errors at the atom.

#include <gtest/gtest.h>

#include "support/run_command.hpp"

using gotiga::testing::run_gotiga;
using gotiga::testing::slurp;
using gotiga::testing::write_temp;

namespace {

// Arm: the controller starts a move (x = 0, v = 1); the environment ends it
// between 2 and 4 later (v = 2, done). x and v are local to Arm.
const std::string arm = R"(<?xml version="1.0" encoding="utf-8"?>
<nta>
<declaration>bool done = false;</declaration>
<template><name>Arm</name><declaration>// the move's clock and phase
clock x;
int[0,3] v = 0;</declaration>
<location id="a0"><name>rest</name></location>
<location id="a1"><name>moving</name><label kind="invariant">x &lt;= 4</label></location>
<init ref="a0"/>
<transition><source ref="a0"/><target ref="a1"/><label kind="assignment">x = 0, v = 1</label></transition>
<transition controllable="false"><source ref="a1"/><target ref="a0"/>
<label kind="guard">x &gt;= 2</label><label kind="assignment">v = 2, done = true</label></transition>
</template>
<system>system Arm;</system>
</nta>
)";

std::string synth(const std::string& name, const std::string& constraint, const std::string& extra = "") {
  return "synth --platform '" + write_temp(name + ".xml", arm) + "' --constraints '" +
         write_temp(name + ".mtl", constraint) + "' --goal done" + extra;
}

}  // namespace

// The move ends at x >= 2, the environment's choice: {Arm.x >= 2} always
// holds then, {Arm.x > 2} does not (it may end at exactly 2).
TEST(LocalAtoms, SynthReadsTheTemplatesClockAndVariable) {
  auto won = run_gotiga(synth("local_won", "c: G ({Arm.v == 2} -> {Arm.x >= 2})\n", " --recheck"));
  EXPECT_EQ(won.exit_code, 0) << won.err << won.out;
  EXPECT_NE(won.out.find("Re-verification: passed"), std::string::npos) << won.out;
  auto lost = run_gotiga(synth("local_lost", "c: G ({Arm.v == 2} -> {Arm.x > 2})\n"));
  EXPECT_EQ(lost.exit_code, 1) << lost.err << lost.out;
  // The variable's values: 1 while moving, never 3.
  EXPECT_EQ(run_gotiga(synth("local_v2", "c: G ({Arm.moving} -> {Arm.v == 1})\n")).exit_code, 0);
  EXPECT_EQ(run_gotiga(synth("local_v3", "c: F[0,4] {Arm.v == 3}\n")).exit_code, 1);
}

// Simulate's reference evaluator sees the values the observers see.
TEST(LocalAtoms, SimulateJudgesRunsWithTheSameValues) {
  auto won = run_gotiga("simulate" + synth("sim_won", "c: G ({Arm.v == 2} -> {Arm.x >= 2})\n").substr(5) +
                        " --runs 20 --show 1");
  EXPECT_EQ(won.exit_code, 0) << won.err << won.out;
  EXPECT_NE(won.out.find("0 violations (c: 0)"), std::string::npos) << won.out;
  auto lost = run_gotiga("simulate" + synth("sim_lost", "c: G ({Arm.v == 2} -> {Arm.x > 2})\n").substr(5) +
                         " --runs 20");
  EXPECT_EQ(lost.exit_code, 1) << lost.err << lost.out;
}

TEST(LocalAtoms, MtlWritesAFileWithTheMovedDeclarations) {
  const std::string platform = write_temp("mtl_arm.xml", arm);
  const std::string constraints = write_temp("mtl_local.mtl", "c: G ({Arm.v == 2} -> {Arm.x > 2})\n");
  const std::string xml = write_temp("mtl_local_out.xml", "");
  auto r = run_gotiga("mtl '" + constraints + "' --platform '" + platform + "' -o '" + xml + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const std::string text = slurp(xml);
  EXPECT_NE(text.find("clock Arm_x;"), std::string::npos) << text;
  EXPECT_NE(text.find("int[0,3] Arm_v = 0;"), std::string::npos) << text;
  EXPECT_NE(text.find("Arm_x = 0, Arm_v = 1"), std::string::npos) << text;
  auto check = run_gotiga("check '" + xml + "'");
  EXPECT_EQ(check.exit_code, 0) << check.err << check.out;
}

TEST(LocalAtoms, UnknownNamesAreErrorsAtTheAtom) {
  auto process = run_gotiga(synth("bad_process", "c: G ({Amr.v == 2} -> done)\n"));
  EXPECT_EQ(process.exit_code, 2);
  EXPECT_NE(
      process.err.find("bad_process.mtl:1:8: error: the atom reads 'Amr.v', but the plant has no process "
                       "named 'Amr' (did you mean 'Arm'?)"),
      std::string::npos)
      << process.err;
  auto member = run_gotiga(synth("bad_member", "c: G (done -> {Arm.vv == 2})\n"));
  EXPECT_EQ(member.exit_code, 2);
  EXPECT_NE(
      member.err.find("bad_member.mtl:1:20: error: the atom reads 'Arm.vv', but template Arm of process "
                      "Arm has no location, variable or clock named 'vv' (did you mean 'v'?)"),
      std::string::npos)
      << member.err;
  auto mtl = run_gotiga("mtl '" + write_temp("bad_mtl.mtl", "c: G (done -> {Arm.y > 1})\n") +
                        "' --platform '" + write_temp("bad_mtl.xml", arm) + "'");
  EXPECT_EQ(mtl.exit_code, 2);
  EXPECT_NE(mtl.err.find("bad_mtl.mtl:1:20: error: the atom reads 'Arm.y'"), std::string::npos) << mtl.err;
}

// Several instances of one template: which one's local would the atom read?
TEST(LocalAtoms, ATemplateWithSeveralInstancesIsRefused) {
  std::string two = arm;
  two.replace(two.find("<system>system Arm;</system>"), std::string("<system>system Arm;</system>").size(),
              "<system>A1 = Arm(); A2 = Arm();\nsystem A1, A2;</system>");
  auto r = run_gotiga("synth --platform '" + write_temp("two_arms.xml", two) + "' --constraints '" +
                      write_temp("two_arms.mtl", "c: G (done -> {A1.x > 1})\n") + "' --goal done");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(
      r.err.find("two_arms.mtl:1:16: error: the atom reads 'A1.x', local to template Arm, which has several "
                 "instances"),
      std::string::npos)
      << r.err;
}
