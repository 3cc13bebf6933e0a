// E<> p and A[] p: forward exploration of the zone graph with a passed list
// under zone inclusion (covering reachability), BFS or DFS.

#include "checker/reachability.hpp"

#include <deque>

#include "semantics/subsumption_store.hpp"

namespace gotiga::solver::detail {

using zones::DBM;
using zones::Federation;

namespace {

constexpr std::uint32_t no_node = UINT32_MAX;

struct Node {
  DiscreteId discrete;
  std::uint32_t parent;
  std::uint32_t transition;
  std::uint32_t next_live = no_node;  // the passed list's link (SubsumptionStore)
  bool covered = false;               // replaced in the passed list by a larger zone
  bool expanded = false;              // its successors were computed (it may be a parent)
  std::uint32_t unstored = 0;         // not in the passed list: committed states in a row up to it
  // Unstored: the nearest stored ancestor. Stored: how many unstored
  // descendants it has (bounded, below).
  std::uint32_t anchor = no_node;
  DBM zone;  // released once covered, unless a trace may need it
};

struct PassedNodes {
  std::deque<Node>* nodes;
  const DBM& zone(std::uint32_t k) const { return (*nodes)[k].zone; }
  std::uint32_t& next(std::uint32_t k) { return (*nodes)[k].next_live; }
};

constexpr std::uint32_t no_parent = no_node;

// A committed chain longer than this stores one of its states, so that a
// zero-time cycle of committed states ends in the passed list; and a stored
// state has at most this many unstored descendants, so that branching
// committed states (interleavings, several zero-time edges), whose paths
// would otherwise multiply, are stored once the budget is spent.
constexpr std::uint32_t max_unstored_committed = 64;

}  // namespace

GoalFunction predicate_goal(ZoneGraph& graph, const models::language::Constraint& predicate, bool negate) {
  if (!predicate.has_clocks && !predicate.has_deadlock) {
    return [&graph, &predicate, negate](DiscreteId d, const DBM& zone) {
      if (!graph.holds_discretely(predicate, d, negate)) return Federation(graph.dimension());
      Federation f(zone);
      f.intersect(graph.invariant(d));
      return f;
    };
  }
  return [&graph, &predicate, negate](DiscreteId d, const DBM& zone) {
    Federation f = graph.evaluate(predicate, d, negate, &zone);
    f.intersect(zone);
    f.intersect(graph.invariant(d));
    return f;
  };
}

ReachabilityResult find_reachable(ZoneGraph& graph, const GoalFunction& goal_in, const CheckOptions& options,
                                  SearchMonitor& monitor) {
  ReachabilityResult result;
  std::deque<Node> nodes;  // grows without copying (a vector would briefly hold twice the nodes)
  SubsumptionStore<PassedNodes> passed(PassedNodes{&nodes}, true);
  std::deque<std::uint32_t> waiting;
  const std::size_t matrix_bytes = 4u * graph.dimension() * graph.dimension();
  std::size_t kept_covered = 0;    // covered zones whose matrix a trace may still need
  std::size_t unstored_zones = 0;  // matrices of states kept out of the passed list

  auto finish = [&](std::uint32_t index, Federation goal) {
    result.found = true;
    std::vector<std::uint32_t> chain;
    for (std::uint32_t k = index; k != no_parent; k = nodes[k].parent) chain.push_back(k);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it)
      result.path.push_back({nodes[*it].discrete, nodes[*it].zone, nodes[*it].transition});
    result.goal = std::move(goal);
  };
  // Inserts unless covered; returns the node index or no_parent.
  auto insert = [&](DiscreteId d, DBM zone, std::uint32_t parent, std::uint32_t transition) -> std::uint32_t {
    const auto index = static_cast<std::uint32_t>(nodes.size());
    if (!options.store_committed && parent != no_parent &&
        nodes[parent].unstored + 1 < max_unstored_committed && graph.committed(d)) {
      const std::uint32_t anchor = nodes[parent].unstored > 0 ? nodes[parent].anchor : parent;
      if (nodes[anchor].anchor < max_unstored_committed) {
        ++nodes[anchor].anchor;
        nodes.push_back({d, parent, transition, no_node, false, false, nodes[parent].unstored + 1, anchor,
                         std::move(zone)});
        ++unstored_zones;
        return index;
      }
    }
    if (passed.insert(d, zone, index) != passed.none) return no_parent;
    for (const std::uint32_t k : passed.covered()) {
      Node& old = nodes[k];
      old.covered = true;
      // Only a trace reads a parent's zone again; a node never expanded is no parent.
      if (!old.expanded || !options.want_trace) {
        DBM released(std::move(old.zone));
      } else {
        ++kept_covered;
      }
    }
    nodes.push_back({d, parent, transition, no_node, false, false, 0, 0, std::move(zone)});
    return index;
  };

  // Every node stays (a trace walks the parents), its matrix only while live or kept.
  auto store_bytes = [&] {
    return nodes.size() * sizeof(Node) + (passed.live() + kept_covered + unstored_zones) * matrix_bytes +
           passed.memory_bytes() + graph.memory_bytes();
  };

  SymbolicState init = graph.initial();
  if (init.zone.is_empty())
    return result;  // the initial valuation violates the invariant: nothing is reachable
  {
    Federation g = goal_in(init.discrete, init.zone);
    const auto index = insert(init.discrete, std::move(init.zone), no_parent, 0);
    if (!g.is_empty()) {
      finish(index, std::move(g));
      result.statistics.stored = passed.live();
      result.statistics.discrete_states = passed.discrete_states();
      return result;
    }
    waiting.push_back(index);
  }
  std::vector<Successor> successors;
  std::size_t explored = 0;
  while (!waiting.empty()) {
    std::uint32_t index;
    if (options.order == SearchOrder::breadth_first) {
      index = waiting.front();
      waiting.pop_front();
    } else {
      index = waiting.back();
      waiting.pop_back();
    }
    if (nodes[index].covered) continue;
    nodes[index].expanded = true;
    ++explored;
    monitor.tick(explored, waiting.size(), passed.live(), store_bytes());
    const DiscreteId d = nodes[index].discrete;
    // A stored zone stays for the passed list (a successor may cover and
    // release it meanwhile, hence the copy); an unstored one is needed again
    // only by a trace.
    const bool drop_zone = nodes[index].unstored > 0 && !options.want_trace;
    const DBM zone = drop_zone ? std::move(nodes[index].zone) : nodes[index].zone;
    if (drop_zone) --unstored_zones;
    graph.successors(d, zone, successors);
    for (auto& s : successors) {
      const DiscreteId target_state = s.target;
      const auto child = insert(target_state, std::move(s.zone), index, s.transition);
      if (child == no_parent) continue;
      Federation g = goal_in(target_state, nodes[child].zone);
      if (!g.is_empty()) {
        finish(child, std::move(g));
        result.statistics = {explored, passed.live(), passed.discrete_states(), store_bytes(), 0};
        return result;
      }
      waiting.push_back(child);
    }
  }
  result.statistics = {explored, passed.live(), passed.discrete_states(), store_bytes(), 0};
  return result;
}

}  // namespace gotiga::solver::detail
