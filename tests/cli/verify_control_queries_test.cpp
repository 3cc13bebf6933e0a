// `gotiga verify` given timed-game (`control:`) queries: it answers the plain
// queries, says for each control query that `gotiga solve` answers it, and
// exits by the plain queries alone (2 when only control queries were selected).

#include <gtest/gtest.h>

#include <string>

#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using gotiga::testing::run_gotiga;
using gotiga::testing::TempDir;

namespace {

const std::string model =
    "<nta>\n<declaration>clock x;</declaration>\n<template>\n<name>P</name>\n"
    "<location id=\"id0\"><name>A</name></location>\n<location id=\"id1\"><name>B</name></location>\n"
    "<init ref=\"id0\"/>\n<transition><source ref=\"id0\"/><target ref=\"id1\"/></transition>\n"
    "</template>\n<system>system P;</system>\n</nta>\n";

std::size_t count(const std::string& text, const std::string& word) {
  std::size_t n = 0;
  for (std::size_t p = text.find(word); p != std::string::npos; p = text.find(word, p + 1)) ++n;
  return n;
}

}  // namespace

TEST(VerifyControlQueries, PlainQueriesAreAnsweredAndEachControlQueryPointsAtSolve) {
  TempDir dir;
  const std::string m = dir.write("m.xml", model);
  const std::string q = dir.write("m.q", "E<> P.B\n\ncontrol: A<> P.B\n\nA[] true\n\ncontrol: A[] P.A\n");
  auto r = run_gotiga("verify " + m + " " + q);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(count(r.out, "Property is satisfied."), 2u) << r.out;
  EXPECT_NE(r.err.find("m.q:3:1: warning: 'control: A<>' is a timed-game query, answered by `gotiga solve " +
                       m + " " + q + " --query 2`"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("m.q:7:1: warning: 'control: A[]' is a timed-game query, answered by `gotiga solve " +
                       m + " " + q + " --query 4`"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("error"), std::string::npos) << r.err;

  auto j = run_gotiga("verify " + m + " " + q + " --json");
  EXPECT_EQ(j.exit_code, 0) << j.err;
  EXPECT_EQ(count(j.out, "\"status\": \"needs_solve\""), 2u) << j.out;
  EXPECT_NE(j.out.find("\"exit_code\": 0"), std::string::npos) << j.out;
}

TEST(VerifyControlQueries, AFalsePlainQueryStillExitsOne) {
  TempDir dir;
  const std::string m = dir.write("m.xml", model);
  const std::string q = dir.write("m.q", "control: A<> P.B\n\nA[] P.A\n");
  auto r = run_gotiga("verify " + m + " " + q);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("Property is NOT satisfied."), std::string::npos) << r.out;
}

TEST(VerifyControlQueries, OnlyControlQueriesExitTwoBecauseNothingWasChecked) {
  TempDir dir;
  const std::string m = dir.write("m.xml", model);
  const std::string q = dir.write("m.q", "E<> P.B\n\ncontrol: A<> P.B\n");
  auto one = run_gotiga("verify " + m + " " + q + " --query 2");
  EXPECT_EQ(one.exit_code, 2) << one.out << one.err;
  EXPECT_NE(one.err.find("answered by `gotiga solve"), std::string::npos) << one.err;
  EXPECT_EQ(one.out.find("satisfied"), std::string::npos) << one.out;
  const std::string only = dir.write("only.q", "control: A<> P.B\n");
  EXPECT_EQ(run_gotiga("verify " + m + " " + only).exit_code, 2);
}

// The suggested command can be pasted into a shell: a path with a space is quoted.
TEST(VerifyControlQueries, TheSuggestedSolveCommandQuotesPathsWithSpaces) {
  TempDir dir;
  const std::string m = dir.write("my model.xml", model);
  const std::string q = dir.write("my queries.q", "control: A<> P.B\n");
  auto r = run_gotiga("verify '" + m + "' '" + q + "'");
  EXPECT_NE(r.err.find("answered by `gotiga solve '" + m + "' '" + q + "' --query 1`"), std::string::npos)
      << r.err;
}
