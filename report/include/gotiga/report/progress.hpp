#pragma once
// The progress of a long search as the user sees it on stderr: states
// explored and stored, states per second, memory, elapsed time. On a terminal
// one line rewritten in place; elsewhere (a log, a pipe) one line per update.
// At most one update per interval is shown, the first at once.

#include <chrono>
#include <ostream>
#include <string>

#include "gotiga/solver/search.hpp"

namespace gotiga::report {

// "explored 1200, stored 1100, 2400 states/s, memory 12 MiB, 0.5 s"
std::string progress_text(const solver::Progress& progress, long memory_kib);

class ProgressDisplay {
 public:
  // `in_place`: rewrite one line (a terminal) instead of writing one per update.
  ProgressDisplay(std::ostream& out, bool in_place, std::chrono::milliseconds interval);
  ~ProgressDisplay();
  ProgressDisplay(const ProgressDisplay&) = delete;
  ProgressDisplay& operator=(const ProgressDisplay&) = delete;

  // Shows `progress` unless the last update was shown less than an interval ago.
  void update(const solver::Progress& progress, long memory_kib);
  // Blanks the in-place line, so that what follows starts on a clean line.
  void finish();

 private:
  std::ostream& out_;
  bool in_place_;
  std::chrono::milliseconds interval_;
  std::chrono::steady_clock::time_point last_{};
  bool shown_ = false;
  std::size_t width_ = 0;  // of the in-place line now shown
};

}  // namespace gotiga::report
