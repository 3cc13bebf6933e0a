#pragma once
// Random formulas of the observable fragment (over atoms p, q, r) and random
// timed words, for the differential tests.

#include <random>
#include <set>
#include <string>
#include <vector>

#include "gotiga/mtl2ta/evaluator.hpp"

namespace gotiga::mtl2ta::testing {

class Generator {
 public:
  explicit Generator(unsigned seed) : rng_(seed) {}

  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  std::string num(int lo, int hi) { return std::to_string(std::uniform_int_distribution<int>(lo, hi)(rng_)); }

  // With `windows`, half of the intervals under G and of the past ones are
  // windows that exclude 0 (bounded obligations: [1,2], (0,3], [2,inf), ...).
  bool windows = false;
  std::string window_interval() {
    int a = std::stoi(num(0, 2));
    int b = a + std::stoi(num(0, 2));
    switch (pick(6)) {
      case 0:
        return std::string("(") + std::to_string(a) + "," + std::to_string(b + 1) + "]";
      case 1:
        return std::string("(") + std::to_string(a) + "," + std::to_string(b + 1) + ")";
      case 2:
        return std::string("[") + std::to_string(a + 1) + "," + std::to_string(b + 2) + ")";
      case 3:
        return pick(2) ? std::string("[") + std::to_string(a + 1) + ",inf)"
                       : std::string(">") + std::to_string(a);
      default:
        return std::string("[") + std::to_string(a + 1) + "," + std::to_string(b + 1) + "]";
    }
  }

