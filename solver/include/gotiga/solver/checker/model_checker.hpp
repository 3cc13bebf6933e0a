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

// A diagnostic trace is data: states, transitions and delays, rendered by
// the caller (report/verification.hpp) against the checked system.

// The discrete part of a state: the location of each process (index in its
// Process::locations) and the variables as CheckedSystem lays them out.
struct TraceState {
  std::vector<std::int32_t> locations;
  std::vector<std::int32_t> variables;
};

// An exact rational numerator / denominator (denominator > 0, lowest terms).
struct Rational {
  std::int64_t numerator = 0;
  std::int64_t denominator = 1;
};

struct SymbolicTraceStep {
  std::vector<EdgeInstance> transition;  // how this state was reached (empty for the first)
  // p --> q: the maximal path avoiding q starts inside the previous state's
  // p-states (no transition leads here).
  bool from_previous_p_states = false;
  TraceState state;
  zones::DBM zone;
};

struct ConcreteTraceStep {
  Rational delay;                        // before the transition
  std::vector<EdgeInstance> transition;  // empty for the final delay
  TraceState state;                      // after the transition
  std::vector<Rational> clocks;          // values after the transition of clocks 1, 2, ...
};

enum class TraceKind {
  witness,        // E<>, E[]
  counterexample  // A[], A<>, -->
};

// Why a maximal path (E[]-style traces) is maximal.
enum class PathEnding {
  none,                // not a maximal-path trace
  loop,                // infinite: the path returns to a state on it
  time_divergence,     // time diverges while the predicate holds
  deadlock,            // no transition is enabled and time cannot pass
  invariant_deadlock,  // no transition is enabled and the invariant stops time
};

// Whether the trace has a concrete run, and why not.
enum class ConcreteRun {
  given,
  reachability_only,  // concrete runs are given for E<> and A[] traces only
  no_run,             // no concrete run found along the symbolic path
  no_delay,           // no concrete delay found (denominator limit or diagonal constraints)
};

struct Trace {
  TraceKind kind = TraceKind::witness;
  std::vector<SymbolicTraceStep> symbolic;
  // E[]/A<>/-->: index of the symbolic step where the loop starts, -1 when the
  // path ends in a time-divergent or deadlocked state.
  std::int64_t loop_start = -1;
  PathEnding ending = PathEnding::none;
  std::vector<std::string> clock_names;     // indexed like the zones' clocks (0: the reference clock)
  std::vector<Rational> initial_clocks;     // of clocks 1, 2, ...
  std::vector<ConcreteTraceStep> concrete;  // empty unless concrete_run is given
  ConcreteRun concrete_run = ConcreteRun::reachability_only;
};

// "witness", "counterexample".
const char* trace_kind_name(TraceKind kind);
// "infinite: the path returns to a state on it (loop)", ... ("" for none).
const char* path_ending_text(PathEnding ending);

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
