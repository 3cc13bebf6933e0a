#pragma once
// Cooperative games, UPPAAL-TIGA's `E<> control: A<> q` and
// `E<> control: A[ p U q ]` (docs/semantics.md, "Cooperative queries"): the
// environment helps, so a state is winning if SOME run from it reaches q
// (through p). Every state of that set is then either winning for the
// controller alone (guaranteed: the plain `control:` game wins there) or
// winning only if the environment cooperates (possible).

#include <optional>
#include <vector>

#include "gotiga/models/language/checked_system.hpp"
#include "gotiga/solver/game/solve_query.hpp"
#include "gotiga/solver/game/strategy.hpp"

namespace gotiga::solver::game {

// Where the goal is reachable from a discrete state, split by who can ensure it.
struct CooperativeState {
  DiscreteId discrete = 0;
  zones::Federation guaranteed;  // the controller wins alone
  zones::Federation possible;    // reachable with the environment's help, not guaranteed
};

// A cooperative rule: in `zone`, wait (nullopt) or take / hope for
// `transition`; `controllable` false means the environment must choose it.
struct CooperativeRule {
  zones::Federation zone;
  std::optional<std::uint32_t> transition;
  bool controllable = true;
};

struct CooperativeStrategyState {
  DiscreteId discrete = 0;
  std::vector<CooperativeRule> rules;  // disjoint zones inside the possible points
};

struct SolvedCooperative {
  std::unique_ptr<ZoneGraph> graph;
  Objective objective;      // the objective of the underlying control: game
  bool possible = false;    // the initial state can reach the goal with the environment's help
  bool guaranteed = false;  // the controller wins alone from the initial state
  std::size_t states = 0;   // symbolic states explored
  std::vector<CooperativeState> states_by_discrete;  // in order of first exploration
  // The controller's own strategy on the guaranteed points (layered, as for
  // a won reachability game) and the cooperative moves on the others: every
  // rule leads to a point that is closer to the goal.
  Strategy guaranteed_strategy;
  std::vector<CooperativeStrategyState> cooperative_strategy;
  double seconds = 0;
  // Set when a limit stopped the exploration: nothing else is then filled in.
  std::optional<SearchLimit> limit;
};

// Solves a cooperative query (lang::is_cooperative_query). Explores the whole
// zone graph (no early stop: every state's answer is reported). Throws as
// solve_query does.
SolvedCooperative solve_cooperative(const models::language::CheckedSystem& system,
                                    const models::language::CheckedQuery& query,
                                    const QueryOptions& options = {});

}  // namespace gotiga::solver::game
