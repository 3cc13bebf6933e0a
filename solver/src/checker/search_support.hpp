#pragma once
// Shared pieces of the model-checking searches: limits and progress, and the
// trace builders.

#include <chrono>
#include <string>
#include <vector>

#include "gotiga/solver/checker/model_checker.hpp"
#include "gotiga/solver/semantics/zone_graph.hpp"

namespace gotiga::solver::detail {

// Thrown out of a search when the state or memory limit is exceeded, with
// the search's counts at that moment.
struct LimitReached {
  std::string message;
  models::LimitKind kind = models::LimitKind::unspecified;
  std::size_t explored = 0, stored = 0, memory_bytes = 0;
};

class SearchMonitor {
 public:
  explicit SearchMonitor(const CheckOptions& options)
      : options_(options), start_(std::chrono::steady_clock::now()), last_(start_ - report_interval) {}

  // Called once per expanded state.
  void tick(std::size_t explored, std::size_t waiting, std::size_t stored, std::size_t memory_bytes) {
    if (options_.max_states && stored > options_.max_states)
      throw LimitReached{
          "state limit reached: more than " + std::to_string(options_.max_states) + " symbolic states stored",
          models::LimitKind::stored_states, explored, stored, memory_bytes};
    if (options_.max_explored && explored > options_.max_explored)
      throw LimitReached{
          "limit reached: more than " + std::to_string(options_.max_explored) + " symbolic states explored",
          models::LimitKind::unspecified, explored, stored, memory_bytes};
    if ((explored & 255) != 0) return;
    if (options_.max_memory_mb && memory_bytes / (1024 * 1024) >= options_.max_memory_mb)
      throw LimitReached{"memory limit reached: the state store uses about " +
                             std::to_string(memory_bytes / (1024 * 1024)) + " MB (the limit is " +
                             std::to_string(options_.max_memory_mb) + " MB)",
                         models::LimitKind::memory, explored, stored, memory_bytes};
    if (!options_.progress) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < report_interval) return;
    last_ = now;
    options_.progress({explored, waiting, stored, seconds()});
  }
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  // The first report comes at once, the next ones at most this often.
  static constexpr std::chrono::milliseconds report_interval{500};
  const CheckOptions& options_;
  std::chrono::steady_clock::time_point start_, last_;
};

// One step of a symbolic path: a state reached by `transition` (index in the
// predecessor's transitions(); unused for the first step).
struct PathStep {
  DiscreteId discrete;
  zones::DBM zone;
  std::uint32_t transition;
};

std::vector<SymbolicTraceStep> symbolic_trace(ZoneGraph& graph, const std::vector<PathStep>& path);

// Fills trace.concrete (or concrete_note) with one timed run that follows
// `path` from the initial valuation and ends in `goal` (points of the last
// discrete state).
void concrete_trace(ZoneGraph& graph, const std::vector<PathStep>& path, const zones::Federation& goal,
                    Trace& trace);

}  // namespace gotiga::solver::detail
