// Büchi games with time divergence on the zone graph of the model extended
// by a tick observer (buchi.hpp). With Tick(e) for the observer's edge, the
// winning set is the greatest fixpoint
//   Y = Reach_p( q ∩ Next_p(Y) ),   Next_p(Y) = μX. π_p(X; a tick edge wins into Y ∪ X)
// where Reach_p(G) = μX. G ∪ π_p(X) is the reachability attractor of the
// plain game (forced transitions, ties to the environment) that must also
// keep p, and π_p is its controllable predecessor with ¬p as the bad set.
// From a point of Y the controller forces a visit to q from which it forces a
// tick into Y: infinitely many visits, a time unit between ticks.

#include "gotiga/solver/game/buchi.hpp"

#include <algorithm>
#include <chrono>
#include <map>

#include "game/arena.hpp"
#include "game/clock_process.hpp"
#include "gotiga/models/diagnostics.hpp"
#include "gotiga/models/stopwatch.hpp"

namespace gotiga::solver::game {

using zones::Federation;
namespace lang = models::language;

namespace {

// `network` with the divergence observer: one location, gotiga_tick <= 1, and
// an uncontrollable edge at gotiga_tick == 1 that resets it (forced there).
void add_divergence_observer(models::Network& network, const lang::CheckedQuery& query) {
  models::Template& observer =
      add_clock_process(network, query, divergence_process, divergence_clock,
                        std::string(divergence_clock) + " <= 1", "the Büchi game's divergence observer");
  models::Edge tick;
  tick.source = tick.target = observer.initial;
  tick.guard.text = std::string(divergence_clock) + " == 1";
  tick.assignment.text = std::string(divergence_clock) + " = 0";
  tick.controllable = false;
  observer.edges.push_back(tick);
}

// The game's sets, per node of the arena.
class BuchiGame {
 public:
  BuchiGame(Arena& arena, std::int32_t observer, const lang::Constraint* stay, const lang::Constraint* goal)
      : arena_(arena), dimension_(arena.dimension()) {
    ZoneGraph& graph = arena.graph();
    for (std::uint32_t n = 0; n < arena.nodes().size(); ++n) {
      const GameNode& node = arena.node(n);
      Federation bad =
          stay && !stay->is_true() ? graph.evaluate(*stay, node.discrete, true) : Federation(dimension_);
      bad &= node.zone;
      Federation q = graph.evaluate(*goal, node.discrete) & Federation(node.zone);
      bad_.push_back(std::move(bad));
      goal_.push_back(q - bad_.back());
      std::vector<bool> ticks;
      for (const auto& e : node.edges) {
        const Transition& t = arena.transition(node, e);
        ticks.push_back(std::any_of(t.edges.begin(), t.edges.end(),
                                    [&](const EdgeInstance& i) { return i.process == observer; }));
      }
      tick_.push_back(std::move(ticks));
    }
  }

  std::size_t size() const { return bad_.size(); }
  Federation everything(std::uint32_t n) {
    return Federation(arena_.node(n).zone) & Federation(arena_.graph().invariant(arena_.node(n).discrete));
  }

  // μX. goal ∪ π_p(X), where a tick edge's target counts as won in
  // `tick_won` ∪ X (nullptr: like any edge, in X).
  std::vector<Federation> attractor(const std::vector<Federation>& goal,
                                    const std::vector<Federation>* tick_won) {
    std::vector<Federation> x(size(), Federation(dimension_));
    for (bool changed = true; changed;) {
      changed = false;
      for (std::uint32_t n = 0; n < size(); ++n) {
        Federation v = predecessor(n, x, goal[n], tick_won);
        if (v.is_subset_of(x[n])) continue;
        v.reduce();
        x[n] = std::move(v);
        changed = true;
      }
    }
    return x;
  }

  const Federation& goal(std::uint32_t n) const { return goal_[n]; }

