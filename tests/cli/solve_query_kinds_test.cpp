// `gotiga solve` on the query kinds beyond the plain control: games: their
// verdicts, text and JSON, exit codes, and the refusals of the kinds not
// supported (by name, at the query's position, exit 2).

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using gotiga::testing::run_gotiga;
using gotiga::testing::TempDir;

namespace {

// P: A -(controller, x<=1)-> Goal, A -(environment, x>1)-> Goal; Dead: no way out.
const std::string model =
    "<nta>\n<declaration></declaration>\n<template>\n<name>P</name>\n<declaration>clock x;</declaration>\n"
    "<location id=\"a\"><name>A</name></location>\n<location id=\"g\"><name>Goal</name></location>\n"
    "<location id=\"d\"><name>Dead</name></location>\n<init ref=\"a\"/>\n"
    "<transition><source ref=\"a\"/><target ref=\"g\"/><label kind=\"guard\">x&lt;=1</label></transition>\n"
    "<transition controllable=\"false\"><source ref=\"a\"/><target ref=\"g\"/>"
    "<label kind=\"guard\">x&gt;1</label></transition>\n"
    "</template>\n<system>system P;</system>\n</nta>\n";

}  // namespace

TEST(SolveQueryKinds, CooperativeVerdictTextAndJson) {
  TempDir dir;
  const std::string m = dir.write("m.xml", model);
  const std::string q = dir.write("m.q", "E<> control: A<> P.Goal\n\nE<> control: A<> P.Dead\n");
  auto r = run_gotiga("solve " + m + " " + q + " --strategy text");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;  // the second is not satisfied
  EXPECT_NE(r.out.find("Query 1: E<> control: A<> P.Goal\nProperty is satisfied.\nWinning is guaranteed: the "
                       "controller wins alone from the initial state.\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(
      r.out.find("Winning is guaranteed in (P.x <= 1).\nWinning is possible in (1 < P.x).\nWhen you are in "
                 "(1 < P.x),\n  hope the environment takes transition P.A->P.Goal"),
      std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("Query 2: E<> control: A<> P.Dead\nProperty is NOT satisfied.\n"), std::string::npos)
      << r.out;

  auto j = run_gotiga("solve " + m + " " + q + " --query 1 --json --strategy json");
  EXPECT_EQ(j.exit_code, 0) << j.err;
  EXPECT_NE(j.out.find("\"kind\": \"E<> control: A<>\", \"status\": \"satisfied\""), std::string::npos)
      << j.out;
  EXPECT_NE(j.out.find("\"guaranteed\": true, \"possible\": true"), std::string::npos) << j.out;
  EXPECT_NE(j.out.find("\"possible\": \"(1 < P.x)\", \"rules\": [{\"zone\": \"(1 < P.x)\", \"action\": "
                       "\"P.A->P.Goal { x>1, tau, 1 }\", \"player\": \"environment\"}]"),
            std::string::npos)
      << j.out;
}

TEST(SolveQueryKinds, CooperativeOnlyPossibleFromTheInitialState) {
  TempDir dir;
  const std::string m = dir.write("m.xml", model);
  // Goal only after x > 1 through A[ P.x > 1 U ... ]: the controller's edge needs x <= 1.
  const std::string q = dir.write("m.q", "E<> control: A[ P.x > 1 || P.A U P.Goal && P.x > 1 ]\n");
  auto r = run_gotiga("solve " + m + " " + q);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(
      r.out.find("Property is satisfied.\nWinning is only possible: from the initial state the controller "
                 "needs the environment's help.\n"),
      std::string::npos)
      << r.out;
}

TEST(SolveQueryKinds, CooperativeHasNoControllerToRecheck) {
  TempDir dir;
  const std::string m = dir.write("m.xml", model);
  const std::string q = dir.write("m.q", "E<> control: A<> P.Goal\n");
  auto r = run_gotiga("solve " + m + " " + q + " --recheck");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("no controller to re-check"), std::string::npos) << r.err;
}

