// The bench/tacos problems whose constraints use windows with a positive (or
// strict) lower bound, decided as TACoS decides them (bench/tacos/README.md),
// on both sides of each window's lower bound: railroad-hold's gate may start
// opening at the instant the train leaves, 1 after it entered, only if 1 is
// outside the window; railroad-reopen's gate must start opening strictly
// before 1 after the train left, so a window starting at 1 cannot be met.

#include <gtest/gtest.h>

#include <string>

#include "support/run_command.hpp"

using namespace gotiga::testing;

namespace {

std::string problem_file(const std::string& problem, const std::string& file) {
  return std::string(GOTIGA_SOURCE_DIR) + "/bench/tacos/" + problem + "/" + file;
}

// The problem's constraints with every occurrence of `window` replaced by
// `replacement`, written to a temporary file.
std::string constraints_with_window(const std::string& problem, const std::string& window,
                                    const std::string& replacement) {
  std::string text = slurp(problem_file(problem, "constraints.mtl"));
  std::size_t replaced = 0;
  for (std::size_t at = text.find(window); at != std::string::npos; at = text.find(window, at)) {
    text.replace(at, window.size(), replacement);
    at += replacement.size();
    ++replaced;
  }
  EXPECT_GT(replaced, 0u) << window << " not in " << problem;
  return write_temp(problem + "_window.mtl", text);
}

// synth --recheck on the problem with these constraints: the exit code, an
// exact verdict, and a re-verified controller when one exists.
void expect_verdict(const std::string& problem, const std::string& constraints, int exit_code) {
  auto r = run_gotiga("synth --platform '" + problem_file(problem, "platform.xml") + "' --constraints '" +
                      constraints + "' --recheck");
  EXPECT_EQ(r.exit_code, exit_code) << r.out << r.err;
  EXPECT_NE(r.out.find("exactness   exact"), std::string::npos) << r.out;
  if (exit_code == 0) {
    EXPECT_NE(r.out.find("Re-verification: passed"), std::string::npos) << r.out;
  }
}

}  // namespace

TEST(TacosWindows, HoldOpenWindowLetsTheGateOpenAsTheTrainLeaves) {
  expect_verdict("railroad-hold", problem_file("railroad-hold", "constraints.mtl"), 0);
}

TEST(TacosWindows, HoldWindowClosedAtOneHasNoController) {
  expect_verdict("railroad-hold", constraints_with_window("railroad-hold", "O(1,2)", "O[1,2)"), 1);
}

TEST(TacosWindows, ReopenWindowStrictAtZeroHasAController) {
  expect_verdict("railroad-reopen", problem_file("railroad-reopen", "constraints.mtl"), 0);
}

TEST(TacosWindows, ReopenWindowFromOneHasNoController) {
  expect_verdict("railroad-reopen", constraints_with_window("railroad-reopen", "S(0,1]", "S[1,2)"), 1);
}
