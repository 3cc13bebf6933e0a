// Cooperative reachability (E<> control: A<> q, E<> control: A[ p U q ]):
// the whole zone graph is explored once; on that arena the plain game's
// winning set (guaranteed) is the usual controllable-predecessor fixpoint,
// and the cooperative set is the least fixpoint of the predecessor operator
// in which every transition, the environment's too, is a move towards the
// goal and nothing is bad but leaving p. The cooperative fixpoint is
// iterated Jacobi-style, so its k-th layer holds exactly the points that
// reach the goal in k rounds: the cooperative rules follow the layers.

#include "gotiga/solver/game/cooperative.hpp"

#include <algorithm>
#include <chrono>
#include <map>

#include "game/arena.hpp"
#include "gotiga/models/stopwatch.hpp"

namespace gotiga::solver::game {

using zones::Federation;

namespace {

// Points of node n that reach the goal through p by delays and moves of
// either player into `x` (the current cooperative sets).
Federation cooperative_predecessor(Arena& arena, std::uint32_t n, const std::vector<Federation>& x) {
  GameNode& node = arena.node(n);
  ZoneGraph& graph = arena.graph();
  Federation good = x[n] | arena.goal(n);
  for (const auto& e : node.edges)
    if (!x[e.target].is_empty()) good |= graph.predecessor(arena.transition(node, e), x[e.target]);
  return arena.timed_predecessor(n, std::move(good), arena.lost(n), arena.goal(n));
}

void add_rule(CooperativeStrategyState& state, std::optional<std::uint32_t> transition, bool controllable,
              Federation zone) {
  if (zone.is_empty()) return;
  for (auto& rule : state.rules) {
    if (rule.transition == transition) {
      rule.zone.add(std::move(zone));
      return;
    }
  }
  state.rules.push_back({std::move(zone), transition, controllable});
}

}  // namespace

SolvedCooperative solve_cooperative(const models::language::CheckedSystem& system,
                                    const models::language::CheckedQuery& query,
                                    const QueryOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  SolvedCooperative out;
  out.graph = std::make_unique<ZoneGraph>(system, game_graph_options(query, options));
  out.objective = objective_of(query);
  ZoneGraph& graph = *out.graph;
  const auto dimension = graph.dimension();

  Arena arena(graph, out.objective, options.solver, false);
  out.limit = limit_reached_by([&] { arena.expand_all(options.solver.progress, start); });
  if (out.limit) {
    out.states = arena.nodes().size();
    out.seconds = models::seconds_since(start);
    return out;
  }
  const std::size_t count = arena.nodes().size();

  // Guaranteed: the plain game, iterated to its fixpoint on the arena.
  for (bool changed = true; changed;) {
    changed = false;
    for (std::uint32_t n = 0; n < count; ++n) changed |= arena.update(n, arena.evaluate(n));
  }

  // Possible: the cooperative fixpoint, remembering each round's new points.
  std::vector<Federation> x(count, Federation(dimension));
  std::vector<std::vector<Federation>> rounds(count);  // per node: points added in round k (k from 0)
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<Federation> next;
    next.reserve(count);
    for (std::uint32_t n = 0; n < count; ++n) next.push_back(cooperative_predecessor(arena, n, x));
    for (std::uint32_t n = 0; n < count; ++n) {
      Federation added = next[n] - x[n];
      added.reduce();
      if (!added.is_empty()) changed = true;
      rounds[n].push_back(std::move(added));
    }
    x = std::move(next);
  }

  std::vector<std::int64_t> zero(dimension, 0);
  out.possible = x[0].contains(zero, 1);
  out.guaranteed = arena.node(0).winning.contains(zero, 1);

  // Per discrete state: the sets, and the cooperative rules on the possible
  // points (a point takes the rule of the earliest round that holds it).
  std::map<DiscreteId, std::vector<std::uint32_t>> by_state;
  std::vector<DiscreteId> order;
  for (std::uint32_t n = 0; n < count; ++n) {
    auto [it, inserted] = by_state.try_emplace(arena.node(n).discrete);
    if (inserted) order.push_back(arena.node(n).discrete);
    it->second.push_back(n);
  }
  for (const DiscreteId discrete : order) {
    const auto& members = by_state[discrete];
    CooperativeState sets{discrete, Federation(dimension), Federation(dimension)};
    for (const std::uint32_t n : members) {
      sets.guaranteed |= arena.node(n).winning;
      sets.possible |= x[n];
    }
    sets.possible -= sets.guaranteed;
    sets.guaranteed.reduce();
    sets.possible.reduce();

    CooperativeStrategyState rules;
    rules.discrete = discrete;
    Federation covered = sets.guaranteed;
    for (const std::uint32_t n : members) covered |= arena.goal(n);
    std::size_t round_count = 0;
    for (const std::uint32_t n : members) round_count = std::max(round_count, rounds[n].size());
    for (std::size_t k = 0; k < round_count; ++k) {
      for (const std::uint32_t n : members) {
        if (k >= rounds[n].size()) continue;
        Federation remaining = rounds[n][k] - covered;
        if (remaining.is_empty()) continue;
        covered |= remaining;
        const GameNode& node = arena.node(n);
        for (const auto& e : node.edges) {
          if (remaining.is_empty()) break;
          // The target's points of earlier rounds.
          Federation earlier(dimension);
          for (std::size_t j = 0; j < k && j < rounds[e.target].size(); ++j) earlier |= rounds[e.target][j];
          if (earlier.is_empty()) continue;
          const Transition& t = arena.transition(node, e);
          Federation act = graph.predecessor(t, earlier) & remaining;
          if (act.is_empty()) continue;
          remaining -= act;
          add_rule(rules, e.transition, t.controllable, std::move(act));
        }
        // The rest reaches an earlier round's point by waiting.
        add_rule(rules, std::nullopt, true, std::move(remaining));
      }
    }
    for (auto& rule : rules.rules) rule.zone.reduce();
    std::stable_sort(rules.rules.begin(), rules.rules.end(), [](const auto& a, const auto& b) {
      return !a.transition.has_value() && b.transition.has_value();
    });
    if (!rules.rules.empty()) out.cooperative_strategy.push_back(std::move(rules));
    out.states_by_discrete.push_back(std::move(sets));
  }

  GameResult plain;
  arena.finish(plain);
  out.states = plain.states;
  // The controller's layered rules on its own winning points, whether or not
  // the initial state is among them.
  plain.winning = true;
  out.guaranteed_strategy = extract_strategy(graph, plain);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace gotiga::solver::game
