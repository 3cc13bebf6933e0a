#pragma once
// The symbolic semantics of a checked UPPAAL network: the zone graph that the
// model checker walks forward and the timed-game solver walks both ways.
//
// A symbolic state is (discrete id, zone). Discrete parts (location vector +
// variables) are hash-consed in a DiscreteStore. Forward zones are kept
// delay-closed ("zone after the delay"): initial() and post() return
// Z = ((Z_src ∩ guard)[resets] ∩ Inv')↑ ∩ Inv' (no ↑ where delay is forbidden),
// extrapolated if the options say so.
//
// Transitions are computed per discrete state and cached: one Transition per
// combination of participating edges (and select bindings). Its clock guard is
// a federation, because a broadcast whose receivers have clock guards splits
// the zone into "receiver takes part" / "receiver's guard is false".
//
// Backward: predecessor(t, X) is the discrete backward step of t applied to a
// federation X of target valuations:
//   { v ∈ guard ∩ Inv_src | v[resets] ∈ X ∩ Inv_tgt }.
// It does not apply the time predecessor (the game solver does, via
// zones::predecessor_safe_delay; the checker via Federation::down()).
//
// See docs/model-checking.md for the exact semantics.

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "gotiga/models/language/checked_system.hpp"
#include "gotiga/models/language/evaluator.hpp"
#include "gotiga/solver/semantics/discrete_store.hpp"
#include "gotiga/solver/zones/dbm.hpp"
#include "gotiga/solver/zones/federation.hpp"

namespace gotiga::solver {

namespace lang = models::language;

class ClockBoundsAnalysis;
class EdgeDispatch;
class ZoneInterner;

// A run-time error of the model (range, index, division), with the edge and
// the state in the message; or a construct the symbolic semantics refuses.
class ModelError : public std::runtime_error {
 public:
  ModelError(models::SourceLocation where, const std::string& message)
      : std::runtime_error(message), where_(std::move(where)) {}
  const models::SourceLocation& where() const { return where_; }

 private:
  models::SourceLocation where_;
};

// The zone library's clock limit (zones::DBM::max_dimension, the reference
// clock included): a diagnostic at the first clock beyond it, if the system has
// one. Verification, solving and synthesis refuse such a system.
std::optional<models::Diagnostic> clock_limit_exceeded(const lang::CheckedSystem& system);

enum class Extrapolation {
  none,        // exact zones (terminates only on models with bounded clocks)
  max_bounds,  // Extra_M (k-normalisation) with per-clock constants M = max(L, U)
  lu_bounds,   // Extra_LU+ with per-clock lower/upper constants: the checker's default
};

// Throws ModelError at its position if a clock constant of `constraint`, or
// a clock reset value of `update`, that is known before the search (a
// literal or constant expression) is beyond the zones' range
// (zones::Bound::max_constant). The ZoneGraph checks its whole system so;
// front ends call these to refuse an input at its own position.
void check_clock_constants(const lang::Constraint& constraint);
void check_clock_constants(const lang::Update& update);

struct ZoneGraphOptions {
  Extrapolation extrapolation = Extrapolation::lu_bounds;
  // Predicates (queries, objectives) whose clock constants must count in the
  // extrapolation bounds.
  std::vector<const lang::Constraint*> extra_constraints;
  // Per-location bounds (static analysis per process location; −∞ for clocks
  // not compared before their next reset); false: one global bound per clock.
  bool local_bounds = true;
  // false: only the transitions of the state most recently asked for are kept
  // (for a search that expands each zone once, where the cache would cost more
  // memory than the recomputation costs time). transitions() references are
  // then valid only until transitions() is called for another state.
  bool cache_transitions = true;
  // Work enumerated to expand one state before anything is stored: (edge,
  // select binding) pairs, and the pairs and broadcast receiver combinations
  // built from them. Beyond it the expansion throws models::ResourceLimit
  // (LimitKind::successors) before doing the work; the construction throws it
  // for an edge whose select alone has more bindings. 0: no limit.
  std::size_t max_successors = default_max_successors;
  static constexpr std::size_t default_max_successors = 1'000'000;
};

// An edge whose select has more than `limit` bindings (the product of its
// ranges): a message naming it, if the system has one.
std::optional<std::string> select_limit_exceeded(const lang::CheckedSystem& system, std::size_t limit);

struct EdgeInstance {
  std::int32_t process = 0;
  std::int32_t edge = 0;  // index in Process::edges
  std::vector<std::int32_t> bindings;
  friend bool operator==(const EdgeInstance&, const EdgeInstance&) = default;
};

struct Transition {
  DiscreteId source = 0;
  DiscreteId target = 0;
  std::vector<EdgeInstance> edges;  // sender (or the single edge) first, then receivers in process order
  std::int32_t channel = -1;        // -1 for internal edges
  bool broadcast = false;
  bool controllable = true;  // all participating edges controllable
  // Clock part of the guards (non-empty); one copy shared by equal guards,
  // owned by the graph.
  const zones::Federation* guard = nullptr;
  std::vector<lang::ClockReset> resets;  // in execution order
};

struct SymbolicState {
  DiscreteId discrete = 0;
  zones::DBM zone;
};

struct Successor {
  std::uint32_t transition;  // index in transitions(source)
  DiscreteId target;         // transitions(source)[transition].target
  zones::DBM zone;           // of the target
};

class ZoneGraph {
 public:
  // Throws ModelError for models outside the analysed subset (unanalysed
  // constructs, priorities, non-conjunctive invariants).
  ZoneGraph(const lang::CheckedSystem& system, ZoneGraphOptions options = {});
  ~ZoneGraph();
  ZoneGraph(const ZoneGraph&) = delete;
  ZoneGraph& operator=(const ZoneGraph&) = delete;

