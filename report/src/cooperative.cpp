#include "gotiga/report/cooperative.hpp"

#include <map>

#include "gotiga/models/text.hpp"
#include "gotiga/report/strategy.hpp"

namespace gotiga::report {

using solver::DiscreteId;
using solver::ZoneGraph;
using solver::game::CooperativeRule;
using solver::game::federation_text;
using solver::game::SolvedCooperative;
using solver::game::transition_text;
using zones::Federation;

namespace {

// Printed zones stop at the state's invariant (as every strategy printer's).
Federation inside(ZoneGraph& graph, DiscreteId discrete, Federation zone) {
  zone.intersect(graph.invariant(discrete));
  zone.reduce();
  return zone;
}

std::string zone_text(ZoneGraph& graph, const Federation& zone) {
  const std::string text = federation_text(graph, zone);
  return text == "true" ? "(true)" : text;
}

// The cooperative rules of a state, by discrete id.
std::map<DiscreteId, const std::vector<CooperativeRule>*> rules_by_state(const SolvedCooperative& solved) {
  std::map<DiscreteId, const std::vector<CooperativeRule>*> rules;
  for (const auto& state : solved.cooperative_strategy) rules[state.discrete] = &state.rules;
  return rules;
}

}  // namespace

std::string cooperative_verdict_text(const SolvedCooperative& solved) {
  if (solved.guaranteed) return "Winning is guaranteed: the controller wins alone from the initial state.\n";
  if (solved.possible)
    return "Winning is only possible: from the initial state the controller needs the environment's help.\n";
  return "";
}

std::string cooperative_verdict_json(const SolvedCooperative& solved) {
  return std::string("\"guaranteed\": ") + (solved.guaranteed ? "true" : "false") +
         ", \"possible\": " + (solved.possible ? "true" : "false");
}

std::string cooperative_strategy_text(SolvedCooperative& solved) {
  ZoneGraph& graph = *solved.graph;
  std::string out;
  out +=
      "Cooperative strategy (guaranteed: the controller wins alone; possible: the environment must help):\n";
  const auto rules = rules_by_state(solved);
  for (const auto& state : solved.states_by_discrete) {
    const Federation guaranteed = inside(graph, state.discrete, state.guaranteed);
    const Federation possible = inside(graph, state.discrete, state.possible);
    if (guaranteed.is_empty() && possible.is_empty()) continue;
    out += "\nState: " + state_text(graph, state.discrete) + "\n";
    if (!guaranteed.is_empty()) out += "Winning is guaranteed in " + zone_text(graph, guaranteed) + ".\n";
    if (!possible.is_empty()) out += "Winning is possible in " + zone_text(graph, possible) + ".\n";
    const auto it = rules.find(state.discrete);
    if (it == rules.end()) continue;
    for (const auto& rule : *it->second) {
      const Federation zone = inside(graph, state.discrete, rule.zone);
      if (zone.is_empty()) continue;
      if (!rule.transition) {
        out += "While you are in " + zone_text(graph, zone) + ", wait.\n";
        continue;
      }
      const auto& t = graph.transitions(state.discrete)[*rule.transition];
      out += "When you are in " + zone_text(graph, zone) +
             (rule.controllable ? ",\n  take transition " : ",\n  hope the environment takes transition ") +
             transition_text(graph, t) + "\n";
    }
  }
  out += "\nThe controller's strategy on the guaranteed points:\n" +
         strategy_text(graph, solved.guaranteed_strategy);
  return out;
}

std::string cooperative_strategy_json(SolvedCooperative& solved) {
  ZoneGraph& graph = *solved.graph;
  const auto rules = rules_by_state(solved);
  std::string out = "{\"states\": [";
  bool first_state = true;
  for (const auto& state : solved.states_by_discrete) {
    const Federation guaranteed = inside(graph, state.discrete, state.guaranteed);
    const Federation possible = inside(graph, state.discrete, state.possible);
    if (guaranteed.is_empty() && possible.is_empty()) continue;
    out += first_state ? "\n  " : ",\n  ";
    first_state = false;
    out += "{\"state\": " + models::json_quoted(state_text(graph, state.discrete)) +
           ", \"guaranteed\": " + models::json_quoted(federation_text(graph, guaranteed)) +
           ", \"possible\": " + models::json_quoted(federation_text(graph, possible)) + ", \"rules\": [";
    bool first_rule = true;
    const auto it = rules.find(state.discrete);
    if (it != rules.end()) {
      for (const auto& rule : *it->second) {
        const Federation zone = inside(graph, state.discrete, rule.zone);
        if (zone.is_empty()) continue;
        out += first_rule ? "" : ", ";
        first_rule = false;
        out += "{\"zone\": " + models::json_quoted(federation_text(graph, zone)) + ", \"action\": ";
        if (!rule.transition) {
          out += "\"wait\"}";
          continue;
        }
        const auto& t = graph.transitions(state.discrete)[*rule.transition];
        out += models::json_quoted(transition_text(graph, t)) +
               ", \"player\": " + (rule.controllable ? "\"controller\"" : "\"environment\"") + "}";
      }
    }
    out += "]}";
  }
  out += "],\n   \"controller\": " + strategy_json(graph, solved.guaranteed_strategy) + "}";
  return out;
}

}  // namespace gotiga::report
