#pragma once
// The progress of the long searches (verify, solve, synth, simulate) on
// stderr: shown on a terminal or with --progress, never with -q.

#include <memory>

#include "gotiga/report/progress.hpp"

namespace gotiga::cli {

// Called once from main with --progress and -q as given.
void choose_progress(bool requested, bool quiet);

// While alive, `callback` shows the search's progress on stderr (if progress
// is shown at all); the destructor blanks the line and empties the callback.
class ProgressOnStderr {
 public:
  explicit ProgressOnStderr(solver::ProgressCallback& callback);
  ~ProgressOnStderr();
  ProgressOnStderr(const ProgressOnStderr&) = delete;
  ProgressOnStderr& operator=(const ProgressOnStderr&) = delete;

 private:
  solver::ProgressCallback& callback_;
  std::unique_ptr<report::ProgressDisplay> display_;
};

}  // namespace gotiga::cli
