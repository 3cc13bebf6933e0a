// --max-states stops verify, solve and synth with exit 3; the statistics they
// print (text and --json) are the counts of the stopped search, never 0.

#include <gtest/gtest.h>

#include <regex>

#include "support/run_command.hpp"

using namespace gotiga::testing;

namespace {

std::string source(const std::string& path) {
  std::string quoted = "'";
  quoted += GOTIGA_SOURCE_DIR;
  quoted += '/';
  quoted += path;
  quoted += '\'';
  return quoted;
}

// The first whole number after `key` in `text` (-1 if there is none).
long number_after(const std::string& text, const std::string& key) {
  const auto at = text.find(key);
  if (at == std::string::npos) return -1;
  std::smatch m;
  const std::string rest = text.substr(at + key.size());
  if (!std::regex_search(rest, m, std::regex("[0-9]+"))) return -1;
  return std::stol(m.str());
}

const char* const limit = " --max-states 5";

}  // namespace

TEST(StateLimit, VerifyReportsTheStoppedSearchsCounts) {
  const std::string model = source("examples/uppaal/robot-door.xml") + " --query 3";
  auto text = run_gotiga("verify " + model + limit);
  EXPECT_EQ(text.exit_code, 3) << text.out << text.err;
  EXPECT_NE(text.out.find("UNDECIDED"), std::string::npos) << text.out;
  EXPECT_GT(number_after(text.out, "states explored:"), 0) << text.out;
  EXPECT_GT(number_after(text.out, "zones stored:"), 5) << text.out;
  auto json = run_gotiga("verify " + model + limit + " --json");
  EXPECT_EQ(json.exit_code, 3) << json.out << json.err;
  EXPECT_NE(json.out.find("\"status\": \"limit\""), std::string::npos) << json.out;
  EXPECT_GT(number_after(json.out, "\"explored\":"), 0) << json.out;
  EXPECT_GT(number_after(json.out, "\"stored\":"), 5) << json.out;
  EXPECT_GT(number_after(json.out, "\"memory_bytes\":"), 0) << json.out;
}

TEST(StateLimit, SolveReportsTheStoppedGamesStates) {
  const std::string model = source("examples/uppaal/robot-door.xml");
  auto text = run_gotiga("solve " + model + " --query 1" + limit);
  EXPECT_EQ(text.exit_code, 3) << text.out << text.err;
  EXPECT_NE(text.out.find("(5 symbolic states stored)"), std::string::npos) << text.out;
  auto json = run_gotiga("solve " + model + " --query 1" + limit + " --json");
  EXPECT_EQ(json.exit_code, 3) << json.out << json.err;
  EXPECT_NE(json.out.find("\"status\": \"limit\""), std::string::npos) << json.out;
  EXPECT_EQ(number_after(json.out, "\"states\":"), 5) << json.out;
  // A plain query of the same model goes through the model checker.
  auto plain = run_gotiga("solve " + model + " --query 3" + limit + " --json");
  EXPECT_EQ(plain.exit_code, 3) << plain.out << plain.err;
  EXPECT_GT(number_after(plain.out, "\"states\":"), 5) << plain.out;
}

TEST(StateLimit, SynthReportsTheStoppedGamesStates) {
  const std::string inputs = "--program " + source("examples/carrier-bot/program.golog") + " --platform " +
                             source("examples/carrier-bot/arm.xml") + " --constraints " +
                             source("examples/carrier-bot/constraints.mtl") + limit;
  auto text = run_gotiga("synth " + inputs);
  EXPECT_EQ(text.exit_code, 3) << text.out << text.err;
  EXPECT_NE(text.out.find("Property is UNDECIDED"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find(" clocks, 5 symbolic states"), std::string::npos) << text.out;
  EXPECT_NE(text.err.find("resource limit"), std::string::npos) << text.err;
  auto json = run_gotiga("synth " + inputs + " --json --strategy json");
  EXPECT_EQ(json.exit_code, 3) << json.out << json.err;
  EXPECT_NE(json.out.find("\"verdict\": \"undecided\""), std::string::npos) << json.out;
  EXPECT_EQ(number_after(json.out, "\"states\":"), 5) << json.out;
  EXPECT_NE(json.out.find("\"exit_code\": 3"), std::string::npos) << json.out;
}

// The successor limit stops the game search the way the state limit does:
// the same report, undecided, exit 3 (and a JSON summary with --json).
TEST(StateLimit, SynthReportsASuccessorLimitAsUndecided) {
  const std::string inputs = "--program " + source("examples/carrier-bot/program.golog") + " --platform " +
                             source("examples/carrier-bot/arm.xml") + " --constraints " +
                             source("examples/carrier-bot/constraints.mtl") + " --max-successors 1";
  auto text = run_gotiga("synth " + inputs);
  EXPECT_EQ(text.exit_code, 3) << text.out << text.err;
  EXPECT_NE(text.out.find("Property is UNDECIDED"), std::string::npos) << text.out;
  EXPECT_NE(text.err.find("--max-successors"), std::string::npos) << text.err;
  auto json = run_gotiga("synth " + inputs + " --json");
  EXPECT_EQ(json.exit_code, 3) << json.out << json.err;
  EXPECT_NE(json.out.find("\"verdict\": \"undecided\""), std::string::npos) << json.out;
}
