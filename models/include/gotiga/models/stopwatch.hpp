#pragma once
// Wall-clock seconds for the timings commands and pipelines report.

#include <chrono>

namespace gotiga::models {

// Seconds elapsed on the steady clock since `start`.
inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace gotiga::models
