#include "gotiga/synthesis/strategy_reach.hpp"

#include <deque>
#include <unordered_map>
#include <unordered_set>

namespace gotiga::synthesis {

namespace game = solver::game;

game::Strategy reachable_states_only(solver::ZoneGraph& graph, const game::Strategy& strategy,
                                     std::size_t& omitted) {
  std::unordered_map<solver::DiscreteId, const game::StateStrategy*> rules;
  for (const auto& s : strategy.states) rules[s.discrete] = &s;
  const bool controller = strategy.player == game::Strategy::Player::controller;
  std::unordered_set<solver::DiscreteId> reached;
  std::deque<solver::DiscreteId> queue;
  auto reach = [&](solver::DiscreteId d) {
    if (reached.insert(d).second) queue.push_back(d);
  };
  reach(graph.initial_discrete());
  while (!queue.empty()) {
    const solver::DiscreteId d = queue.front();
    queue.pop_front();
    const auto it = rules.find(d);
    if (it == rules.end()) continue;  // outside the strategy: no play following it goes on from here
    zones::Federation region(graph.dimension());
    for (const auto& r : it->second->rules) region |= r.zone;
    const auto& transitions = graph.transitions(d);
    for (const auto& r : it->second->rules)
      if (r.transition) reach(transitions[*r.transition].target);
    // The other player may move wherever its move is enabled in the region.
    for (const auto& t : transitions)
      if (t.controllable != controller && graph.enabled(t).intersects(region)) reach(t.target);
  }
  game::Strategy out = strategy;
  out.states.clear();
  omitted = 0;
  for (const auto& s : strategy.states) {
    if (reached.count(s.discrete))
      out.states.push_back(s);
    else
      ++omitted;
  }
  return out;
}

}  // namespace gotiga::synthesis
