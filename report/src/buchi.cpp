#include "gotiga/report/buchi.hpp"

#include "gotiga/models/text.hpp"
#include "gotiga/report/strategy.hpp"

namespace gotiga::report {

using solver::game::federation_text;
using solver::game::SolvedBuchi;
using zones::Federation;

namespace {

const char* divergence_text =
    "time must diverge: q is counted only when a time unit passes before the next visit (observer clock "
    "gotiga_tick)";

}  // namespace

std::string buchi_verdict_text(const SolvedBuchi&) {
  return std::string("(Büchi objective; ") + divergence_text + ".)\n";
}

std::string buchi_verdict_json(const SolvedBuchi& solved) {
  return std::string("\"divergence\": ") + models::json_quoted(divergence_text) +
         ", \"fixpoint_rounds\": " + std::to_string(solved.rounds);
}

std::string buchi_winning_text(SolvedBuchi& solved) {
  solver::ZoneGraph& graph = *solved.graph;
  std::string out =
      "Winning states (a winning strategy keeps the game inside them, visiting q again and again):\n";
  for (const auto& state : solved.states_by_discrete) {
    Federation zone = state.winning & Federation(graph.invariant(state.discrete));
    if (zone.is_empty()) continue;
    out += "\nState: " + state_text(graph, state.discrete) + "\nWinning in " + federation_text(graph, zone) +
           ".\n";
  }
  return out;
}

std::string buchi_winning_json(SolvedBuchi& solved) {
  solver::ZoneGraph& graph = *solved.graph;
  std::string out = "{\"winning\": [";
  bool first = true;
  for (const auto& state : solved.states_by_discrete) {
    Federation zone = state.winning & Federation(graph.invariant(state.discrete));
    if (zone.is_empty()) continue;
    out += first ? "\n  " : ",\n  ";
    first = false;
    out += "{\"state\": " + models::json_quoted(state_text(graph, state.discrete)) +
           ", \"zone\": " + models::json_quoted(federation_text(graph, zone)) + "}";
  }
  out += "]}";
  return out;
}

}  // namespace gotiga::report
