#pragma once
// The explored part of the game: symbolic states (nodes) keyed by discrete
// state and zone, their edges, and the per-state sets both algorithms use
// (goal, lost, forced regions). Shared by on_the_fly.cpp and backward.cpp;
// the two differ only in the order in which they explore and update.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "game/game_node.hpp"
#include "gotiga/models/diagnostics.hpp"
#include "gotiga/solver/game/game_solver.hpp"
#include "semantics/subsumption_store.hpp"

namespace gotiga::solver::game {

// Thrown out of the search past SolverOptions::max_states; solve() turns it
// into GameResult::limit.
struct StoredStatesExceeded {
  std::string message;
  std::size_t states = 0;
};

// Runs `search`, returning the limit it stopped at (StoredStatesExceeded or
// the graph's ResourceLimit), as every search reports a limit (search.hpp).
template <class Search>
std::optional<SearchLimit> limit_reached_by(Search&& search) {
  try {
    search();
  } catch (const StoredStatesExceeded& e) {
    return SearchLimit{models::LimitKind::stored_states, e.message};
  } catch (const models::ResourceLimit& e) {
    return SearchLimit{e.kind(), e.what()};
  }
  return std::nullopt;
}

class Arena {
 public:
  // cover_included: a new node whose zone includes existing nodes of its
  // discrete state covers them (GameNode::covered_by); without it (the
  // backward fixed point, kept naive as the on-the-fly's reference) they stay.
  Arena(ZoneGraph& graph, const Objective& objective, const SolverOptions& options, bool cover_included);
  Arena(const Arena&) = delete;  // the store points at the arena
  Arena& operator=(const Arena&) = delete;

  ZoneGraph& graph() { return graph_; }
  const Objective& objective() const { return objective_; }
  std::vector<GameNode>& nodes() { return nodes_; }
  GameNode& node(std::uint32_t n) { return nodes_[n]; }
  std::uint32_t dimension() const { return graph_.dimension(); }

  // A node of `discrete` whose zone includes `zone`, created if there is none;
  // `created` tells which. Reusing a larger zone is sound: every node's set is
  // exact on its whole zone, and its zone is closed under the successors. A
  // created node covers the nodes it includes, if the arena covers.
  std::uint32_t intern(DiscreteId discrete, zones::DBM zone, bool& created);
  // Computes the successors of n (once), creating nodes; returns the created ones.
  std::vector<std::uint32_t> expand(std::uint32_t n);
  // Expands every node, the new ones included: the whole forward zone graph
  // (the solvers that need all of it before their fixpoints). Throws as
  // expand does at a limit; `progress` (may be empty) is called now and then.
  void expand_all(const ProgressCallback& progress, std::chrono::steady_clock::time_point start);

  // The timed step of every game predecessor on node n: the points of its
  // zone (within the invariant) that reach `good` by waiting without
  // touching `bad` first (just `good - bad` where time may not pass), or are
  // in `goal`.
  zones::Federation timed_predecessor(std::uint32_t n, zones::Federation good, zones::Federation bad,
                                      const zones::Federation& goal);

  const Transition& transition(const GameNode& node, const GameNode::Edge& edge) {
    return graph_.transitions(node.discrete)[edge.transition];
  }
  bool controllable(const GameNode& node, const GameNode::Edge& edge) {
    return transition(node, edge).controllable;
  }

  // q ∩ zone, and for reachability (¬p ∧ ¬q) ∩ zone, per node (cached).
  const zones::Federation& goal(std::uint32_t n);
  const zones::Federation& lost(std::uint32_t n);  // points that violate the objective at once

  // Points of the source zone where an uncontrollable transition is forced
  // (docs/semantics.md, "Forced transitions"); empty for controllable ones.
  const zones::Federation& forced_region(DiscreteId discrete, std::uint32_t transition);

  // One update of n from the current sets of its successors: the new
  // attractor set (winning for reachability, losing for safety).
  zones::Federation evaluate(std::uint32_t n);

  // Records `value` as n's attractor if it grew; returns whether it did.
  bool update(std::uint32_t n, zones::Federation value);

  const zones::Federation& attractor(const GameNode& node) const {
    return objective_.kind == ObjectiveKind::reachability ? node.winning : node.losing;
  }
  // The initial state (node 0, all clocks zero) is in the attractor.
  bool initial_in_attractor() const;

  std::uint64_t updates() const { return rank_; }
  void finish(GameResult& result);

 private:
  zones::Federation evaluate_reachability(std::uint32_t n);
  zones::Federation evaluate_safety(std::uint32_t n);
  zones::Federation predicate(const models::language::Constraint* c, DiscreteId d, bool negate, bool absent);
  void compute_forced(DiscreteId discrete);

  ZoneGraph& graph_;
  Objective objective_;
  SolverOptions options_;
  bool cover_included_;
  std::vector<GameNode> nodes_;
  std::vector<std::uint32_t> next_matched_;  // per node: the store's link
  struct MatchedNodes {
    Arena* arena;
    const zones::DBM& zone(std::uint32_t n) const { return arena->nodes_[n].zone; }
    std::uint32_t& next(std::uint32_t n) { return arena->next_matched_[n]; }
  };
  SubsumptionStore<MatchedNodes> by_discrete_;  // the nodes matched by intern()
  std::vector<zones::Federation> goal_, lost_;
  std::vector<bool> sets_computed_;
  std::unordered_map<DiscreteId, std::vector<zones::Federation>> forced_;
  std::uint64_t rank_ = 0;
};

}  // namespace gotiga::solver::game
