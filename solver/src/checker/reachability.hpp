#pragma once

#include <functional>
#include <optional>

#include "checker/search_support.hpp"

namespace gotiga::solver::detail {

struct ReachabilityResult {
  bool found = false;
  std::vector<PathStep> path;             // from the initial state to the state where the target holds
  std::optional<zones::Federation> goal;  // target points of the last state
  CheckStatistics statistics;
};

// Points of a stored state (discrete id, delay-closed zone) that are a goal;
// empty: not a goal.
using GoalFunction = std::function<zones::Federation(DiscreteId, const zones::DBM&)>;

// Searches a reachable state with goal points. Throws LimitReached.
ReachabilityResult find_reachable(ZoneGraph& graph, const GoalFunction& goal, const CheckOptions& options,
                                  SearchMonitor& monitor);

// The goal "predicate (negated if `negate`) holds somewhere in the zone".
GoalFunction predicate_goal(ZoneGraph& graph, const models::language::Constraint& predicate, bool negate);

// E[] p from given entry points: is there a maximal path on which `p`
// (negated if `negate`) always holds? Keeps its explored states between calls
// (for -->). Throws LimitReached.
class MaximalPathSearch {
 public:
  MaximalPathSearch(ZoneGraph& graph, const models::language::Constraint& predicate, bool negate,
                    const CheckOptions& options, SearchMonitor& monitor);
  ~MaximalPathSearch();
  // `entry`: valuations of discrete state `d` at which the path starts
  // (before any delay). On success `path`, `loop_start` and `ending` describe
  // the witness.
  bool search(DiscreteId d, const zones::Federation& entry);
  const std::vector<PathStep>& path() const { return path_; }
  std::int64_t loop_start() const { return loop_start_; }
  PathEnding ending() const { return ending_; }
  CheckStatistics statistics() const;

 private:
  struct Impl;
  Impl* impl_;
  std::vector<PathStep> path_;
  std::int64_t loop_start_ = -1;
  PathEnding ending_ = PathEnding::none;
};

}  // namespace gotiga::solver::detail
