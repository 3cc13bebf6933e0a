#include "gotiga/report/strategy.hpp"

#include <map>

#include "gotiga/models/text.hpp"

namespace gotiga::report {

using solver::DiscreteId;
using solver::Transition;
using solver::ZoneGraph;
using solver::game::federation_text;
using solver::game::Strategy;
using solver::game::transition_text;
using solver::game::within_invariants;

std::string state_text(const ZoneGraph& graph, DiscreteId discrete) {
  const auto& system = graph.system();
  const auto locations = graph.store().locations(discrete);
  std::string s = "(";
  for (std::size_t p = 0; p < locations.size(); ++p)
    s += " " + system.processes[p].name + "." +
         system.processes[p].locations[static_cast<std::size_t>(locations[p])].name;
  s += " )";
  const auto variables = graph.store().variables(discrete);
  if (!variables.empty()) {
    s += ' ';
    s += system.describe_state(std::vector<std::int32_t>(variables.begin(), variables.end()));
  }
  return s;
}

std::string strategy_text(ZoneGraph& graph, const Strategy& unrestricted) {
  const Strategy strategy = within_invariants(graph, unrestricted);
  std::string out;
  if (strategy.player == Strategy::Player::environment)
    out += "The controller cannot win. Counter-strategy of the environment:\n";
  else if (strategy.permissive)
    out += "Permissive strategy (every listed move keeps the game winning):\n";
  for (const auto& state : strategy.states) {
    out += "\nState: " + state_text(graph, state.discrete) + "\n";
    for (const auto& rule : state.rules) {
      const std::string zone = federation_text(graph, rule.zone);
      if (!rule.transition) {
        out += "While you are in " + (zone == "true" ? std::string("(true)") : zone) + ", wait.\n";
      } else {
        const Transition& t = graph.transitions(state.discrete)[*rule.transition];
        // A forced environment move in the controller's strategy: the
        // controller relies on it, the environment cannot avoid it.
        const bool forced = strategy.player == Strategy::Player::controller && !t.controllable;
        out += "When you are in " + (zone == "true" ? std::string("(true)") : zone) +
               (forced ? ",\n  the environment is forced to take transition " : ",\n  take transition ") +
               transition_text(graph, t) + "\n";
      }
    }
  }
  return out;
}

std::string strategy_json(ZoneGraph& graph, const Strategy& unrestricted) {
  const Strategy strategy = within_invariants(graph, unrestricted);
  std::string out = "{\"player\": \"";
  out += strategy.player == Strategy::Player::controller ? "controller" : "environment";
  out += "\", \"permissive\": ";
  out += strategy.permissive ? "true" : "false";
  out += ", \"states\": [";
  bool first_state = true;
  for (const auto& state : strategy.states) {
    out += first_state ? "\n  " : ",\n  ";
    first_state = false;
    out += "{\"state\": " + models::json_quoted(state_text(graph, state.discrete)) + ", \"rules\": [";
    bool first_rule = true;
    for (const auto& rule : state.rules) {
      out += first_rule ? "" : ", ";
      first_rule = false;
      out += "{\"zone\": " + models::json_quoted(federation_text(graph, rule.zone)) + ", \"action\": ";
      if (rule.transition)
        out +=
            "\"take\", \"transition\": " +
            models::json_quoted(transition_text(graph, graph.transitions(state.discrete)[*rule.transition])) +
            "}";
      else
        out += "\"wait\"}";
    }
    out += "]}";
  }
  out += "\n]}\n";
  return out;
}

std::string strategy_dot(ZoneGraph& graph, const Strategy& unrestricted) {
  const Strategy strategy = within_invariants(graph, unrestricted);
  std::string out = "digraph strategy {\n  node [shape=box, fontname=\"monospace\"];\n";
  out += std::string("  label=\"") +
         (strategy.player == Strategy::Player::controller ? "controller strategy"
                                                          : "environment counter-strategy") +
         (strategy.permissive ? " (permissive)" : "") + "\";\n";
  std::map<DiscreteId, bool> drawn;
  auto node = [&](DiscreteId d, const std::string& wait) {
    if (drawn[d] && wait.empty()) return;
    drawn[d] = true;
    std::string label = state_text(graph, d);
    if (!wait.empty()) label += "\nwait while " + wait;
    out += "  s" + std::to_string(d) + " [label=" + models::dot_quoted(label) + "];\n";
  };
  for (const auto& state : strategy.states) {
    std::string wait;
    for (const auto& rule : state.rules)
      if (!rule.transition) wait = federation_text(graph, rule.zone);
    node(state.discrete, wait);
  }
  for (const auto& state : strategy.states) {
    for (const auto& rule : state.rules) {
      if (!rule.transition) continue;
      const Transition& t = graph.transitions(state.discrete)[*rule.transition];
      node(t.target, "");
      out += "  s" + std::to_string(state.discrete) + " -> s" + std::to_string(t.target) + " [label=" +
             models::dot_quoted(federation_text(graph, rule.zone) + "\n" + transition_text(graph, t)) +
             (t.controllable ? "" : ", style=dashed") + "];\n";
    }
  }
  out += "}\n";
  return out;
}

}  // namespace gotiga::report
