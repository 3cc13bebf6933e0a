#pragma once
// Strategies read off a solved game, per discrete state: where to wait and
// where to take which transition. For the controller of a won reachability
// game the rules follow the order in which points became winning, so every
// move or wait makes progress towards the goal (no loops). A lost game gives
// the environment's counter-strategy in the same shape.

#include <optional>
#include <string>
#include <vector>

#include "gotiga/solver/game/game_solver.hpp"

namespace gotiga::solver::game {

struct StrategyRule {
  zones::Federation zone;                   // where the rule applies
  std::optional<std::uint32_t> transition;  // index in ZoneGraph::transitions(state); nullopt = wait
};

struct StateStrategy {
  DiscreteId discrete = 0;
  std::vector<StrategyRule> rules;  // disjoint zones; the wait rule (if any) first
};

struct Strategy {
  enum class Player { controller, environment };
  Player player = Player::controller;
  ObjectiveKind kind = ObjectiveKind::reachability;
  bool permissive = false;  // safety: every move that stays winning is allowed
  std::vector<StateStrategy> states;
};

// The controller's strategy if the game is won, else the environment's.
Strategy extract_strategy(ZoneGraph& graph, const GameResult& result);

// The strategy as it is printed: every rule's zone intersected with its
// state's invariant, rules (and states) left empty by that dropped (what the
// printers of report/strategy.hpp print). The zones
// a strategy is read from are the forward-explored ones, extrapolated, so they
// and the rules inside them may reach past an invariant (a location with
// c0 <= 3 waited "while 3 < c0"); no run ever gets there.
Strategy within_invariants(ZoneGraph& graph, const Strategy& strategy);

// "Main.L0->Main.L1 { x <= 1, tau, 1 }" (several edges joined by ", " for a synchronisation).
std::string transition_text(const ZoneGraph& graph, const Transition& transition);
// "(1<=Main.x && Main.x<2) || (Main.x<1)"; "true" for all valuations.
std::string federation_text(const ZoneGraph& graph, const zones::Federation& federation);

}  // namespace gotiga::solver::game