  const lang::CheckedSystem& system() const { return system_; }
  std::uint32_t dimension() const { return dimension_; }
  const DiscreteStore& store() const { return store_; }
  Extrapolation extrapolation() const { return extrapolation_; }
  // Global bounds per clock; zones::DBM::minus_infinity_bound for a clock never compared that way.
  std::span<const std::int32_t> lower_bounds() const { return lower_; }
  std::span<const std::int32_t> upper_bounds() const { return upper_; }

  // The initial state (delay-closed, extrapolated). The zone is empty when the
  // initial valuation violates the invariant.
  SymbolicState initial();
  DiscreteId initial_discrete();

  // All discretely enabled transitions of a discrete state (cached: the
  // reference stays valid as long as the graph lives; see
  // ZoneGraphOptions::cache_transitions for the uncached mode).
  const std::vector<Transition>& transitions(DiscreteId state);
  // Forward successors of a delay-closed zone of `state`.
  void successors(DiscreteId state, const zones::DBM& zone, std::vector<Successor>& out);
  // Post of one transition from a zone of its source: empty if disabled.
  // delay_and_extrapolate = false gives the zone just after the discrete step.
  zones::Federation post(const Transition& transition, const zones::DBM& zone,
                         bool delay_and_extrapolate = true);

  // The discrete backward step (see the file comment). X is over the target's clocks.
  zones::Federation predecessor(const Transition& transition, const zones::Federation& target);
  // Valuations of the source from which `transition` can fire (guard, and the
  // target invariant after the resets): predecessor(t, universal).
  zones::Federation enabled(const Transition& transition);

  // The conjunction of the invariants of a discrete state (empty DBM if its
  // discrete part is false).
  const zones::DBM& invariant(DiscreteId state);
  // No process is in an urgent or committed location and no urgent-channel
  // synchronisation is enabled.
  bool delay_allowed(DiscreteId state);
  bool committed(DiscreteId state);

  // Delay closure within the invariant (if allowed) then extrapolation; the
  // result is appended to `out`. It is one zone, or several when the model
  // has diagonal constraints (the extrapolation splits by them).
  void close_forward(DiscreteId state, zones::DBM zone, std::vector<zones::DBM>& out);
  // Extrapolation alone, appended to `out` (split as above): with the bounds
  // of the state's locations (per-location LU/M bounds where the analysis
  // allows, see docs/model-checking.md).
  void extrapolate(DiscreteId state, zones::DBM zone, std::vector<zones::DBM>& out);

