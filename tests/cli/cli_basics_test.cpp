#include <gtest/gtest.h>
#include <unistd.h>

#include "support/run_command.hpp"

using gotiga::testing::run_gotiga;

TEST(Cli, VersionPrintsVersionAndExitsZero) {
  auto r = run_gotiga("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("gotiga ", 0), 0u) << r.out;
}

TEST(Cli, HelpListsOnlyRegisteredCommands) {
  auto r = run_gotiga("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("usage: gotiga"), std::string::npos);
  EXPECT_NE(r.out.find("Exit codes"), std::string::npos);
}

TEST(Cli, UnknownCommandExitsTwoWithReasonAndUsage) {
  auto r = run_gotiga("frobnicate");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown command 'frobnicate'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("usage: gotiga"), std::string::npos) << r.err;
}

TEST(Cli, UnknownGlobalOptionExitsTwo) {
  auto r = run_gotiga("--no-such-option");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("usage: gotiga"), std::string::npos) << r.err;
}

TEST(Cli, NoCommandExitsTwo) {
  auto r = run_gotiga("");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no command given"), std::string::npos) << r.err;
}

// A synthesis game needs a program, a platform or both: the usage line may
// mark neither as required.
TEST(Cli, SynthAndSimulateUsageMarkNeitherProgramNorPlatformRequired) {
  for (const char* command : {"synth", "simulate"}) {
    auto r = run_gotiga(std::string(command) + " --help");
    EXPECT_EQ(r.exit_code, 0) << command;
    const std::string usage = r.out.substr(0, r.out.find(":\n"));
    EXPECT_NE(usage.find("[--program P.golog] [--platform R.xml ...] (one or both)"), std::string::npos)
        << usage;
    EXPECT_EQ(usage.find("] --platform"), std::string::npos) << usage;
  }
}
