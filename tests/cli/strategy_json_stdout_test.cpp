// `--strategy json` without --json: stdout is the strategy alone, one JSON
// document a program can parse; the verdict and summary lines go to stderr.

#include <gtest/gtest.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <sstream>

#include "support/run_command.hpp"

using gotiga::testing::run_gotiga;

namespace {

const std::string examples = std::string(GOTIGA_SOURCE_DIR) + "/examples/";

// Parses `text` as one JSON document (throws if it is not one).
boost::property_tree::ptree parse_json(const std::string& text) {
  std::istringstream in(text);
  boost::property_tree::ptree tree;
  boost::property_tree::read_json(in, tree);
  return tree;
}

}  // namespace

TEST(StrategyJsonStdout, SynthPrintsOnlyTheStrategyOnStdout) {
  const std::string dir = examples + "carrier-bot/";
  auto r = run_gotiga("synth --program '" + dir + "program.golog' --platform '" + dir +
                      "arm.xml' --constraints '" + dir + "constraints.mtl' --strategy json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  boost::property_tree::ptree tree;
  ASSERT_NO_THROW(tree = parse_json(r.out)) << r.out;
  EXPECT_EQ(tree.get<std::string>("player"), "controller");
  EXPECT_FALSE(tree.get_child("states").empty());
  // The summary is still shown, on stderr.
  EXPECT_NE(r.err.find("Property is satisfied"), std::string::npos) << r.err;
}

TEST(StrategyJsonStdout, SolvePrintsOnlyTheStrategyOnStdout) {
  auto r = run_gotiga("solve '" + examples + "uppaal/robot-door.xml' --query 1 --strategy json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  boost::property_tree::ptree tree;
  ASSERT_NO_THROW(tree = parse_json(r.out)) << r.out;
  EXPECT_EQ(tree.get<std::string>("player"), "controller");
  EXPECT_NE(r.err.find("Property is satisfied"), std::string::npos) << r.err;
}
