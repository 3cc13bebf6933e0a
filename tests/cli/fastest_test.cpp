// `synth --fastest` and `simulate --fastest` on the carrier bot
// (examples/carrier-bot): the least worst-case completion time, 12 and not
// attained (the pick may start only after 10, since the calibration started
// at 0, and lasts up to 2), in text and JSON; no simulated run takes longer.

#include <gtest/gtest.h>

#include <string>

#include "support/run_command.hpp"

using gotiga::testing::run_gotiga;

namespace {

std::string carrier_bot() {
  const std::string dir = std::string(GOTIGA_SOURCE_DIR) + "/examples/carrier-bot/";
  return "--program " + dir + "program.golog --platform " + dir + "arm.xml --constraints " + dir +
         "constraints.mtl";
}

}  // namespace

TEST(Fastest, SynthPrintsTheLeastCompletionTime) {
  auto r = run_gotiga("synth " + carrier_bot() + " --fastest");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("fastest     completion can be guaranteed by any time after 12 but not by 12"),
            std::string::npos)
      << r.out;
  auto j = run_gotiga("synth " + carrier_bot() + " --fastest --json");
  EXPECT_EQ(j.exit_code, 0) << j.err;
  EXPECT_NE(j.out.find("\"fastest\": {\"value\": 12, \"attained\": false}"), std::string::npos) << j.out;
  auto plain = run_gotiga("synth " + carrier_bot() + " --json");
  EXPECT_EQ(plain.out.find("\"fastest\""), std::string::npos) << plain.out;
  auto dot = run_gotiga("synth " + carrier_bot() + " --fastest --strategy dot");
  EXPECT_EQ(dot.exit_code, 2) << dot.out << dot.err;
}

TEST(Fastest, SimulateRunsNeverExceedIt) {
  auto r = run_gotiga("simulate " + carrier_bot() + " --fastest --runs 100");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("All runs pass."), std::string::npos) << r.out;
  EXPECT_NE(
      r.out.find("fastest: optimal time 12 (not attained: an infimum); the latest run reached the goal at "),
      std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("every run before 13"), std::string::npos) << r.out;
  // The runs of the time-optimal game are checked like plain simulate's.
  EXPECT_NE(r.out.find("constraints (MTL reference evaluator): 0 violations (no_uncalibrated_pick: 0, "
                       "calibrate_where_spacious: 0)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("program (Golog interpreter): 0 runs not a program trace, 0 with final fluents "
                       "different"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
}
