#include "game/arena.hpp"

#include <algorithm>

#include "gotiga/models/diagnostics.hpp"
#include "gotiga/models/stopwatch.hpp"

namespace gotiga::solver::game {

using zones::Bound;
using zones::DBM;
using zones::Federation;
namespace lang = models::language;

Arena::Arena(ZoneGraph& graph, const Objective& objective, const SolverOptions& options, bool cover_included)
    : graph_(graph),
      objective_(objective),
      options_(options),
      cover_included_(cover_included),
      by_discrete_(MatchedNodes{this}, cover_included) {
  SymbolicState initial = graph_.initial();
  bool created = false;
  intern(initial.discrete, std::move(initial.zone), created);
}

std::uint32_t Arena::intern(DiscreteId discrete, DBM zone, bool& created) {
  const auto id = static_cast<std::uint32_t>(nodes_.size());
  if (const std::uint32_t existing = by_discrete_.insert(discrete, zone, id); existing != by_discrete_.none) {
    created = false;
    return existing;
  }
  if (options_.max_states != 0 && nodes_.size() >= options_.max_states)
    throw StoredStatesExceeded{
        "more than " + std::to_string(options_.max_states) + " symbolic states; the game is not decided",
        nodes_.size()};
  nodes_.emplace_back(discrete, std::move(zone));
  next_matched_.push_back(by_discrete_.none);
  if (cover_included_) {
    // Forward zones of a state tend to grow as the exploration goes on: the
    // nodes the new one includes take their sets from it from now on (they
    // are its parents, so they follow its updates) and are no longer matched.
    for (const std::uint32_t other : by_discrete_.covered()) {
      nodes_[other].covered_by = id;
      nodes_[id].parents.push_back(other);
    }
  }
  goal_.emplace_back(dimension());
  lost_.emplace_back(dimension());
  sets_computed_.push_back(false);
  created = true;
  return id;
}

void Arena::expand_all(const ProgressCallback& progress, std::chrono::steady_clock::time_point start) {
  for (std::uint32_t n = 0; n < nodes_.size(); ++n) {
    expand(n);
    if (progress && (n & 1023u) == 0)
      progress({nodes_.size(), nodes_.size() - n, nodes_.size(), models::seconds_since(start)});
  }
}

Federation Arena::timed_predecessor(std::uint32_t n, Federation good, Federation bad,
                                    const Federation& goal) {
  const GameNode& node = nodes_[n];
  const DBM& invariant = graph_.invariant(node.discrete);
  DBM within(node.zone);
  Federation w(dimension());
  if (within.intersect(invariant)) {
    if (graph_.delay_allowed(node.discrete)) {
      // Only the points a delay from the zone can reach matter: every path from `within` stays in
      // its future within the (convex) invariant, so cutting both sets to it is exact. It drops
      // the pieces the predecessors of the edges bring from outside the zone, which would
      // otherwise fragment every intersection below.
      DBM reachable(within);
      reachable.up();
      if (reachable.intersect(invariant)) {
        good &= reachable;
        bad &= reachable;
        good.reduce();
        bad.reduce();
        w = zones::predecessor_safe_delay(good, bad, within);
      }
    } else {
      good &= within;
      w = std::move(good);
      w -= bad;
    }
  }
  w |= goal;
  w &= node.zone;
  w &= invariant;
  return w;
}

std::vector<std::uint32_t> Arena::expand(std::uint32_t n) {
  std::vector<std::uint32_t> created_nodes;
  if (nodes_[n].expanded || nodes_[n].covered_by != GameNode::not_covered) return created_nodes;
  nodes_[n].expanded = true;
  std::vector<Successor> successors;
  graph_.successors(nodes_[n].discrete, nodes_[n].zone, successors);
  const DiscreteId source = nodes_[n].discrete;
  for (auto& s : successors) {
    const DiscreteId target = graph_.transitions(source)[s.transition].target;
    bool created = false;
    const std::uint32_t m = intern(target, std::move(s.zone), created);
    nodes_[n].edges.push_back({s.transition, m});
    auto& parents = nodes_[m].parents;
    if (std::find(parents.begin(), parents.end(), n) == parents.end()) parents.push_back(n);
    if (created) created_nodes.push_back(m);
  }
  return created_nodes;
}

Federation Arena::predicate(const lang::Constraint* c, DiscreteId d, bool negate, bool absent) {
  if (c == nullptr) return (absent != negate) ? Federation::universal(dimension()) : Federation(dimension());
  return graph_.evaluate(*c, d, negate);
}

const Federation& Arena::goal(std::uint32_t n) {
  if (!sets_computed_[n]) {
    const GameNode& node = nodes_[n];
    Federation q = predicate(objective_.goal, node.discrete, false, false);
    q.intersect(node.zone);
    // Violating: neither p nor q.
    Federation violating = predicate(objective_.stay, node.discrete, true, true);
    if (!violating.is_empty()) {
      violating.intersect(predicate(objective_.goal, node.discrete, true, false));
      violating.intersect(node.zone);
    }
    goal_[n] = std::move(q);
    lost_[n] = std::move(violating);
    sets_computed_[n] = true;
  }
  return goal_[n];
}

const Federation& Arena::lost(std::uint32_t n) {
  goal(n);
  return lost_[n];
}

void Arena::compute_forced(DiscreteId discrete) {
  const auto& transitions = graph_.transitions(discrete);
  const auto& system = graph_.system();
  const auto locations = graph_.store().locations(discrete);
  std::vector<Federation> regions(transitions.size(), Federation(dimension()));
  const std::size_t processes = system.processes.size();

  // Per process: where its own invariant stops time (or its location is
  // urgent/committed), minus where one of its controllable edges can fire.
  std::vector<Federation> boundary(processes, Federation(dimension()));
  std::vector<bool> boundary_known(processes, false);
  auto process_boundary = [&](std::size_t p) -> const Federation& {
    if (boundary_known[p]) return boundary[p];
    boundary_known[p] = true;
    const auto& location = system.processes[p].locations[static_cast<std::size_t>(locations[p])];
    if (location.urgent || location.committed) {
      boundary[p] = Federation::universal(dimension());
    } else if (!location.invariant.is_true()) {
      Federation invariant = graph_.evaluate(location.invariant, discrete);
      for (const DBM& zone : invariant) {
        for (std::uint32_t k = 1; k < dimension(); ++k) {
          const Bound upper = zone.at(k, 0);
          if (upper.is_infinite()) continue;
          DBM at_bound(zone);
          if (at_bound.constrain(0, k, Bound::weak(-upper.constant()))) boundary[p].add(std::move(at_bound));
        }
      }
    }
    if (boundary[p].is_empty()) return boundary[p];
    for (const auto& t : transitions) {
      if (!t.controllable) continue;
      bool involves = std::any_of(t.edges.begin(), t.edges.end(), [&](const EdgeInstance& e) {
        return static_cast<std::size_t>(e.process) == p;
      });
      if (involves) boundary[p].subtract(graph_.enabled(t));
    }
    return boundary[p];
  };

  // A transition is forced where one of its processes is forced and takes part
  // with an uncontrollable edge: that process cannot stay, so the move cannot
  // be refused (its partners' edges follow it).
  for (std::size_t k = 0; k < transitions.size(); ++k) {
    const auto& t = transitions[k];
    if (t.controllable) continue;
    Federation forcing(dimension());
    for (const auto& e : t.edges) {
      const auto& edge =
          system.processes[static_cast<std::size_t>(e.process)].edges[static_cast<std::size_t>(e.edge)];
      if (!edge.controllable) forcing.add(process_boundary(static_cast<std::size_t>(e.process)));
    }
    if (forcing.is_empty()) continue;
    Federation region = graph_.enabled(t);
    region.intersect(forcing);
    regions[k] = std::move(region);
  }
  forced_.emplace(discrete, std::move(regions));
}

const Federation& Arena::forced_region(DiscreteId discrete, std::uint32_t transition) {
  auto it = forced_.find(discrete);
  if (it == forced_.end()) {
    compute_forced(discrete);
    it = forced_.find(discrete);
  }
  return it->second[transition];
}

Federation Arena::evaluate(std::uint32_t n) {
  if (const std::uint32_t cover = nodes_[n].covered_by; cover != GameNode::not_covered) {
    Federation value(attractor(nodes_[cover]));
    value.intersect(nodes_[n].zone);
    value.add(objective_.kind == ObjectiveKind::reachability ? goal(n) : lost(n));
    return value;
  }
  // Before its successors are known nothing beyond the decided points is safe
  // to claim: an unknown uncontrollable edge might leave at once.
  if (!nodes_[n].expanded) return objective_.kind == ObjectiveKind::reachability ? goal(n) : lost(n);
  return objective_.kind == ObjectiveKind::reachability ? evaluate_reachability(n) : evaluate_safety(n);
}

// Win = q ∪ Pred_t( Win ∪ q ∪ Pred_c(Win') ∪ Pred_forced(Win'),  Pred_u(Z' − Win') ∪ lost ) ∩ Z
Federation Arena::evaluate_reachability(std::uint32_t n) {
  const Federation& q = goal(n);
  const Federation& violating = lost(n);
  GameNode& node = nodes_[n];
  Federation good(node.winning);
  good.add(q);
  Federation bad(violating);
  for (const auto& e : node.edges) {
    const Transition& t = transition(node, e);
    const GameNode& target = nodes_[e.target];
    if (t.controllable) {
      if (!target.winning.is_empty()) good.add(graph_.predecessor(t, target.winning));
      continue;
    }
    Federation losing_target(target.zone);
    losing_target.subtract(target.winning);
    if (!losing_target.is_empty()) bad.add(graph_.predecessor(t, losing_target));
    if (!target.winning.is_empty()) {
      const Federation& forced = forced_region(node.discrete, e.transition);
      if (!forced.is_empty()) {
        Federation forced_win = graph_.predecessor(t, target.winning);
        forced_win.intersect(forced);
        good.add(std::move(forced_win));
      }
    }
  }
  return timed_predecessor(n, std::move(good), std::move(bad), q);
}

// Lose = bad ∪ PredEnv( (Lose ∪ Pred_u(Lose')) − q,  Pred_c(Z' − Lose') ∪ q ) ∩ Z
Federation Arena::evaluate_safety(std::uint32_t n) {
  const Federation& q = goal(n);
  const Federation& violating = lost(n);
  GameNode& node = nodes_[n];
  Federation attract(node.losing);
  attract.add(violating);
  Federation escape(q);
  for (const auto& e : node.edges) {
    const Transition& t = transition(node, e);
    const GameNode& target = nodes_[e.target];
    if (t.controllable) {
      Federation safe_target(target.zone);
      safe_target.subtract(target.losing);
      if (!safe_target.is_empty()) escape.add(graph_.predecessor(t, safe_target));
    } else if (!target.losing.is_empty()) {
      attract.add(graph_.predecessor(t, target.losing));
    }
  }
  attract.subtract(q);
  attract.intersect(graph_.invariant(node.discrete));
  Federation result(dimension());
  if (graph_.delay_allowed(node.discrete))
    result = zones::predecessor_delay_environment(attract, escape);
  else
    result = std::move(attract);
  result.add(violating);
  result.intersect(node.zone);
  result.intersect(graph_.invariant(node.discrete));
  return result;
}

bool Arena::update(std::uint32_t n, Federation value) {
  GameNode& node = nodes_[n];
  Federation& current = objective_.kind == ObjectiveKind::reachability ? node.winning : node.losing;
  // One subtraction decides both whether the set grew and what the new layer is.
  Federation added(value);
  added.subtract(current);
  if (added.is_empty()) return false;
  added.reduce();
  value.reduce();
  current = std::move(value);
  node.layers.push_back({++rank_, std::move(added)});
  return true;
}

bool Arena::initial_in_attractor() const {
  const GameNode& initial = nodes_.front();
  std::vector<std::int64_t> zero(dimension(), 0);
  return attractor(initial).contains(zero, 1);
}

void Arena::finish(GameResult& result) {
  result.kind = objective_.kind;
  result.updates = rank_;
  result.states = nodes_.size();
  const bool initial = initial_in_attractor();
  result.winning = objective_.kind == ObjectiveKind::reachability ? initial : !initial;
  for (std::uint32_t n = 0; n < nodes_.size(); ++n) {
    GameNode& node = nodes_[n];
    goal(n);  // both sets, if not computed yet; moved, not copied: the arena is done with them
    if (objective_.kind == ObjectiveKind::reachability) {
      node.terminal = std::move(goal_[n]);
    } else {
      node.terminal = lost_[n];
    }
    node.violating = std::move(lost_[n]);
    if (objective_.kind == ObjectiveKind::safety) {
      node.winning = Federation(node.zone);
      node.winning.subtract(node.losing);
      node.winning.reduce();
    }
  }
  for (const auto& node : nodes_)
    if (!forced_.count(node.discrete)) compute_forced(node.discrete);
  result.forced = std::move(forced_);
  result.arena = std::make_shared<const SolvedArena>(SolvedArena{std::move(nodes_)});
}

}  // namespace gotiga::solver::game