TEST(SolveQueryKinds, BuchiVerdictTextAndJson) {
  TempDir dir;
  // Q: A -(x>=1, x=0)-> B (left at once) -> A: B again every time unit.
  const std::string m = dir.write(
      "q.xml",
      "<nta>\n<declaration></declaration>\n<template>\n<name>Q</name>\n<declaration>clock x;</declaration>\n"
      "<location id=\"a\"><name>A</name></location>\n<location id=\"b\"><name>B</name>"
      "<label kind=\"invariant\">x&lt;=0</label></location>\n<init ref=\"a\"/>\n"
      "<transition><source ref=\"a\"/><target ref=\"b\"/><label kind=\"guard\">x&gt;=1</label>"
      "<label kind=\"assignment\">x=0</label></transition>\n"
      "<transition><source ref=\"b\"/><target ref=\"a\"/></transition>\n"
      "</template>\n<system>system Q;</system>\n</nta>\n");
  const std::string q = dir.write("q.q", "control: A[] A<> Q.B\n\ncontrol: A[] (Q.x < 1 && A<> Q.B)\n");
  auto r = run_gotiga("solve " + m + " " + q + " --strategy text");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("Query 1: control: A[] A<> Q.B\nProperty is satisfied.\n(Büchi objective; time must "
                       "diverge"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("State: ( Q.A gotiga_Divergence.Run )\nWinning in "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Query 2: control: A[] (Q.x < 1 && A<> Q.B)\nProperty is NOT satisfied.\n"),
            std::string::npos)
      << r.out;
  auto j = run_gotiga("solve " + m + " " + q + " --query 1 --json");
  EXPECT_EQ(j.exit_code, 0) << j.err;
  EXPECT_NE(j.out.find("\"kind\": \"control: A[] A<>\", \"status\": \"satisfied\""), std::string::npos)
      << j.out;
  EXPECT_NE(j.out.find("\"fixpoint_rounds\": "), std::string::npos) << j.out;
}

// Each query kind not supported yet is refused by name at its position, exit
// 2; never a syntax error, never "Property is not checked".
TEST(SolveQueryKinds, UnsupportedKindsAreRefusedByNameAtTheirPosition) {
  TempDir dir;
  const std::string m = dir.write("m.xml", model);
  const std::vector<std::pair<std::string, std::string>> kinds = {
      {"{P.x, P.A} control: A<> P.Goal",
       "partial-observation queries ({o1, ...} control:) are not supported yet"},
      {"E<> control: A[] P.A", "cooperative safety and Büchi queries"},
      {"E<> control: A[ P.A W P.Goal ]", "cooperative safety and Büchi queries"},
  };
  for (const auto& [formula, message] : kinds) {
    const std::string q = dir.write("m.q", "control: A<> P.Goal\n\n" + formula + "\n");
    auto r = run_gotiga("solve " + m + " " + q);
    EXPECT_EQ(r.exit_code, 2) << formula << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(q + ":3:1: error: " + message), std::string::npos) << formula << "\n" << r.err;
    EXPECT_NE(r.out.find("Query 2: " + formula + "\nQuery kind not supported: " + message), std::string::npos)
        << formula << "\n"
        << r.out;
    EXPECT_EQ(r.out.find("Property is not checked"), std::string::npos) << r.out;
    EXPECT_EQ(r.err.find("expected"), std::string::npos) << r.err;  // no syntax error
    // The supported query next to it is still answered.
    EXPECT_NE(r.out.find("Query 1: control: A<> P.Goal\nProperty is"), std::string::npos) << r.out;
  }
}

