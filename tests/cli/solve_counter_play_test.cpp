// `gotiga solve` on lost control: queries: one play of the environment's
// counter-strategy, confirmed by re-simulation, ending where the query's
// predicate fails (text and JSON "counter_play"), the same every run; and
// no play printed when every play was cut at the step limit.

#include <gtest/gtest.h>

#include <string>

#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using gotiga::testing::run_gotiga;
using gotiga::testing::TempDir;

namespace {

std::string corpus(const std::string& rel) {
  return std::string("'") + GOTIGA_SHARED_DIR + "/uppaal-corpus/" + rel + "'";
}
bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// P: A (x<=2) -(environment, x>=1)-> B (x<=3), a dead end; A -(controller, x>5)-> Goal is never enabled.
const std::string stuck_model =
    "<nta>\n<declaration></declaration>\n<template>\n<name>P</name>\n<declaration>clock x;</declaration>\n"
    "<location id=\"a\"><name>A</name><label kind=\"invariant\">x&lt;=2</label></location>\n"
    "<location id=\"b\"><name>B</name><label kind=\"invariant\">x&lt;=3</label></location>\n"
    "<location id=\"g\"><name>Goal</name></location>\n<init ref=\"a\"/>\n"
    "<transition><source ref=\"a\"/><target ref=\"g\"/><label kind=\"guard\">x&gt;5</label></transition>\n"
    "<transition controllable=\"false\"><source ref=\"a\"/><target ref=\"b\"/>"
    "<label kind=\"guard\">x&gt;=1</label></transition>\n"
    "</template>\n<system>system P;</system>\n</nta>\n";

}  // namespace

TEST(SolveCounterPlay, ConcurUntilLostByTheEnvironmentsMoveToL2) {
  // concur05 query 5: control: A[ not (Main.L2 or Main.L4) U Main.goal ], NOT satisfied.
  const std::string command =
      "solve " + corpus("tiga/concur05.xml") + " " + corpus("tiga/concur05.q") + " --query 5";
  auto r = run_gotiga(command);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(has(r.out, "Property is NOT satisfied.\ncounter-play the safety predicate p fails (t=1/2)"))
      << r.out;
  EXPECT_TRUE(has(r.out, "confirmed by re-simulating it on exact clocks against the model")) << r.out;
  EXPECT_TRUE(has(r.out, "  0. t=0 start (Main.L0) Main.x=0\n")) << r.out;
  EXPECT_TRUE(
      has(r.out, "       environment: Main L0 -> L2\n  end: t=1/2 (Main.L2) Main.x=0   <- p fails here\n"))
      << r.out;
  // Fixed seeds and ranking: the same play every run.
  EXPECT_EQ(run_gotiga(command).out, r.out);

  auto j = run_gotiga(command + " --json");
  EXPECT_EQ(j.exit_code, 1) << j.out << j.err;
  EXPECT_TRUE(has(j.out, "\"counter_play\": {\"violates\": \"the safety predicate p fails\"")) << j.out;
  EXPECT_TRUE(has(j.out, "\"confirmed_by\": [\"exact_resimulation\"]")) << j.out;
  EXPECT_TRUE(
      has(j.out, "{\"by\": \"environment\", \"process\": \"Main\", \"from\": \"L0\", \"to\": \"L2\"}"))
      << j.out;
  EXPECT_TRUE(has(j.out, "\"end\": {\"time\": \"1/2\", \"state\": \"(Main.L2) Main.x=0\"}")) << j.out;
}

TEST(SolveCounterPlay, StrictBoundOfTheStayPredicateFailsAtItsBoundary) {
  // concur05 query 17: control: A[ Main.x<2 U Main.goal ]: p fails at x == 2 exactly.
  auto r =
      run_gotiga("solve " + corpus("tiga/concur05.xml") + " " + corpus("tiga/concur05.q") + " --query 17");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(has(r.out, "counter-play the safety predicate p fails (t=2)")) << r.out;
  EXPECT_TRUE(has(r.out, "  end: t=2 (Main.L0) Main.x=2   <- p fails here\n")) << r.out;
}

TEST(SolveCounterPlay, GoalNeverReachedWhereNobodyCanMove) {
  TempDir dir;
  const std::string m = dir.write("stuck.xml", stuck_model);
  const std::string q = dir.write("stuck.q", "control: A<> P.Goal\n\ncontrol: A[] not P.B\n");
  auto r = run_gotiga("solve " + m + " " + q);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(has(r.out,
                  "Query 1: control: A<> P.Goal\nProperty is NOT satisfied.\n"
                  "counter-play the goal q is never reached (t=3)"))
      << r.out;
  EXPECT_TRUE(has(r.out,
                  "       environment: P A -> B\n  end: t=3 (P.B) P.x=3   <- nobody can move and time "
                  "cannot pass; q does not hold\n"))
      << r.out;
  // A[] not P.B: the environment moves to B as soon as its guard x>=1 allows.
  EXPECT_TRUE(has(
      r.out, "  1. t=1 (P.B) P.x=1\n       environment: P A -> B\n  end: t=1 (P.B) P.x=1   <- p fails here"))
      << r.out;
  auto j = run_gotiga("solve " + m + " " + q + " --json --query 1");
  EXPECT_TRUE(has(j.out, "\"counter_play\": {\"violates\": \"the goal q is never reached\"")) << j.out;
}

TEST(SolveCounterPlay, PlaysCutAtTheStepLimitAreNeverPrinted) {
  // concur05 query 12: control: A<> Main.L4: the environment keeps the play away from L4 forever,
  // so every play is cut at the step limit, which proves nothing.
  auto r =
      run_gotiga("solve " + corpus("tiga/concur05.xml") + " " + corpus("tiga/concur05.q") + " --query 12");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(has(r.out,
                  "counter-play none printed: none of 64 counter-plays was confirmed by re-simulation (64 "
                  "cut at 300 steps"))
      << r.out;
  EXPECT_FALSE(has(r.out, "<- ")) << r.out;
  auto j = run_gotiga("solve " + corpus("tiga/concur05.xml") + " " + corpus("tiga/concur05.q") +
                      " --query 12 --json");
  EXPECT_TRUE(has(j.out, "\"counter_play\": null, \"counter_play_note\": ")) << j.out;
}
