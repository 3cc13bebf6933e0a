// Every `gotiga ...` command shown in a fenced block of README.md, docs/*.md
// and examples/*/README.md is run, and must end with the exit code the doc
// states and print the output the doc shows, so that the docs cannot drift
// from the tool.
//
// How the docs are read:
//   * a command is a line of a fenced block starting with `gotiga ` or
//     `build/bin/gotiga ` (lines ending in `\` continue it); README.md and
//     docs/*.md commands run from the repository root, an example README's
//     from its folder;
//   * its exit code is the one a comment `# exit code N` ending its line
//     states, or else the first "exit code N" in the prose after its block
//     (before the next block or heading), or else 0;
//   * the output it shows is, in its own block, the `# ...` comment lines
//     right after it, or else the next block (plain or ```text, prose may
//     come between, no heading) if that block holds no command; a line `...`
//     there stands for any lines, `...` within a line for any text;
//   * usage lines (arguments with `[`, `|` or `...`) are not commands.
// The commands run in a scratch copy of examples/ (so `-o game.xml` writes
// nothing into the source tree), with `/tmp/` mapped into the scratch
// directory and `../shared/` to the corpus. Timings and memory figures are
// normalised before outputs are compared.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct DocCommand {
  std::string doc;      // the file it is shown in
  int line = 0;         // 1-based
  std::string command;  // as shown, continuations joined, comment removed
  int exit_code = 0;
  std::vector<std::string> output;  // the lines the doc shows; "..." is a gap
  bool from_root = true;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

bool is_command(const std::string& line) {
  return line.rfind("gotiga ", 0) == 0 || line.rfind("build/bin/gotiga ", 0) == 0;
}

bool is_usage(const std::string& command) {
  return command.find('[') != std::string::npos || command.find(" | ") != std::string::npos ||
         command.find("...") != std::string::npos;
}

std::vector<DocCommand> doc_commands(const fs::path& doc, bool from_root) {
  const std::vector<std::string> lines = lines_of(slurp(doc));
  static const std::regex exit_comment(R"(\s+#\s*exit code (\d+).*$)");
  static const std::regex exit_prose(R"(exit code (\d+))");
  std::vector<DocCommand> commands;
  // The last command shown, while its output or its exit code may still follow.
  constexpr std::size_t none = SIZE_MAX;
  std::size_t last = none;
  bool exit_stated = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    if (line.rfind("#", 0) == 0) {  // a heading: what follows is about something else
      last = none;
      continue;
    }
    if (line.rfind("```", 0) != 0) {
      std::smatch m;
      if (last != none && !exit_stated && std::regex_search(line, m, exit_prose)) {
        commands[last].exit_code = std::stoi(m[1]);
        exit_stated = true;
      }
      continue;
    }
    const std::string info = line.substr(3);
    std::vector<std::string> block;
    const std::size_t first = i + 1;
    for (++i; i < lines.size() && lines[i].rfind("```", 0) != 0; ++i) block.push_back(lines[i]);
    const bool has_command = std::any_of(block.begin(), block.end(), is_command);
    if (!has_command) {
      // A plain or ```text block after a command (prose between) is its output.
      if (last != none && commands[last].output.empty() && (info.empty() || info == "text"))
        commands[last].output = block;
      last = none;
      continue;
    }
    for (std::size_t k = 0; k < block.size(); ++k) {
      if (!is_command(block[k])) continue;
      DocCommand c;
      c.doc = doc.string();
      c.line = static_cast<int>(first + k) + 1;
      c.from_root = from_root;
      std::string command = block[k];
      while (!command.empty() && command.back() == '\\' && k + 1 < block.size())
        command = command.substr(0, command.size() - 1) + " " + block[++k];
      std::smatch m;
      exit_stated = std::regex_search(command, m, exit_comment);
      if (exit_stated) {
        c.exit_code = std::stoi(m[1]);
        command = command.substr(0, static_cast<std::size_t>(m.position(0)));
      }
      if (const auto hash = command.find(" #"); hash != std::string::npos) command = command.substr(0, hash);
      while (!command.empty() && command.back() == ' ') command.pop_back();
      c.command = std::regex_replace(command, std::regex(" +"), " ");
      // `# ...` lines right after it: the output shown.
      while (k + 1 < block.size() && block[k + 1].rfind("# ", 0) == 0)
        c.output.push_back(block[++k].substr(2));
      if (is_usage(c.command)) continue;
      commands.push_back(c);
      last = commands.size() - 1;
    }
  }
  return commands;
}

