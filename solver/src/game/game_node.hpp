#pragma once
// The solver's working state: one node per explored symbolic state, with what
// the solver knows of it. Private to solver/src/game; GameResult carries the
// finished arena opaquely (SolvedArena) for strategy extraction and controller
// construction.

#include <cstdint>
#include <vector>

#include "gotiga/solver/game/game_solver.hpp"

namespace gotiga::solver::game {

// One symbolic state of the explored arena and what the solver knows of it.
struct GameNode {
  DiscreteId discrete = 0;
  zones::DBM zone;            // delay-closed forward zone
  zones::Federation winning;  // points of `zone` from which the controller wins (final after solve)
  zones::Federation losing;   // safety games: points from which the environment forces a bad state
  // The attractor (winning for reachability, losing for safety) in the order
  // its points were added: rank k is the k-th successful update of the whole
  // run. This is the progress measure strategies follow.
  struct Layer {
    std::uint64_t rank;
    zones::Federation points;
  };
  std::vector<Layer> layers;
  struct Edge {
    std::uint32_t transition;  // index in ZoneGraph::transitions(discrete)
    std::uint32_t target;      // node index
  };
  std::vector<Edge> edges;
  std::vector<std::uint32_t> parents;  // nodes with an edge to this one
  // Where the objective is decided at once: the goal q (reachability) or the
  // violating points, neither p nor q (safety).
  zones::Federation terminal;
  zones::Federation violating;  // neither p nor q: the run has lost here
  bool expanded = false;
  // On the fly only: a later node of the same discrete state whose zone
  // includes this one's. This node's sets are then that node's restricted to
  // its zone (exact: each node's sets are exact on its whole zone), and it is
  // not expanded further.
  static constexpr std::uint32_t not_covered = UINT32_MAX;
  std::uint32_t covered_by = not_covered;

  GameNode(DiscreteId d, zones::DBM z)
      : discrete(d),
        zone(std::move(z)),
        winning(zone.dimension()),
        losing(zone.dimension()),
        terminal(zone.dimension()),
        violating(zone.dimension()) {}
};

struct SolvedArena {
  std::vector<GameNode> nodes;  // node 0 is the initial state
};

// The nodes of a solved game (none for a default-constructed result).
const std::vector<GameNode>& nodes_of(const GameResult& result);

}  // namespace gotiga::solver::game
