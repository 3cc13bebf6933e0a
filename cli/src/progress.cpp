#include "gotiga/cli/progress.hpp"

#include <iostream>

#include "gotiga/cli/logging.hpp"
#include "gotiga/models/stopwatch.hpp"

namespace gotiga::cli {
namespace {

bool progress_requested = false;
bool progress_quiet = false;

}  // namespace

void choose_progress(bool requested, bool quiet) {
  progress_requested = requested;
  progress_quiet = quiet;
}

ProgressOnStderr::ProgressOnStderr(solver::ProgressCallback& callback) : callback_(callback) {
  const bool terminal = stderr_is_terminal();
  if (progress_quiet || !(progress_requested || terminal)) return;
  // A few updates a second on a terminal; one a second in a log.
  display_ = std::make_unique<report::ProgressDisplay>(std::cerr, terminal,
                                                       std::chrono::milliseconds(terminal ? 250 : 1000));
  callback_ = [display = display_.get()](const solver::Progress& p) {
    display->update(p, models::peak_memory_kib());
  };
}

ProgressOnStderr::~ProgressOnStderr() {
  if (display_) callback_ = nullptr;
}

}  // namespace gotiga::cli