// Timings and memory vary from run to run.
std::string normalised(const std::string& line) {
  std::string s = std::regex_replace(line, std::regex(R"(\d+(\.\d+)? (s|ms|KiB|MiB)\b)"), "N $2");
  s = std::regex_replace(s, std::regex(R"(\d+\.\d+)"), "N");
  while (!s.empty() && (s.back() == ' ' || s.back() == '\r')) s.pop_back();
  return s;
}

struct Ran {
  int exit_code = -1;
  std::string output;  // stdout, then stderr
};

Ran run(const std::string& command, const fs::path& folder) {
  const fs::path out = folder / ".doc_command.out", err = folder / ".doc_command.err";
  const std::string shell = "cd '" + folder.string() + "' && " + command + " >'" + out.string() + "' 2>'" +
                            err.string() + "' </dev/null";
  const int status = std::system(shell.c_str());
  Ran r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.output = slurp(out) + slurp(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

// `shown` (normalised) matches `actual` (normalised), "..." inside a line
// standing for any text.
bool line_matches(const std::string& shown, const std::string& actual) {
  std::string pattern;
  const std::string want = normalised(shown);
  for (std::size_t at = 0;;) {
    const std::size_t gap = want.find("...", at);
    std::string literal = want.substr(at, gap == std::string::npos ? std::string::npos : gap - at);
    pattern += std::regex_replace(literal, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)");
    if (gap == std::string::npos) break;
    pattern += ".*";
    at = gap + 3;
  }
  return std::regex_match(normalised(actual), std::regex(pattern));
}

// Each shown line appears in the output, in order; a line "..." skips any lines.
std::string missing_output(const std::vector<std::string>& shown, const std::string& output) {
  const std::vector<std::string> actual = lines_of(output);
  std::size_t next = 0;
  for (const std::string& line : shown) {
    if (line == "..." || line.empty()) continue;
    std::size_t k = next;
    while (k < actual.size() && !line_matches(line, actual[k])) ++k;
    if (k == actual.size()) return line;
    next = k + 1;
  }
  return "";
}

}  // namespace

TEST(DocsCommands, EveryCommandInTheDocsRunsAsShown) {
  const fs::path source = GOTIGA_SOURCE_DIR;
  std::vector<DocCommand> commands = doc_commands(source / "README.md", true);
  for (const auto& entry : fs::directory_iterator(source / "docs"))
    if (entry.path().extension() == ".md")
      for (auto& c : doc_commands(entry.path(), true)) commands.push_back(c);
  for (const auto& entry : fs::directory_iterator(source / "examples"))
    if (fs::exists(entry.path() / "README.md"))
      for (auto& c : doc_commands(entry.path() / "README.md", false)) commands.push_back(c);

  const fs::path scratch = fs::path(::testing::TempDir()) / ("gotiga_docs_" + std::to_string(::getpid()));
  fs::remove_all(scratch);
  fs::create_directories(scratch / "tmp");
  fs::copy(source / "examples", scratch / "examples", fs::copy_options::recursive);
  const std::string binary = std::string("'") + GOTIGA_BINARY + "'";
  for (const DocCommand& c : commands) {
    SCOPED_TRACE(c.doc + ":" + std::to_string(c.line) + ": " + c.command);
    std::string command = c.command.rfind("build/bin/", 0) == 0 ? c.command.substr(10) : c.command;
    command = binary + command.substr(std::string("gotiga").size());
    command = replace_all(command, "../shared/", std::string(GOTIGA_SHARED_DIR) + "/");
    command = replace_all(command, "/tmp/", (scratch / "tmp").string() + "/");
    fs::path folder = scratch;
    if (!c.from_root) folder = scratch / "examples" / fs::path(c.doc).parent_path().filename();
    const Ran r = run(command, folder);
    EXPECT_EQ(r.exit_code, c.exit_code) << r.output;
    const std::string missing = missing_output(c.output, r.output);
    EXPECT_EQ(missing, "") << "the doc shows this line, the command does not print it:\n"
                           << missing << "\noutput:\n"
                           << r.output;
  }
  fs::remove_all(scratch);
  EXPECT_GE(commands.size(), 15u);
}
