#pragma once
// Strategies as they are printed. Each printer prints
// solver::game::within_invariants(graph, strategy).

#include <string>

#include "gotiga/solver/game/strategy.hpp"

namespace gotiga::report {

// "State: ( Main.L0 )\nWhile you are in (Main.x<1), wait.\nWhen you are in (Main.x==1),\n  take
// transition Main.L0->Main.L1 { x <= 1, tau, 1 }\n" as verifytga prints it.
std::string strategy_text(solver::ZoneGraph& graph, const solver::game::Strategy& strategy);
std::string strategy_json(solver::ZoneGraph& graph, const solver::game::Strategy& strategy);
// Graphviz: one node per discrete state (labelled with where to wait), one
// edge per rule "take transition" (labelled with its zone and transition).
std::string strategy_dot(solver::ZoneGraph& graph, const solver::game::Strategy& strategy);
// "( Main.L0 ) n=1": a discrete state as the strategy printers name it.
std::string state_text(const solver::ZoneGraph& graph, solver::DiscreteId discrete);

}  // namespace gotiga::report
