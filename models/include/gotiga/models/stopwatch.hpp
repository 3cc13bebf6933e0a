#pragma once
// Wall-clock seconds and peak memory, for the figures commands and pipelines report.

#include <sys/resource.h>

#include <chrono>

namespace gotiga::models {

// Seconds elapsed on the steady clock since `start`.
inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The largest resident set size of this process so far, in KiB (Linux).
inline long peak_memory_kib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

}  // namespace gotiga::models
