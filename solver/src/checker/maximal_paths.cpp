// E[] p: is there a maximal path on which p always holds? UPPAAL's meaning: the
// path is infinite, or it ends in a state from which time can diverge with p
// holding forever, or in a state with no outgoing transition at all (no action
// after any delay, and no further delay). Searched depth-first in the zone
// graph restricted to p (each zone delay-closed within p). A successor equal
// to a state on the DFS stack closes a cycle: every point of a zone-graph
// successor has a predecessor in its source, so a cycle of equal (finitely
// many, extrapolated) zones yields an infinite run. A successor merely
// *included* in a state on the stack does not (its points need not come
// back to themselves; Extra_LU+ can make a door that must open by x == 4
// look like it loops forever), so it is explored as a state of its own. A
// successor included in a finished state adds nothing: that state's whole
// zone has no witness.
//
// Hence its own passed list rather than semantics/subsumption_store.hpp: a
// zone on the stack may be matched only by an equal zone and must stay
// stored while it is there even if a larger zone arrives, and only finished
// zones subsume by inclusion; the store matches every live zone by
// inclusion and drops the zones a new one includes.

#include <cstdint>

#include "checker/reachability.hpp"

namespace gotiga::solver::detail {

using zones::DBM;
using zones::Federation;

struct MaximalPathSearch::Impl {
  struct Node {
    DiscreteId discrete;
    bool on_stack;
    std::uint32_t transition;
    DBM zone;
  };
  struct Frame {
    std::uint32_t node;
    std::vector<std::pair<std::uint32_t, DBM>> successors;  // (transition, restricted zone)
    std::size_t next = 0;
  };

  ZoneGraph& graph;
  const models::language::Constraint& predicate;
  bool negate;
  SearchMonitor& monitor;
  std::vector<Node> nodes;
  std::vector<std::vector<std::uint32_t>> passed;
  std::size_t explored = 0;

  Impl(ZoneGraph& g, const models::language::Constraint& p, bool n, SearchMonitor& m)
      : graph(g), predicate(p), negate(n), monitor(m) {}

  Federation allowed(DiscreteId d) {
    Federation p = graph.evaluate(predicate, d, negate);
    p.intersect(graph.invariant(d));
    return p;
  }

  // Delay closure of `entry` inside the predicate's points (a union of zones):
  // chained through adjacent zones until nothing is added.
  std::vector<DBM> close(DiscreteId d, const Federation& entry) {
    const Federation p = allowed(d);
    Federation reach = entry;
    reach.intersect(p);
    if (!reach.is_empty() && graph.delay_allowed(d)) {
      while (true) {
        Federation next = reach;
        for (const DBM& part : p) {
          Federation f = reach;
          f.intersect(part);
          if (f.is_empty()) continue;
          f.up();
          f.intersect(part);
          next.add(std::move(f));
        }
        if (next.is_subset_of(reach)) break;
        reach = std::move(next);
      }
    }
    std::vector<DBM> out;
    for (const DBM& z : reach) graph.extrapolate(d, z, out);
    return out;
  }

  // Why a restricted state ends a maximal path, or none.
  PathEnding terminal(DiscreteId d, const DBM& zone) {
    Federation real(zone);
    real.intersect(allowed(d));
    if (real.is_empty()) return PathEnding::none;
    const bool delay = graph.delay_allowed(d);
    if (delay) {
      for (const DBM& z : real) {
        bool unbounded = true;
        for (std::uint32_t k = 1; k < z.dimension() && unbounded; ++k) unbounded = z.at(k, 0).is_infinite();
        if (unbounded) return PathEnding::time_divergence;
      }
    }
    Federation dead(graph.dimension());
    for (const DBM& z : real) dead.add(graph.deadlocked(d, z));
    if (dead.is_empty()) return PathEnding::none;
    if (!delay) return PathEnding::deadlock;
    // Deadlocked points that cannot delay any further: at a weak upper bound of the invariant.
    const DBM& inv = graph.invariant(d);
    for (std::uint32_t k = 1; k < inv.dimension(); ++k) {
      const zones::Bound b = inv.at(k, 0);
      if (b.is_infinite() || b.is_strict()) continue;
      Federation at = dead;
      at.constrain(0, k, zones::Bound::weak(-b.constant()));
      if (!at.is_empty()) return PathEnding::invariant_deadlock;
    }
    return PathEnding::none;
  }