 private:
  Federation predecessor(std::uint32_t n, const std::vector<Federation>& x, const Federation& goal,
                         const std::vector<Federation>* tick_won) {
    const GameNode& node = arena_.node(n);
    ZoneGraph& graph = arena_.graph();
    Federation good = x[n] | goal;
    Federation bad = bad_[n];
    for (std::size_t k = 0; k < node.edges.size(); ++k) {
      const auto& e = node.edges[k];
      const Transition& t = arena_.transition(node, e);
      const Federation won = tick_won && tick_[n][k] ? x[e.target] | (*tick_won)[e.target] : x[e.target];
      if (t.controllable) {
        if (!won.is_empty()) good |= graph.predecessor(t, won);
        continue;
      }
      bad |= graph.predecessor(t, Federation(arena_.node(e.target).zone) - won);
      if (!won.is_empty())
        good |= graph.predecessor(t, won) & arena_.forced_region(node.discrete, e.transition);
    }
    return arena_.timed_predecessor(n, std::move(good), bad, goal);
  }

  Arena& arena_;
  std::uint32_t dimension_;
  std::vector<Federation> bad_, goal_;
  std::vector<std::vector<bool>> tick_;  // per node and edge: the observer's tick
};

}  // namespace

std::unique_ptr<SolvedBuchi> solve_buchi(const lang::CheckedSystem& system, const lang::CheckedQuery& query,
                                         const QueryOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (!system.network || !query.document)
    throw models::InputError(query.where, "a Büchi query needs the model's network to add its observer to");
  auto out = std::make_unique<SolvedBuchi>();
  out->network = *system.network;
  add_divergence_observer(out->network, query);
  models::Diagnostics diagnostics;
  out->system = lang::check_network(out->network, diagnostics);
  if (!diagnostics.has_errors())
    out->query = lang::check_queries(out->system, {*query.document}, diagnostics);
  diagnostics.throw_if_errors();
  if (out->query.size() != 1)
    throw models::InputError(query.where, "the Büchi query does not compile with its observer");
  const lang::CheckedQuery& checked = out->query.front();
  out->graph = std::make_unique<ZoneGraph>(out->system, game_graph_options(checked, options));
  ZoneGraph& graph = *out->graph;

  Objective objective;  // only for the arena's bookkeeping; the sets are the game's own
  objective.goal = &checked.q;
  objective.text = checked.formula;
  Arena arena(graph, objective, options.solver, false);
  out->limit = limit_reached_by([&] { arena.expand_all(options.solver.progress, start); });
  if (out->limit) {
    out->states = arena.nodes().size();
    out->seconds = models::seconds_since(start);
    return out;
  }
  std::int32_t observer = -1;
  for (std::size_t p = 0; p < out->system.processes.size(); ++p)
    if (out->system.processes[p].name == divergence_process) observer = static_cast<std::int32_t>(p);
  BuchiGame game(arena, observer, checked.p.is_true() ? nullptr : &checked.p, &checked.q);

  std::vector<Federation> y;
  for (std::uint32_t n = 0; n < game.size(); ++n) y.push_back(game.everything(n));
  for (bool shrunk = true; shrunk;) {
    ++out->rounds;
    const std::vector<Federation> next_tick =
        game.attractor(std::vector<Federation>(game.size(), Federation(graph.dimension())), &y);
    std::vector<Federation> visit;
    for (std::uint32_t n = 0; n < game.size(); ++n) visit.push_back(game.goal(n) & next_tick[n]);
    std::vector<Federation> next = game.attractor(visit, nullptr);
    shrunk = false;
    for (std::uint32_t n = 0; n < game.size(); ++n) {
      next[n] &= y[n];
      if (!y[n].is_subset_of(next[n])) shrunk = true;
    }
    y = std::move(next);
  }

  std::vector<std::int64_t> zero(graph.dimension(), 0);
  out->winning = y[0].contains(zero, 1);
  out->states = arena.nodes().size();
  std::map<DiscreteId, std::size_t> index;
  for (std::uint32_t n = 0; n < game.size(); ++n) {
    const DiscreteId d = arena.node(n).discrete;
    auto [it, inserted] = index.try_emplace(d, out->states_by_discrete.size());
    if (inserted) out->states_by_discrete.push_back({d, Federation(graph.dimension())});
    out->states_by_discrete[it->second].winning |= y[n];
  }
  for (auto& s : out->states_by_discrete) s.winning.reduce();
  out->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace gotiga::solver::game
