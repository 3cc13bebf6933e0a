// The naive backward fixed point: explore the whole zone graph, then apply
// the controllable-predecessor operator to every node at once (Jacobi
// iteration on a snapshot) until nothing changes. Deliberately written apart
// from the on-the-fly update so that the two can check each other.

#include "game/arena.hpp"
#include "gotiga/models/stopwatch.hpp"

namespace gotiga::solver::game {

using zones::Federation;

namespace {

// π(X)[n] for reachability: q ∪ Pred_t(X[n] ∪ q ∪ ⋃c pre(X[m]) ∪ ⋃u (pre(X[m]) ∩ forced), ⋃u pre(Z[m] − X[m])
// ∪ lost).
Federation controllable_predecessor(Arena& arena, std::uint32_t n, const std::vector<Federation>& x) {
  GameNode& node = arena.node(n);
  ZoneGraph& graph = arena.graph();
  Federation good = x[n] | arena.goal(n);
  Federation bad = arena.lost(n);
  for (const auto& e : node.edges) {
    const Transition& t = arena.transition(node, e);
    const Federation& win_target = x[e.target];
    if (t.controllable) {
      good |= graph.predecessor(t, win_target);
    } else {
      bad |= graph.predecessor(t, Federation(arena.node(e.target).zone) - win_target);
      good |= graph.predecessor(t, win_target) & arena.forced_region(node.discrete, e.transition);
    }
  }
  return arena.timed_predecessor(n, std::move(good), bad, arena.goal(n));
}

// The environment's predecessor for safety: lost ∪ PredEnv((X[n] ∪ ⋃u pre(X[m])) − q, ⋃c pre(Z[m] − X[m]) ∪
// q).
Federation uncontrollable_predecessor(Arena& arena, std::uint32_t n, const std::vector<Federation>& x) {
  GameNode& node = arena.node(n);
  ZoneGraph& graph = arena.graph();
  Federation attract = x[n] | arena.lost(n);
  Federation escape = arena.goal(n);
  for (const auto& e : node.edges) {
    const Transition& t = arena.transition(node, e);
    if (t.controllable)
      escape |= graph.predecessor(t, Federation(arena.node(e.target).zone) - x[e.target]);
    else
      attract |= graph.predecessor(t, x[e.target]);
  }
  attract -= arena.goal(n);
  attract &= Federation(graph.invariant(node.discrete));
  Federation l =
      graph.delay_allowed(node.discrete) ? zones::predecessor_delay_environment(attract, escape) : attract;
  return (l | arena.lost(n)) & Federation(node.zone) & Federation(graph.invariant(node.discrete));
}

}  // namespace

GameResult solve_backward(ZoneGraph& graph, const Objective& objective, const SolverOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Arena arena(graph, objective, options, false);
  // 1. The whole forward zone graph.
  arena.expand_all(options.progress, start);
  // 2. Iterate the predecessor operator from the empty set.
  const std::size_t count = arena.nodes().size();
  const bool reachability = objective.kind == ObjectiveKind::reachability;
  std::vector<Federation> x(count, Federation(arena.dimension()));
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<Federation> next;
    next.reserve(count);
    for (std::uint32_t n = 0; n < count; ++n)
      next.push_back(reachability ? controllable_predecessor(arena, n, x)
                                  : uncontrollable_predecessor(arena, n, x));
    for (std::uint32_t n = 0; n < count; ++n) {
      if (!next[n].is_subset_of(x[n])) {
        changed = true;
        arena.update(n, next[n]);
        x[n] = std::move(next[n]);
      }
    }
  }
  GameResult result;
  arena.finish(result);
  return result;
}

}  // namespace gotiga::solver::game
