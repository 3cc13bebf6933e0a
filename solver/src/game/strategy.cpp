#include "gotiga/solver/game/strategy.hpp"

#include <algorithm>
#include <map>

#include "game/game_node.hpp"
#include "gotiga/models/text.hpp"

namespace gotiga::solver::game {

using zones::DBM;
using zones::Federation;
namespace lang = models::language;

namespace {

struct RankedLayer {
  std::uint64_t rank;
  std::uint32_t node;
  const Federation* points;
};

// The attractor of `node` restricted to ranks below `rank`.
Federation attractor_below(const GameNode& node, std::uint64_t rank, std::uint32_t dimension) {
  Federation result(dimension);
  for (const auto& layer : node.layers)
    if (layer.rank < rank) result.add(layer.points);
  return result;
}

void add_rule(StateStrategy& state, std::optional<std::uint32_t> transition, Federation zone) {
  if (zone.is_empty()) return;
  for (auto& rule : state.rules) {
    if (rule.transition == transition) {
      rule.zone.add(std::move(zone));
      return;
    }
  }
  state.rules.push_back({std::move(zone), transition});
}

void tidy(StateStrategy& state) {
  for (auto& rule : state.rules) rule.zone.reduce();
  std::stable_sort(state.rules.begin(), state.rules.end(), [](const StrategyRule& a, const StrategyRule& b) {
    return !a.transition.has_value() && b.transition.has_value();
  });
}

// Layered extraction: a point takes the rule of the lowest-ranked layer that
// contains it (over all nodes of its discrete state), and that rule moves to
// a strictly lower rank, or waits until such a move or a lower layer is reached.
// `mover(t)` says which transitions the player may take; `target_set(node)`
// is what a move must reach (the lower layers of the target).
template <typename MayTake>
StateStrategy layered_state(ZoneGraph& graph, const GameResult& result, DiscreteId discrete,
                            std::vector<RankedLayer>& layers, const Federation& done, bool prefer_wait,
                            MayTake may_take) {
  const std::vector<GameNode>& nodes = nodes_of(result);
  StateStrategy state;
  state.discrete = discrete;
  std::sort(layers.begin(), layers.end(),
            [](const RankedLayer& a, const RankedLayer& b) { return a.rank < b.rank; });
  Federation covered(done);
  const auto dimension = graph.dimension();
  for (const auto& layer : layers) {
    Federation remaining(*layer.points);
    remaining.subtract(covered);
    if (remaining.is_empty()) continue;
    covered.add(remaining);
    const GameNode& node = nodes[layer.node];
    if (prefer_wait) {
      // Waiting is preferred (as verifytga prints it) where the delay reaches a
      // lower layer of this node while no environment move leads outside the
      // attractor as it was when this layer was added.
      Federation own_lower = attractor_below(node, layer.rank, dimension);
      if (!own_lower.is_empty()) {
        Federation bad(node.violating);
        for (const auto& e : node.edges) {
          const Transition& t = graph.transitions(discrete)[e.transition];
          if (t.controllable) continue;
          Federation outside(nodes[e.target].zone);
          outside.subtract(attractor_below(nodes[e.target], layer.rank, dimension));
          if (!outside.is_empty()) bad.add(graph.predecessor(t, outside));
        }
        Federation wait = graph.delay_allowed(discrete) ? zones::predecessor_safe_delay(own_lower, bad)
                                                        : Federation(dimension);
        wait.intersect(remaining);
        wait.subtract(own_lower);
        if (!wait.is_empty()) {
          remaining.subtract(wait);
          add_rule(state, std::nullopt, std::move(wait));
        }
      }
    }
    for (const auto& e : node.edges) {
      if (remaining.is_empty()) break;
      const Transition& t = graph.transitions(discrete)[e.transition];
      Federation region = may_take(node, e, t);
      if (region.is_empty()) continue;
      Federation lower = attractor_below(nodes[e.target], layer.rank, dimension);
      if (lower.is_empty()) continue;
      Federation act = graph.predecessor(t, lower);
      act.intersect(region);
      act.intersect(remaining);
      if (act.is_empty()) continue;
      remaining.subtract(act);
      add_rule(state, e.transition, std::move(act));
    }
    add_rule(state, std::nullopt, std::move(remaining));
  }
  tidy(state);
  return state;
}

}  // namespace

Strategy extract_strategy(ZoneGraph& graph, const GameResult& result) {
  const std::vector<GameNode>& nodes = nodes_of(result);
  Strategy strategy;
  strategy.kind = result.kind;
  const bool controller = result.winning;
  strategy.player = controller ? Strategy::Player::controller : Strategy::Player::environment;
  const auto dimension = graph.dimension();

  // Group nodes by discrete state, in order of first appearance.
  std::map<DiscreteId, std::vector<std::uint32_t>> by_state;
  std::vector<DiscreteId> order;
  for (std::uint32_t n = 0; n < nodes.size(); ++n) {
    auto [it, inserted] = by_state.try_emplace(nodes[n].discrete);
    if (inserted) order.push_back(nodes[n].discrete);
    it->second.push_back(n);
  }

  const bool layered = (result.kind == ObjectiveKind::reachability) == controller;
  for (DiscreteId discrete : order) {
    const auto& members = by_state[discrete];
    if (layered) {
      // Controller reaching the goal, or environment forcing a bad state: follow the ranks.
      std::vector<RankedLayer> layers;
      for (std::uint32_t n : members)
        for (const auto& layer : nodes[n].layers) layers.push_back({layer.rank, n, &layer.points});
      if (layers.empty()) continue;
      auto may_take = [&](const GameNode& node, const GameNode::Edge& e, const Transition& t) {
        if (controller == t.controllable) return Federation(node.zone);
        if (controller) {  // forced environment transitions act as the controller's
          auto it = result.forced.find(node.discrete);
          if (it != result.forced.end()) return it->second[e.transition];
        }
        return Federation(dimension);
      };
      // Points where the objective is already decided (goal, or bad for the
      // environment) need no rule.
      Federation done(dimension);
      for (std::uint32_t n : members) done.add(nodes[n].terminal);
      StateStrategy s = layered_state(graph, result, discrete, layers, done, controller, may_take);
      if (!s.rules.empty()) strategy.states.push_back(std::move(s));
    } else {
      // Staying: the controller keeps a safety game inside the winning set
      // (permissive), or the environment keeps a reachability game outside it.
      StateStrategy s;
      s.discrete = discrete;
      Federation region(dimension);
      for (std::uint32_t n : members)
        region.add(controller ? nodes[n].winning : Federation(nodes[n].zone) - nodes[n].winning);
      if (region.is_empty()) continue;
      for (std::uint32_t n : members) {
        const GameNode& node = nodes[n];
        for (const auto& e : node.edges) {
          const Transition& t = graph.transitions(discrete)[e.transition];
          if (t.controllable != controller) continue;
          const GameNode& target = nodes[e.target];
          Federation stay = controller ? target.winning : Federation(target.zone) - target.winning;
          if (stay.is_empty()) continue;
          Federation act = graph.predecessor(t, stay);
          act.intersect(region);
          if (act.is_empty()) continue;
          add_rule(s, e.transition, std::move(act));
        }
      }
      // "While you are in (region), wait": waiting is safe as long as the
      // state stays in the region; the moves above are allowed where listed.
      add_rule(s, std::nullopt, std::move(region));
      strategy.permissive = controller;
      tidy(s);
      strategy.states.push_back(std::move(s));
    }
  }
  return strategy;
}

Strategy within_invariants(ZoneGraph& graph, const Strategy& strategy) {
  Strategy out = strategy;
  out.states.clear();
  for (const auto& state : strategy.states) {
    const DBM& invariant = graph.invariant(state.discrete);
    StateStrategy restricted;
    restricted.discrete = state.discrete;
    for (const auto& rule : state.rules) {
      Federation zone = rule.zone;
      zone.intersect(invariant);
      if (zone.is_empty()) continue;
      zone.reduce();
      restricted.rules.push_back({std::move(zone), rule.transition});
    }
    if (!restricted.rules.empty()) out.states.push_back(std::move(restricted));
  }
  return out;
}

std::string federation_text(const ZoneGraph& graph, const Federation& federation) {
  if (federation.is_empty()) return "false";
  std::string text;
  for (const DBM& zone : federation) {
    std::string z = graph.describe_zone(zone);
    if (z.empty()) return "true";
    if (!text.empty()) text += " || ";
    text += "(" + z + ")";
  }
  return text;
}

std::string transition_text(const ZoneGraph& graph, const Transition& transition) {
  const auto& system = graph.system();
  std::string s;
  for (std::size_t k = 0; k < transition.edges.size(); ++k) {
    const auto& instance = transition.edges[k];
    const auto& process = system.processes[static_cast<std::size_t>(instance.process)];
    const auto& edge = process.edges[static_cast<std::size_t>(instance.edge)];
    if (k) s += ", ";
    s += process.name + "." + process.locations[static_cast<std::size_t>(edge.source)].name + "->" +
         process.name + "." + process.locations[static_cast<std::size_t>(edge.target)].name;
    std::string guard, sync, update;
    if (edge.document) {
      guard = models::one_line(models::trimmed(edge.document->guard.text));
      sync = models::one_line(models::trimmed(edge.document->synchronisation.text));
      update = models::one_line(models::trimmed(edge.document->assignment.text));
    }
    s += " { " + (guard.empty() ? std::string("1") : guard) + ", " +
         (sync.empty() ? std::string("tau") : sync) + ", " + (update.empty() ? std::string("1") : update) +
         " }";
  }
  return s;
}

}  // namespace gotiga::solver::game
