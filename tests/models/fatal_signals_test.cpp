// A process killed by a signal while it writes leaves no temporary file
// behind, and still dies of that signal.

#include "gotiga/models/fatal_signals.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <string>

#include "gotiga/models/temporary_files.hpp"
#include "support/temp_dir.hpp"

using gotiga::testing::TempDir;

namespace {

// In a child process (a death test): a live temporary, then the signal.
void die_while_writing(const std::string& temporary, int signal_number) {
  gotiga::models::remove_temporaries_on_fatal_signals();
  gotiga::models::register_temporary_file(temporary);
  std::raise(signal_number);
}

}  // namespace

TEST(Signals, EachFatalSignalRemovesTheLiveTemporariesAndStillKills) {
  GTEST_FLAG_SET(death_test_style, "fast");  // fork: the child sees the same paths
  for (const int s : {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGXFSZ}) {
    TempDir dir;
    const std::string temporary = dir.write(".out.xml.tmp123", "half an output");
    EXPECT_EXIT(die_while_writing(temporary, s), ::testing::KilledBySignal(s), "") << strsignal(s);
    EXPECT_FALSE(std::filesystem::exists(temporary)) << strsignal(s);
  }
}

TEST(Signals, AnIgnoredSignalStaysIgnored) {
  GTEST_FLAG_SET(death_test_style, "fast");  // fork: the child sees the same paths
  EXPECT_EXIT(
      {
        std::signal(SIGINT, SIG_IGN);  // as `nohup` or a shell's background job
        gotiga::models::remove_temporaries_on_fatal_signals();
        std::raise(SIGINT);
        std::exit(7);
      },
      ::testing::ExitedWithCode(7), "");
}
