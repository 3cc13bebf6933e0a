#pragma once
// Timed-game solving on the zone graph, with UPPAAL-TIGA's semantics
// (docs/semantics.md): the controller waits or takes controllable edges, the
// environment may take an uncontrollable edge at any moment and wins ties,
// invariants force the environment per component ("forced transitions").
//
// Two independent algorithms answer the same question:
//   on_the_fly  the symbolic on-the-fly algorithm of Cassez et al. (CONCUR'05,
//               corrected as in the games book): forward exploration with
//               back-propagation of winning (reachability) or losing (safety)
//               federations, stopping as soon as the initial state is decided;
//   backward    the naive fixed point: the whole zone graph first, then the
//               controllable-predecessor operator iterated to a fixpoint.
// Winning sets are never extrapolated. Forward zones may be (any finite cover
// of the state space closed under successors is sound, because every node's
// set is computed exactly on its whole zone); gotiga uses Extra_LU+.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "gotiga/solver/game/objective.hpp"
#include "gotiga/solver/search.hpp"
#include "gotiga/solver/semantics/zone_graph.hpp"
#include "gotiga/solver/zones/federation.hpp"

namespace gotiga::solver::game {

enum class Algorithm { on_the_fly, backward };

struct SolverOptions {
  Algorithm algorithm = Algorithm::on_the_fly;
  SearchOrder forward_order = SearchOrder::breadth_first;
  // Re-evaluations before new forward steps (TIGA's default for reachability)
  // or forward steps first (its default for safety).
  bool backward_first = true;
  std::size_t max_states = 0;  // symbolic states (nodes); 0: no limit
  // Called now and then (every 1024 steps) for a progress display.
  ProgressCallback progress;
};

// The explored arena (its nodes and their sets): private to the solver,
// read by strategy extraction and controller construction.
struct SolvedArena;

// One explored symbolic state as tests and diagnostics see it: a view into
// the GameResult it came from, valid while that result lives.
struct ExploredState {
  DiscreteId discrete;
  const zones::DBM& zone;            // delay-closed forward zone
  const zones::Federation& winning;  // points of `zone` from which the controller wins
  // On the fly only: a later node of the same discrete state whose zone
  // includes this one's; its sets restricted to this zone are this node's.
  std::optional<std::uint32_t> covered_by;
};

struct GameResult {
  // Set when the search stopped at a limit (max_states, the graph's
  // max_successors): the game is undecided, `winning` is false and means
  // nothing, `states` are the nodes stored by then and there is no arena.
  std::optional<SearchLimit> limit;
  bool winning = false;        // the initial state is winning for the controller
  bool decided_early = false;  // the on-the-fly search stopped before exploring everything
  ObjectiveKind kind = ObjectiveKind::reachability;
  std::size_t states = 0;   // symbolic states (nodes) explored
  std::size_t updates = 0;  // successful re-evaluations
  // Shared, never modified after solve: copies of a result read the same arena.
  std::shared_ptr<const SolvedArena> arena;
  // Per discrete state and transition: where an uncontrollable transition is
  // forced and so acts as the controller's (docs/semantics.md).
  std::unordered_map<DiscreteId, std::vector<zones::Federation>> forced;
};

// Solves `objective` on `graph`. A limit is returned (GameResult::limit,
// solver/search.hpp); throws ModelError on run-time errors of the model.
GameResult solve(ZoneGraph& graph, const Objective& objective, const SolverOptions& options = {});

// Explored state n of `result` (0 is the initial state; n < result.states).
ExploredState explored_state(const GameResult& result, std::uint32_t n);

}  // namespace gotiga::solver::game
