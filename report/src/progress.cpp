#include "gotiga/report/progress.hpp"

#include <cstdio>

namespace gotiga::report {

std::string progress_text(const solver::Progress& p, long memory_kib) {
  const double rate = p.seconds > 0 ? static_cast<double>(p.explored) / p.seconds : 0;
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "explored %zu, stored %zu, %.0f states/s, memory %ld MiB, %.1f s",
                p.explored, p.stored, rate, memory_kib / 1024, p.seconds);
  return buffer;
}

ProgressDisplay::ProgressDisplay(std::ostream& out, bool in_place, std::chrono::milliseconds interval)
    : out_(out), in_place_(in_place), interval_(interval) {}

ProgressDisplay::~ProgressDisplay() {
  finish();
}

void ProgressDisplay::update(const solver::Progress& progress, long memory_kib) {
  const auto now = std::chrono::steady_clock::now();
  if (shown_ && now - last_ < interval_) return;
  shown_ = true;
  last_ = now;
  const std::string line = "progress: " + progress_text(progress, memory_kib);
  if (!in_place_) {
    out_ << line << "\n" << std::flush;
    return;
  }
  // Pad over the rest of a longer line shown before.
  out_ << "\r" << line << std::string(width_ > line.size() ? width_ - line.size() : 0, ' ') << std::flush;
  width_ = line.size();
}

void ProgressDisplay::finish() {
  if (in_place_ && width_ > 0) out_ << "\r" << std::string(width_, ' ') << "\r" << std::flush;
  width_ = 0;
}

}  // namespace gotiga::report
