// gotiga solve --recheck / --controller: exit codes, output, the written
// closed loop (it loads with `gotiga check` and verifies with `gotiga verify`).

#include <gtest/gtest.h>

#include <cstdio>

#include "support/run_command.hpp"

using namespace gotiga::testing;

namespace {

std::string corpus(const std::string& name) {
  return std::string(GOTIGA_SHARED_DIR) + "/uppaal-corpus/tiga/" + name;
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
