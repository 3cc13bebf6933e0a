#pragma once
// The process's memory use, for the figures commands report.

#include <sys/resource.h>

namespace gotiga::models {

// The peak resident set size of this process so far, in KiB (Linux).
inline long peak_memory_kib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

}  // namespace gotiga::models