// control_t*: the optimal time in the text and in JSON, a bound u too small
// (not satisfied, said so), the strategy of the bounded game; .q files and
// embedded queries alike; a malformed one is an error at its position.
TEST(SolveQueryKinds, TimeOptimalTextAndJson) {
  TempDir dir;
  // The controller leaves A from x = 1 (x >= 1); the environment may divert
  // to C while x <= 1 (x reset), from where Goal needs x > 2: 3, not attained.
  const std::string m = dir.write(
      "t.xml",
      "<nta>\n<declaration></declaration>\n<template>\n<name>P</name>\n<declaration>clock x;</declaration>\n"
      "<location id=\"a\"><name>A</name></location>\n<location id=\"g\"><name>Goal</name></location>\n"
      "<location id=\"c\"><name>C</name></location>\n<init ref=\"a\"/>\n"
      "<transition><source ref=\"a\"/><target ref=\"g\"/><label kind=\"guard\">x&gt;=1</label></transition>\n"
      "<transition controllable=\"false\"><source ref=\"a\"/><target ref=\"c\"/>"
      "<label kind=\"guard\">x&lt;=1</label><label kind=\"assignment\">x=0</label></transition>\n"
      "<transition><source ref=\"c\"/><target ref=\"g\"/><label kind=\"guard\">x&gt;2</label></transition>\n"
      "</template>\n<system>system P;</system>\n<queries><query><formula>control_t*(10): A[ not P.C U P.Goal "
      "]"
      "</formula></query></queries>\n</nta>\n");
  const std::string q = dir.write("t.q", "control_t*: A<> P.Goal\n\ncontrol_t*(3, 0): A<> P.Goal\n");
  auto r = run_gotiga("solve " + m + " " + q + " --strategy text");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(
      r.out.find("Query 1: control_t*: A<> P.Goal\nProperty is satisfied.\nOptimal time: 3, not attained"),
      std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("take transition P.C->P.Goal"), std::string::npos) << r.out;
  EXPECT_NE(
      r.out.find("Query 2: control_t*(3, 0): A<> P.Goal\nProperty is NOT satisfied.\n(Time-optimal: the "
                 "controller cannot guarantee q within the bound u = 3"),
      std::string::npos)
      << r.out;
  auto j = run_gotiga("solve " + m + " " + q + " --query 1 --json");
  EXPECT_EQ(j.exit_code, 0) << j.err;
  EXPECT_NE(j.out.find("\"kind\": \"control_t*\", \"status\": \"satisfied\""), std::string::npos) << j.out;
  EXPECT_NE(j.out.find("\"optimal_time\": {\"value\": 3, \"attained\": false}, \"time_bound\": null"),
            std::string::npos)
      << j.out;
  // The embedded query forbids C, and the controller cannot leave A before
  // x = 1 while the environment may divert up to then: lost within u = 10.
  auto e = run_gotiga("solve " + m + " --json");
  EXPECT_EQ(e.exit_code, 1) << e.out << e.err;
  EXPECT_NE(e.out.find("\"optimal_time\": null, \"time_bound\": 10"), std::string::npos) << e.out;
  const std::string bad = dir.write("bad.q", "control_t*: A[] P.A\n");
  auto b = run_gotiga("solve " + m + " " + bad);
  EXPECT_EQ(b.exit_code, 2) << b.out << b.err;
  EXPECT_NE(b.err.find(bad + ":1:"), std::string::npos) << b.err;
  EXPECT_NE(b.err.find("expected A<> q or A[ p U q ] after control_t*:"), std::string::npos) << b.err;
}

// A state limit stops the cooperative and Büchi solvers like every search:
// the query is undecided (exit 3, naming the option), never a crash.
TEST(SolveQueryKinds, AStateLimitLeavesCooperativeAndBuchiQueriesUndecided) {
  TempDir dir;
  const std::string m = dir.write("m.xml", model);
  for (const std::string query : {"E<> control: A<> P.Goal", "control: A[] A<> P.Goal"}) {
    const std::string q = dir.write("m.q", query + "\n");
    auto r = run_gotiga("solve " + m + " " + q + " --max-states 1");
    EXPECT_EQ(r.exit_code, 3) << query << "\n" << r.out << r.err;
    EXPECT_NE((r.out + r.err).find("--max-states"), std::string::npos) << query << "\n" << r.out << r.err;
    auto j = run_gotiga("solve " + m + " " + q + " --max-states 1 --json");
    EXPECT_EQ(j.exit_code, 3) << j.out << j.err;
    EXPECT_NE(j.out.find("\"status\": \"limit\""), std::string::npos) << query << "\n" << j.out;
  }
}
