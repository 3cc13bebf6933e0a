#include "gotiga/solver/game/game_solver.hpp"

#include "game/arena.hpp"
#include "game/game_node.hpp"

namespace gotiga::solver::game {

GameResult solve_on_the_fly(ZoneGraph& graph, const Objective& objective, const SolverOptions& options);
GameResult solve_backward(ZoneGraph& graph, const Objective& objective, const SolverOptions& options);

GameResult solve(ZoneGraph& graph, const Objective& objective, const SolverOptions& options) {
  GameResult undecided;
  undecided.kind = objective.kind;
  try {
    return options.algorithm == Algorithm::on_the_fly ? solve_on_the_fly(graph, objective, options)
                                                      : solve_backward(graph, objective, options);
  } catch (const StoredStatesExceeded& e) {
    undecided.limit = SearchLimit{models::LimitKind::stored_states, e.message};
    undecided.states = e.states;
  } catch (const models::ResourceLimit& e) {  // the graph's expansion limit
    undecided.limit = SearchLimit{e.kind(), e.what()};
  }
  return undecided;
}

const std::vector<GameNode>& nodes_of(const GameResult& result) {
  static const std::vector<GameNode> none;
  return result.arena ? result.arena->nodes : none;
}

ExploredState explored_state(const GameResult& result, std::uint32_t n) {
  const GameNode& node = nodes_of(result).at(n);
  std::optional<std::uint32_t> cover;
  if (node.covered_by != GameNode::not_covered) cover = node.covered_by;
  return {node.discrete, node.zone, node.winning, cover};
}

}  // namespace gotiga::solver::game