  // Points of a delay-closed zone from which no discrete transition is enabled
  // after any delay (UPPAAL's `deadlock`).
  zones::Federation deadlocked(DiscreteId state, const zones::DBM& zone);

  // A predicate (guard, invariant, query) in a discrete state, as a federation
  // (exact, disjunctions included). `deadlock` leaves are resolved with `zone`
  // (the delay-closed zone of the state), which must then be given.
  // negate = true evaluates the negation.
  zones::Federation evaluate(const lang::Constraint& constraint, DiscreteId state, bool negate = false,
                             const zones::DBM* zone = nullptr);

  // A predicate without clocks and `deadlock` (constraint.has_clocks and
  // has_deadlock false) in a discrete state.
  bool holds_discretely(const lang::Constraint& constraint, DiscreteId state, bool negate = false);

  // Texts for traces and messages.
  std::string describe_discrete(DiscreteId state) const;  // "(Train(0).Appr, Gate.Free) len=0 ..."
  std::string describe_transition(const Transition& transition) const;
  std::vector<std::string> clock_names() const;
  std::string describe_zone(const zones::DBM& zone) const;

  std::size_t memory_bytes() const;

 private:
  // Computed once per discrete state (a complete type: kept in a deque).
  struct DiscreteInfo {
    const zones::DBM* invariant = nullptr;  // shared (ZoneInterner); null until computed
    bool transitions_computed = false;      // cached in cached_transitions_
    bool urgency_known = false;             // delay_allowed accounts for enabled urgent channels
    bool delay_allowed = true;
    bool committed = false;
  };
  DiscreteInfo& info(DiscreteId state);
  void compute_transitions(DiscreteId state, DiscreteInfo& info, std::vector<Transition>& out);
  lang::EvaluationContext context(DiscreteId state, const std::int32_t* bindings) const;
  zones::Federation evaluate_node(const lang::Constraint& c, std::int32_t node, DiscreteId state, bool negate,
                                  const zones::DBM* zone, const std::int32_t* bindings);
  [[noreturn]] void fail_in_edge(const lang::EvaluationError& error, DiscreteId state,
                                 const std::vector<EdgeInstance>& edges) const;
  std::string describe_edge(const EdgeInstance& edge) const;
  void compute_clock_bounds(const ZoneGraphOptions& options);
  // Extrapolation without splitting (models without diagonal constraints):
  // with the state's bounds, or the global ones.
  void extrapolate(DiscreteId state, zones::DBM& zone);
  void extrapolate(zones::DBM& zone) const;

  const lang::CheckedSystem& system_;
  std::uint32_t dimension_;
  Extrapolation extrapolation_;
  bool cache_transitions_;
  std::size_t max_successors_;
  bool has_urgent_channels_;
  bool diagonal_ = false;
  std::vector<std::int32_t> lower_, upper_, maximal_;
  std::vector<zones::ClockConstraint> diagonals_;  // split by in extrapolation (diagonal models)
  std::vector<zones::DBM> parts_;                  // scratch for close_forward
  std::unique_ptr<ClockBoundsAnalysis> bounds_;
  std::unique_ptr<ZoneInterner> shared_zones_;  // invariants and guards
  std::unique_ptr<EdgeDispatch> dispatch_;      // the edges that may leave a location in a state
  std::vector<std::int32_t> local_lower_, local_upper_, local_maximal_;
  DiscreteStore store_;
  lang::Evaluator evaluator_;
  std::deque<DiscreteInfo> infos_;                          // per discrete state
  std::deque<std::vector<Transition>> cached_transitions_;  // per discrete state, when caching
  std::size_t info_bytes_ = 0;
  std::vector<std::int32_t> scratch_locations_, scratch_variables_;
  static constexpr DiscreteId no_state = UINT32_MAX;
  DiscreteId recent_state_ = no_state;  // uncached mode: whose transitions recent_transitions_ holds
  std::vector<Transition> recent_transitions_;
};

}  // namespace gotiga::solver
