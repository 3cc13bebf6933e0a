// `gotiga golog`: output files, summary/JSON, exit codes 2 (bad input) and 3 (cap).

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "support.hpp"
#include "support/run_command.hpp"

namespace gotiga::golog {
namespace {

using gotiga::testing::run_gotiga;

std::string temp(const std::string& name) {
  return std::string(::testing::TempDir()) + "golog_cli_" + name;
}

TEST(GologCli, WritesXmlAndDotAndPrintsTheSize) {
  std::string xml = temp("cb.xml"), dot = temp("cb.dot");
  std::remove(xml.c_str());
  auto r = run_gotiga("golog '" + golog::testing::example_path("carrier-bot") + "' -o '" + xml + "' --dot '" +
                      dot + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("5 locations, 4 edges, 1 clocks, 10 atoms, 1 final, 0 dead ends"), std::string::npos)
      << r.out;
  std::string text = gotiga::testing::slurp(xml);
  EXPECT_NE(text.find(">Program</name>"), std::string::npos);
  EXPECT_NE(text.find("program_action = ACT_s_goto_m1_m2"), std::string::npos);
  EXPECT_NE(gotiga::testing::slurp(dot).find("digraph"), std::string::npos);
}

TEST(GologCli, JsonSizeReport) {
  auto r = run_gotiga("golog '" + golog::testing::example_path("tacos-camera") + "' --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"locations\": 25, \"edges\": 40, \"clocks\": 2"), std::string::npos) << r.out;
}

TEST(GologCli, BadInputExitsWithTwoAndPosition) {
  std::string bad = temp("bad.golog");
  std::ofstream(bad) << "symbol domain D = { a }\nprocedure main() { solve(1, r()) x(); }\n";
  std::string xml = temp("bad.xml");
  std::remove(xml.c_str());
  auto r = run_gotiga("golog '" + bad + "' -o '" + xml + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.golog:2:20: error: `solve` is not supported"), std::string::npos) << r.err;
  EXPECT_TRUE(gotiga::testing::slurp(xml).empty()) << "no output file on bad input";
}

TEST(GologCli, LocationCapExitsWithThree) {
  auto r = run_gotiga("golog '" + golog::testing::example_path("tacos-camera") + "' --max-locations 10");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("more than 10 locations"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace gotiga::golog