  // Restricted successors of a restricted state.
  std::vector<std::pair<std::uint32_t, DBM>> successors(DiscreteId d, const DBM& zone) {
    std::vector<std::pair<std::uint32_t, DBM>> out;
    Federation real(zone);
    real.intersect(allowed(d));
    const auto& ts = graph.transitions(d);
    for (std::uint32_t k = 0; k < ts.size(); ++k) {
      Federation entry(graph.dimension());
      for (const DBM& z : real) entry.add(graph.post(ts[k], z, false));
      if (entry.is_empty()) continue;
      for (DBM& z : close(ts[k].target, entry)) out.emplace_back(k, std::move(z));
    }
    return out;
  }
};

MaximalPathSearch::MaximalPathSearch(ZoneGraph& graph, const models::language::Constraint& predicate,
                                     bool negate, const CheckOptions&, SearchMonitor& monitor)
    : impl_(new Impl(graph, predicate, negate, monitor)) {}

MaximalPathSearch::~MaximalPathSearch() {
  delete impl_;
}

CheckStatistics MaximalPathSearch::statistics() const {
  CheckStatistics s;
  s.explored = impl_->explored;
  s.stored = impl_->nodes.size();
  for (const auto& zones_of_state : impl_->passed) s.discrete_states += zones_of_state.empty() ? 0 : 1;
  return s;
}

bool MaximalPathSearch::search(DiscreteId start, const Federation& entry) {
  Impl& m = *impl_;
  path_.clear();
  loop_start_ = -1;
  ending_ = PathEnding::none;
  const std::size_t zone_bytes = sizeof(Impl::Node) + 4u * m.graph.dimension() * m.graph.dimension();
  std::vector<Impl::Frame> stack;

  auto witness = [&](std::int64_t loop) {
    for (const auto& f : stack) {
      const auto& n = m.nodes[f.node];
      path_.push_back({n.discrete, n.zone, n.transition});
    }
    loop_start_ = loop;
  };
  // Returns 1 if a witness was found, 0 if a new node was pushed, -1 if covered.
  auto visit = [&](DiscreteId d, DBM zone, std::uint32_t transition) -> int {
    if (d >= m.passed.size()) m.passed.resize(m.graph.store().size());
    for (std::uint32_t k : m.passed[d]) {
      if (!m.nodes[k].on_stack || !(zone == m.nodes[k].zone)) continue;
      for (std::size_t s = 0; s < stack.size(); ++s)
        if (stack[s].node == k) {
          witness(static_cast<std::int64_t>(s));
          path_.push_back({d, std::move(zone), transition});
          ending_ = PathEnding::loop;
          return 1;
        }
    }
    for (std::uint32_t k : m.passed[d])
      if (!m.nodes[k].on_stack && zone.is_subset_of(m.nodes[k].zone)) return -1;
    const auto index = static_cast<std::uint32_t>(m.nodes.size());
    m.nodes.push_back({d, true, transition, zone});
    m.passed[d].push_back(index);
    ++m.explored;
    m.monitor.tick(m.explored, stack.size(), m.nodes.size(),
                   m.nodes.size() * zone_bytes + m.graph.memory_bytes());
    stack.push_back({index, {}, 0});
    const PathEnding why = m.terminal(d, zone);
    if (why != PathEnding::none) {
      witness(-1);
      ending_ = why;
      return 1;
    }
    stack.back().successors = m.successors(d, zone);
    return 0;
  };

  for (DBM& z : m.close(start, entry)) {
    if (visit(start, std::move(z), 0) == 1) return true;
    while (!stack.empty()) {
      auto& top = stack.back();
      if (top.next == top.successors.size()) {
        m.nodes[top.node].on_stack = false;
        stack.pop_back();
        continue;
      }
      auto& [transition, zone] = top.successors[top.next++];
      const DiscreteId target = m.graph.transitions(m.nodes[top.node].discrete)[transition].target;
      DBM moved = std::move(zone);
      if (visit(target, std::move(moved), transition) == 1) return true;
    }
  }
  return false;
}

}  // namespace gotiga::solver::detail
