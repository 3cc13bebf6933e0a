#pragma once
// Zone-based model checking of UPPAAL's symbolic queries on a ZoneGraph:
// E<> p, A[] p (reachability with a passed list under zone inclusion, BFS or
// DFS), E[] p, A<> p, p --> q (maximal-path search in the p-restricted zone
// graph), with `deadlock` in E<>/A[] predicates. Semantics:
// docs/model-checking.md.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gotiga/models/language/checked_system.hpp"
#include "gotiga/solver/search.hpp"
#include "gotiga/solver/semantics/zone_graph.hpp"

namespace gotiga::solver {

struct CheckOptions {
  SearchOrder order = SearchOrder::breadth_first;
  std::size_t max_states = 0;     // stored symbolic states; 0 = no limit
  std::size_t max_memory_mb = 0;  // estimated store size; 0 = no limit
  // Expanded symbolic states; 0 = no limit. Bounds searches whose zones keep
  // growing (exact zones of unbounded clocks), where each new zone replaces
  // the one it covers and the store does not grow.
  std::size_t max_explored = 0;
  // Edge instances and synchronisations enumerated to expand one state
  // (ZoneGraphOptions::max_successors); 0 = no limit.
  std::size_t max_successors = ZoneGraphOptions::default_max_successors;
  bool want_trace = true;  // diagnostic trace for E<> witnesses / A[] counterexamples
  // Called about twice a second during long searches.
  ProgressCallback progress;
  // nullopt: LU for E<>/A[] without `deadlock`, max bounds otherwise.
  std::optional<Extrapolation> extrapolation;
  bool local_bounds = true;  // per-location extrapolation bounds (false: global ones)
  // Keep each discrete state's transitions once computed
  // (ZoneGraphOptions::cache_transitions). nullopt: kept except for E<> and
  // A[], which expand each stored zone once and on large models need the
  // memory more.
  std::optional<bool> cache_transitions;
  // E<>/A[]: keep the states with a process in a committed location in the
  // passed list. Left in zero time by one of their own edges, a chain of
  // them need not be stored for the search to end: false stores only the
  // states where a chain ends and every 64th state of a longer one (which
  // ends zero-time cycles). The goal is still evaluated on every state; a
  // committed state reached twice is expanded twice, and without want_trace
  // its zone is dropped once expanded.
  bool store_committed = true;
};

enum class Verdict { satisfied, not_satisfied, limit_reached };

struct SymbolicTraceStep {
  std::string transition;  // how this state was reached (empty for the first)
  std::string state;       // locations and variables
  std::string zone;        // clock constraints
};

struct ConcreteTraceStep {
  std::string delay;                                        // before the transition, e.g. "3/2"
  std::string transition;                                   // empty for the final delay
  std::string state;                                        // after the transition
  std::vector<std::pair<std::string, std::string>> clocks;  // values after the transition
};

struct Trace {
  std::string kind;  // "witness" (E<>, E[]) or "counterexample" (A[], A<>, -->)
  std::vector<SymbolicTraceStep> symbolic;
  // E[]/A<>/-->: index of the symbolic step where the loop starts, -1 when the
  // path ends in a time-divergent or deadlocked state.
  std::int64_t loop_start = -1;
  std::string ending;  // why the path is maximal (E[]-style traces)
  std::vector<std::pair<std::string, std::string>> initial_clocks;
  std::vector<ConcreteTraceStep> concrete;  // empty if not available
  std::string concrete_note;                // why not, if not
};

struct CheckStatistics {
  std::size_t explored = 0;  // symbolic states expanded
  std::size_t stored = 0;    // zones in the passed list at the end
  // Distinct discrete states (locations and variables) of the stored zones:
  // at most `stored`. (Successors whose zone turns out empty are not reached
  // and not counted.) For p --> q, the sum over its two searches, as `stored`.
  std::size_t discrete_states = 0;
  std::size_t memory_bytes = 0;  // estimated store size at the end
  double seconds = 0;
};

struct CheckResult {
  Verdict verdict = Verdict::limit_reached;
  std::optional<SearchLimit> limit;  // set exactly when verdict is limit_reached
  CheckStatistics statistics;
  std::optional<Trace> trace;
};

// Checks one query. Throws ModelError for model errors found during the
// search (with the edge and the state) and for refused queries (named).
// `system` must be the one the queries were checked against.
CheckResult check_query(const models::language::CheckedSystem& system,
                        const models::language::CheckedQuery& query, const CheckOptions& options);

}  // namespace gotiga::solver
