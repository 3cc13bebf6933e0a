// End-to-end: `gotiga mtl` on the carrier bot and on bad input.
#include <gtest/gtest.h>

#include <fstream>

#include "support/run_command.hpp"

namespace {

using gotiga::testing::run_gotiga;

const std::string example = std::string(GOTIGA_SOURCE_DIR) + "/examples/carrier-bot/";

TEST(CliMtl, CarrierBotReportsEachObserver) {
  std::string out = std::string(::testing::TempDir()) + "mtl_cli_observers.xml";
  auto r = run_gotiga("mtl '" + example + "constraints.mtl' --program '" + example + "program.golog' -o '" +
                      out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(
      r.out.find("observer Obs_no_uncalibrated_pick: 4 locations, 8 edges, 1 clock(s), largest constant 10"),
      std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("fragment: bounded future under G, pastified"), std::string::npos);
  EXPECT_NE(r.out.find("observer Obs_calibrate_where_spacious"), std::string::npos);
  std::string xml = gotiga::testing::slurp(out);
  EXPECT_NE(xml.find("broadcast chan obs_step;"), std::string::npos);
  EXPECT_NE(xml.find("Perf_pick[o1]"), std::string::npos);
  std::remove(out.c_str());
}

TEST(CliMtl, OutsideTheFragmentIsBadInput) {
  std::string f = std::string(::testing::TempDir()) + "mtl_cli_bad.mtl";
  std::ofstream(f) << "ok: G p\nbad: G (p -> F[0,3] G[0,2] q)\n";
  auto r = run_gotiga("mtl '" + f + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("mtl_cli_bad.mtl:2:21: error: constraint 'bad' is outside the observable fragment"),
            std::string::npos)
      << r.err;
  std::remove(f.c_str());
}

TEST(CliMtl, UnknownFluentWithProgramIsBadInput) {
  std::string f = std::string(::testing::TempDir()) + "mtl_cli_unknown.mtl";
  std::ofstream(f) << "G Carrying(o1)\n";
  auto r = run_gotiga("mtl '" + f + "' --program '" + example + "program.golog'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(":1:3: error: 'Carrying' is not a fluent of the program"), std::string::npos) << r.err;
  std::remove(f.c_str());
}

// What `mtl -o` writes loads on its own: the names the atoms read are
// declared (open inputs), or the platform is composed with the observers.
TEST(CliMtl, ObserverFileLoadsOnItsOwn) {
  const std::string dir = ::testing::TempDir();
  const std::string c = dir + "mtl_cli_open.mtl", out = dir + "mtl_cli_open.xml";
  std::ofstream(c) << "a: G (ready -> F[0,3] {level > 2 && mode == M_RUN})\n";
  auto r = run_gotiga("mtl '" + c + "' -o '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string xml = gotiga::testing::slurp(out);
  EXPECT_NE(xml.find("bool ready;"), std::string::npos) << xml;
  EXPECT_NE(xml.find("int M_RUN;"), std::string::npos) << xml;
  auto checked = run_gotiga("check '" + out + "'");
  EXPECT_EQ(checked.exit_code, 0) << checked.out << checked.err;

  // The program's names are its own declarations.
  r = run_gotiga("mtl '" + example + "constraints.mtl' --program '" + example + "program.golog' -o '" + out +
                 "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  xml = gotiga::testing::slurp(out);
  EXPECT_NE(xml.find("bool Perf_pick[1] = {false};"), std::string::npos) << xml;
  checked = run_gotiga("check '" + out + "'");
  EXPECT_EQ(checked.exit_code, 0) << checked.out << checked.err;

  // With the platform: the platform observed by the observers.
  r = run_gotiga("mtl '" + example + "constraints.mtl' --program '" + example +
                 "program.golog' --platform '" + example + "arm.xml' -o '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  checked = run_gotiga("check '" + out + "'");
  EXPECT_EQ(checked.exit_code, 0) << checked.out << checked.err;
  EXPECT_NE(gotiga::testing::slurp(out).find("obs_step!"), std::string::npos);
  std::remove(out.c_str());

  // A location atom cannot be declared without its platform: refused, no file.
  std::ofstream(c) << "b: G !{Robot.Crash}\n";
  r = run_gotiga("mtl '" + c + "' -o '" + out + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("mtl_cli_open.mtl:1:7: error: the location atom {Robot.Crash} needs the platform"),
            std::string::npos)
      << r.err;
  std::ifstream written(out);
  EXPECT_FALSE(written.good());
  std::remove(c.c_str());
}

}  // namespace

namespace {

std::string write_platform() {
  std::string f = std::string(::testing::TempDir()) + "mtl_cli_platform.xml";
  std::ofstream(f) << R"(<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE nta PUBLIC '-//Uppaal Team//DTD Flat System 1.6//EN' 'http://www.it.uu.se/research/group/darts/uppaal/flat-1_6.dtd'>
<nta>
  <declaration>bool Calibrated = false;</declaration>
  <template>
    <name>Arm</name>
    <location id="id0"><name>uncalibrated</name></location>
    <location id="id1"><name>calibrating</name></location>
    <init ref="id0"/>
    <transition><source ref="id0"/><target ref="id1"/></transition>
  </template>
  <system>system Arm;</system>
</nta>
)";
  return f;
}

TEST(CliMtl, PlatformNamesAreChecked) {
  std::string platform = write_platform();
  std::string good = std::string(::testing::TempDir()) + "mtl_cli_good.mtl";
  std::ofstream(good) << "G ({Arm.calibrating} -> !Calibrated)\n";
  auto ok = run_gotiga("mtl '" + good + "' --platform '" + platform + "'");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  std::string bad = std::string(::testing::TempDir()) + "mtl_cli_badnames.mtl";
  std::ofstream(bad) << "G (Calibrating -> {Arm.dancing})\n";
  auto r = run_gotiga("mtl '" + bad + "' --platform '" + platform + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(
                ":1:4: error: 'Calibrating' is neither a fluent of the program nor a global of the platform"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(":1:24: error: the atom reads 'Arm.dancing', but template Arm of process Arm has no "
                       "location, variable or clock named 'dancing'"),
            std::string::npos)
      << r.err;
  for (const auto& f : {platform, good, bad}) std::remove(f.c_str());
}

// A name in a comment of the platform is no global of it.
TEST(CliMtl, NamesInCommentsAreNotGlobals) {
  std::string platform = std::string(::testing::TempDir()) + "mtl_cli_commented.xml";
  std::ofstream(platform) << R"(<?xml version="1.0" encoding="utf-8"?>
<nta>
  <declaration>bool Calibrated = false; // Docked: set by the base (not modelled)
/* bool Charging; */</declaration>
  <template>
    <name>Arm</name>
    <location id="id0"><name>uncalibrated</name></location>
    <init ref="id0"/>
  </template>
  <system>system Arm;</system>
</nta>
)";
  std::string f = std::string(::testing::TempDir()) + "mtl_cli_commented.mtl";
  std::ofstream(f) << "G (Docked -> !Calibrated)\nG (Charging -> Calibrated)\n";
  auto r = run_gotiga("mtl '" + f + "' --platform '" + platform + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(
      r.err.find(":1:4: error: 'Docked' is neither a fluent of the program nor a global of the platform"),
      std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(":2:4: error: 'Charging' is neither"), std::string::npos) << r.err;
  for (const auto& file : {platform, f}) std::remove(file.c_str());
}

}  // namespace
