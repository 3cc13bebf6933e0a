// Every `gotiga synth` command shown in an examples/*/README.md, run from
// that example's folder as the README says: it must exit with the code the
// README states next ("exit code N") and print the README's verdict line
// ("Property is ..."), so that the READMEs cannot drift from the tool.
// Commands that write files (-o) are left out: they would write into the
// source tree.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <regex>
#include <sstream>

#include "support/run_command.hpp"

using gotiga::testing::run_gotiga;
using gotiga::testing::slurp;

namespace {

struct ReadmeCommand {
  std::string arguments;     // after `gotiga `
  int exit_code = -1;        // the first "exit code N" after the command
  std::string verdict_line;  // the first "Property is ..." line after it, if any
};

std::vector<ReadmeCommand> synth_commands(const std::string& readme) {
  std::vector<ReadmeCommand> commands;
  std::istringstream in(readme);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  static const std::regex exit_code(R"(exit code (\d))");
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].rfind("gotiga synth ", 0) != 0) continue;
    ReadmeCommand c;
    std::size_t j = i;
    std::string command = lines[j];
    while (!command.empty() && command.back() == '\\' && j + 1 < lines.size())
      command = command.substr(0, command.size() - 1) + " " + lines[++j];
    if (command.find(" -o ") != std::string::npos) continue;
    c.arguments = command.substr(std::string("gotiga ").size());
    for (std::size_t k = j + 1; k < lines.size(); ++k) {
      std::smatch m;
      if (c.exit_code < 0 && std::regex_search(lines[k], m, exit_code)) c.exit_code = std::stoi(m[1]);
      if (c.verdict_line.empty() && lines[k].rfind("Property is ", 0) == 0) c.verdict_line = lines[k];
      if (c.exit_code >= 0 && !c.verdict_line.empty()) break;
    }
    commands.push_back(c);
  }
  return commands;
}

}  // namespace

TEST(ExampleReadmes, EverySynthCommandGivesTheStatedVerdict) {
  namespace fs = std::filesystem;
  const fs::path examples = fs::path(GOTIGA_SOURCE_DIR) / "examples";
  const fs::path here = fs::current_path();
  int run = 0;
  for (const auto& entry : fs::directory_iterator(examples)) {
    const fs::path readme = entry.path() / "README.md";
    if (!fs::exists(readme)) continue;
    for (const ReadmeCommand& c : synth_commands(slurp(readme.string()))) {
      SCOPED_TRACE(readme.string() + ": gotiga " + c.arguments);
      ASSERT_GE(c.exit_code, 0) << "the README states no exit code after the command";
      fs::current_path(entry.path());
      auto r = run_gotiga(c.arguments);
      fs::current_path(here);
      EXPECT_EQ(r.exit_code, c.exit_code) << r.err << r.out;
      if (!c.verdict_line.empty()) {
        EXPECT_NE(r.out.find(c.verdict_line), std::string::npos) << r.out;
      }
      ++run;
    }
  }
  // carrier-bot, -deadline, -slow-arm, -min-delay, tacos-camera at least
  EXPECT_GE(run, 5);
}
