// Progress of long searches: with --progress on a pipe, one line per update
// on stderr and stdout unchanged; with -q nothing from progress; and the
// display itself (in place on a terminal, one line per update elsewhere).

#include "gotiga/report/progress.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using gotiga::testing::run_gotiga;
using gotiga::testing::TempDir;

namespace {

// A counter up to 3000: thousands of states, so that every search reports
// progress at least once (the first report comes at once), in well under a second.
const char* counter_model = R"(<?xml version="1.0" encoding="utf-8"?>
<nta>
<declaration>int[0,3000] i;</declaration>
<template><name>Counter</name>
<location id="a"/><init ref="a"/>
<transition><source ref="a"/><target ref="a"/>
<label kind="guard">i &lt; 3000</label><label kind="assignment">i++</label></transition>
</template>
<system>system Counter;</system>
<queries>
<query><formula>E&lt;&gt; i == 3000</formula></query>
<query><formula>control: A&lt;&gt; i == 3000</formula></query>
</queries>
</nta>
)";

std::size_t count_lines_starting(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += line.rfind(prefix, 0) == 0 ? 1 : 0;
  return n;
}

}  // namespace

TEST(Progress, ProgressOnAPipeWritesLinesToStderrAndLeavesStdoutAlone) {
  TempDir dir;
  const std::string path = dir.write("counter.xml", counter_model);
  const std::string model = std::string("'").append(path).append("'");
  for (const std::string& command :
       {"verify " + model + " --query 1", "solve " + model + " --query 2", "simulate " + model + " --runs 1",
        "synth --platform " + model + " --goal 'i == 3000'"}) {
    SCOPED_TRACE(command);
    const auto plain = run_gotiga(command);
    const auto shown = run_gotiga(command + " --progress");
    EXPECT_EQ(shown.exit_code, plain.exit_code) << shown.err;
    EXPECT_EQ(count_lines_starting(plain.err, "progress: "), 0u) << plain.err;
    EXPECT_GE(count_lines_starting(shown.err, "progress: explored "), 1u) << shown.err;
    EXPECT_EQ(shown.err.find('\r'), std::string::npos) << "not a terminal: no in-place line";
    // stdout is the same apart from the timings it reports.
    EXPECT_EQ(count_lines_starting(shown.out, "Property is"), count_lines_starting(plain.out, "Property is"));
    EXPECT_EQ(shown.out.find("progress"), std::string::npos) << shown.out;
    const auto quiet = run_gotiga(command + " --progress -q");
    EXPECT_EQ(quiet.err.find("progress"), std::string::npos) << quiet.err;
    const auto quiet_first = run_gotiga("-q --progress " + command);
    EXPECT_EQ(quiet_first.err.find("progress"), std::string::npos) << quiet_first.err;
  }
}

TEST(Progress, DisplayRewritesOneLineInPlaceAndBlanksItAtTheEnd) {
  std::ostringstream out;
  {
    gotiga::report::ProgressDisplay display(out, true, std::chrono::milliseconds(0));
    display.update({1000, 10, 900, 2.0}, 4096);
    display.update({2000, 10, 1900, 4.0}, 4096);
  }
  const std::string text = out.str();
  EXPECT_EQ(text.find('\n'), std::string::npos) << text;
  EXPECT_NE(text.find("\rprogress: explored 1000, stored 900, 500 states/s, memory 4 MiB, 2.0 s"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\rprogress: explored 2000, stored 1900"), std::string::npos) << text;
  // Blanked at the end: the last thing written is a carriage return after blanks.
  EXPECT_EQ(text.back(), '\r');
}

TEST(Progress, DisplayShowsTheFirstUpdateAndThenAtMostOnePerInterval) {
  std::ostringstream out;
  gotiga::report::ProgressDisplay display(out, false, std::chrono::hours(1));
  display.update({1, 0, 1, 0.0}, 1024);
  display.update({2, 0, 2, 0.1}, 1024);
  EXPECT_EQ(out.str(), "progress: explored 1, stored 1, 0 states/s, memory 1 MiB, 0.0 s\n");
}