  // Intervals starting at 0 (allowed under G for F/U and for past O/H/S).
  std::string zero_interval() {
    if (windows && pick(2)) return window_interval();
    switch (pick(6)) {
      case 0:
        return "";
      case 1:
        return std::string("[0,") + num(0, 3) + "]";
      case 2:
        return std::string("[0,") + num(1, 3) + ")";
      case 3:
        return std::string("<=") + num(0, 3);
      case 4:
        return std::string("<") + num(1, 3);
      default:
        return std::string("[0,") + num(0, 3) + "]";
    }
  }
  std::string past_interval() {
    if (windows && pick(3) == 0) return window_interval();
    switch (pick(5)) {
      case 0:
        return zero_interval();
      case 1:
        return std::string("[") + num(0, 3) + ",inf)";
      case 2:
        return std::string("(") + num(0, 3) + ",inf)";
      case 3:
        return std::string(">=") + num(1, 3);
      default:
        return std::string(">") + num(0, 2);
    }
  }
  std::string any_interval() {
    int a = std::stoi(num(0, 3));
    int b = a + std::stoi(num(1, 2));
    switch (pick(6)) {
      case 0:
        return past_interval();
      case 1:
        return std::string("[") + std::to_string(a) + "," + std::to_string(b) + "]";
      case 2:
        return std::string("(") + std::to_string(a) + "," + std::to_string(b) + ")";
      case 3:
        return std::string("(") + std::to_string(a) + "," + std::to_string(b) + "]";
      case 4:
        return std::string("=") + std::to_string(a);
      default:
        return std::string("[") + std::to_string(a) + "," + std::to_string(b) + ")";
    }
  }
  std::string atom() {
    static const char* atoms[] = {"p", "q", "r"};
    if (!extra_atoms.empty() && pick(2))
      return extra_atoms[static_cast<std::size_t>(pick(static_cast<int>(extra_atoms.size())))];
    return atoms[pick(3)];
  }
  // Drawn as often as p, q and r together (clock atoms: "{gc > 1}").
  std::vector<std::string> extra_atoms;
  std::string past(int depth) {
    if (depth == 0 || pick(4) == 0) return pick(12) == 0 ? (pick(2) ? "true" : "false") : atom();
    switch (pick(8)) {
      case 0:
        return std::string("!") + past(depth - 1);
      case 1:
        return std::string("(") + past(depth - 1) + " & " + past(depth - 1) + ")";
      case 2:
        return std::string("(") + past(depth - 1) + " | " + past(depth - 1) + ")";
      case 3:
        return std::string("(") + past(depth - 1) + " -> " + past(depth - 1) + ")";
      case 4:
        return std::string("Y") + any_interval() + " " + past(depth - 1);
      case 5:
        return std::string("O") + past_interval() + " " + past(depth - 1);
      case 6:
        return std::string("H") + past_interval() + " " + past(depth - 1);
      default:
        return std::string("(") + past(depth - 1) + " S" + past_interval() + " " + past(depth - 1) + ")";
    }
  }
  // With `nested_windows`, obligations nest windows in windows: a window
  // operator's argument is itself a windowed past formula (F[1,2] O(0,3] q,
  // O[1,2] q U[2,3) (r S[1,2] p)), and windowed G over windowed responses.
  bool nested_windows = false;
  std::string windowed_past(int depth) {
    const std::string inner = past(depth > 0 ? depth - 1 : 0);
    switch (pick(5)) {
      case 0:
        return std::string("O") + window_interval() + " " + inner;
      case 1:
        return std::string("H") + window_interval() + " " + inner;
      case 2:
        return std::string("(") + past(0) + " & O" + window_interval() + " " + inner + ")";
      case 3:
        return std::string("Y") + any_interval() + " O" + window_interval() + " " + inner;
      default:
        return std::string("(") + inner + " S" + window_interval() + " " + past(depth > 0 ? depth - 1 : 0) +
               ")";
    }
  }
  std::string nested_window_obligation(int depth) {
    switch (pick(5)) {
      case 0:
        return std::string("F") + window_interval() + " " + windowed_past(2);
      case 1:
        return std::string("(") + windowed_past(1) + " U" + window_interval() + " " + windowed_past(2) + ")";
      case 2:
        return std::string("G") + window_interval() + " (" + past(1) + " -> F" + window_interval() + " " +
               windowed_past(1) + ")";
      case 3:
        return std::string("!F") + window_interval() + " " + windowed_past(2);
      default:
        return std::string("G") + window_interval() + " " +
               (depth > 0 ? nested_window_obligation(depth - 1) : windowed_past(2));
    }
  }
  // A universal obligation (holds at every position it is asked at).
  std::string obligation(int depth) {
    if (nested_windows && pick(2)) return nested_window_obligation(depth);
    if (depth == 0) return past(2);
    switch (pick(11)) {
      case 8:
        return std::string("!G") + zero_interval() + " " + past(2);
      case 9:
        return std::string("(") + past(1) + " <-> " + past(1) + ")";
      case 10:
        return std::string("(") + past(1) + " -> (" + obligation(depth - 1) + " & " + obligation(depth - 1) +
               "))";
      case 0:
        return past(2);
      case 1:
        return std::string("(") + obligation(depth - 1) + " & " + obligation(depth - 1) + ")";
      case 2:
        return std::string("(") + past(2) + " -> " + obligation(depth - 1) + ")";
      case 3:
        return std::string("(") + obligation(depth - 1) + " | " + past(1) + ")";
      case 4:
        return std::string("G") + zero_or_unbounded() + " " + obligation(depth - 1);
      case 5:
        return std::string("!F") + zero_or_unbounded() + " " + past(2);
      case 6:
        return std::string("F") + zero_interval() + " " + past(2);
      default:
        return std::string("(") + past(1) + " U" + zero_interval() + " " + past(2) + ")";
    }
  }
  std::string zero_or_unbounded() { return pick(2) ? zero_interval() : past_interval(); }
  std::string top(int depth) {
    switch (pick(12)) {
      case 10:
        return std::string("!G") + any_interval() + " " + past(2);
      case 11:
        return std::string("(") + past(1) + " & G" + zero_or_unbounded() + " " + obligation(depth) + ")";
      case 7:
        return std::string("(") + past(1) + " -> G" + any_interval() + " " +
               obligation(depth > 0 ? depth - 1 : 0) + ")";
      case 8:
        return std::string("(") + past(1) + " -> F" + any_interval() + " " + past(2) + ")";
      case 9:
        return std::string("(") + past(1) + " | (" + past(1) + " U" + any_interval() + " " + past(1) + "))";
      case 0:
        return std::string("G ") + obligation(depth);
      case 1:
        return std::string("G") + any_interval() + " " + obligation(depth);
      case 2:
        return std::string("F") + any_interval() + " " + past(2);
      case 3:
        return std::string("(") + past(1) + " U" + any_interval() + " " + past(2) + ")";
      case 4:
        return std::string("(") + top(depth - 1 < 0 ? 0 : depth - 1) + " & " + top(0) + ")";
      case 5:
        return std::string("!F") + any_interval() + " " + past(2);
      default:
        return std::string("G (") + past(2) + " -> " + obligation(depth) + ")";
    }
  }

  // Time steps 0, 1/2, 1, 3/2, 2; with `integer_steps` only 0, 1, 2.
  TimedWord word(bool integer_steps = false, int max_length = 9) {
    TimedWord w;
    int n = 1 + pick(max_length);
    Time t(0);
    static const Time steps[] = {Time(0), Time(1, 2), Time(1), Time(1), Time(2), Time(3, 2)};
    static const Time integer[] = {Time(0), Time(1), Time(1), Time(2)};
    for (int i = 0; i < n; ++i) {
      if (i > 0) t = t + (integer_steps ? integer[pick(4)] : steps[pick(6)]);
      std::set<std::string> atoms;
      for (const char* a : {"p", "q", "r"})
        if (pick(2)) atoms.insert(a);
      w.push_back(Position{t, atoms, ""});
    }
    return w;
  }

 private:
  std::mt19937 rng_;
};

}  // namespace gotiga::mtl2ta::testing
