// Errors in composed inputs point once at the user's file or flag: atoms at
// their position in the .mtl file (not in the generated observers, not once
// per grounded instance or observer edge), --goal at its own column (not in
// the generated objective).

#include <gtest/gtest.h>

#include "support/examples.hpp"
#include "support/run_command.hpp"

namespace {

using namespace gotiga::testing;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

void expect_errors_at(const std::string& args, const std::vector<std::string>& positions,
                      const std::string& what) {
  auto r = run_gotiga(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err << r.out;
  EXPECT_EQ(count(r.err, "error: "), positions.size()) << r.err;
  for (const auto& p : positions)
    EXPECT_NE(r.err.find(p + ": error: "), std::string::npos) << p << "\n" << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
}

const std::string program_and_arm =
    "--program '" + carrier_bot_program + "' --platform '" + carrier_bot_arm + "'";

// The arm with a template-local variable b, a global clock, an array and a channel.
std::string arm_with_names() {
  std::string text = slurp(carrier_bot_arm);
  text.replace(text.find("bool Calibrated = false;"), 24,
               "bool Calibrated = false;\nclock gc;\nint arr[2];\nchan ch;");
  text.replace(text.find("<declaration>clock c;</declaration>"), 35,
               "<declaration>clock c; int b;</declaration>");
  return write_temp("positions_arm.xml", text);
}

}  // namespace

TEST(SynthPositions, AMisspeltFluentUnderQuantifiersIsReportedOnce) {
  const std::string mtl =
      write_temp("typo.mtl",
                 "typo: G (exists (Location l) RAtt(l))\n"
                 "typo2: G (forall (Location l) forall (Object o) (At(o, l) -> Holdin(o)))\n");
  expect_errors_at("synth " + program_and_arm + " --constraints '" + mtl + "'",
                   {mtl + ":1:30", mtl + ":2:62"}, "'RAtt' is not a fluent of the program");
  expect_errors_at("mtl '" + mtl + "' --program '" + carrier_bot_program + "'",
                   {mtl + ":1:30", mtl + ":2:62"}, "'Holdin' is not a fluent of the program");
}

TEST(SynthPositions, GoalErrorsPointIntoTheFlag) {
  const std::string arm = "--platform '" + carrier_bot_arm + "'";
  expect_errors_at("synth " + arm + " --goal 'Calibrated &&'", {"--goal:1:14"}, "expected an expression");
  expect_errors_at("synth " + arm + " --goal 'Calibratd'", {"--goal:1:1"}, "unknown identifier 'Calibratd'");
  expect_errors_at("simulate " + arm + " --goal 'Calibrated && Arm.nowhere'", {"--goal:1:18"}, "nowhere");
}

TEST(SynthPositions, AtomsTheObserversCannotReadAreRefusedOnceAtTheAtom) {
  const std::string arm = "--program '" + carrier_bot_program + "' --platform '" + arm_with_names() + "'";
  const std::string idents = write_temp("idents.mtl", "a: G gc\nb: G arr\nc: G ch\n");
  expect_errors_at("synth " + arm + " --constraints '" + idents + "'",
                   {idents + ":1:6", idents + ":2:6", idents + ":3:6"},
                   "channel 'ch' cannot be used as a value");
  const std::string unknown = write_temp("unknown.mtl", "u: G {Arm.nosuch}\n");
  expect_errors_at("synth " + arm + " --constraints '" + unknown + "'", {unknown + ":1:11"}, "nosuch");
}

TEST(SynthPositions, LocationAtomsOfATemplateWithSeveralInstances) {
  const std::string two = write_temp("two.xml", R"(<?xml version="1.0" encoding="utf-8"?>
<nta>
  <declaration>bool done = false;</declaration>
  <template>
    <name>T</name>
    <location id="id0"><name>a</name></location>
    <location id="id1"><name>b</name></location>
    <init ref="id0"/>
    <transition><source ref="id0"/><target ref="id1"/><label kind="assignment">done = true</label></transition>
  </template>
  <system>T1 = T();
T2 = T();
system T1, T2;</system>
</nta>
)");
  const std::string mtl = write_temp("two.mtl", "c: G !{T1.b} & G !{T2.b}\n");
  expect_errors_at("synth --platform '" + two + "' --constraints '" + mtl + "'",
                   {mtl + ":1:7", mtl + ":1:19"}, "whose template T has several instances (T1, T2)");
}
