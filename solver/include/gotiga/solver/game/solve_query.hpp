#pragma once
// One control: query solved on a checked system, the way every command sets
// it up (next to the model checker's check_query): the zone graph with
// Extra_LU+ extrapolation and the query's clock constants in its bounds, the
// objective of the query, the timed-game solver. The graph is kept with the
// result, because strategies, controllers and plays are read off both.

#include <memory>

#include "gotiga/models/language/checked_system.hpp"
#include "gotiga/solver/game/game_solver.hpp"
#include "gotiga/solver/game/objective.hpp"
#include "gotiga/solver/semantics/zone_graph.hpp"

namespace gotiga::solver::game {

// Which of the solver's two kinds of work comes first (SolverOptions::backward_first).
enum class Priority {
  automatic,  // as TIGA: re-evaluations first for reachability, forward steps first for safety
  backward,
  forward
};

struct QueryOptions {
  SolverOptions solver;  // its backward_first is set from `priority`
  Priority priority = Priority::automatic;
  // ZoneGraphOptions::max_successors of the game's graph.
  std::size_t max_successors = ZoneGraphOptions::default_max_successors;
};

// A solved query. Movable; `graph` refers to the system and the query, which
// must outlive it. When result.limit is set the game is undecided and
// `graph` may be null (the limit was met building it).
struct SolvedQuery {
  std::unique_ptr<ZoneGraph> graph;
  Objective objective;
  GameResult result;
  double seconds = 0;  // wall-clock time of building the graph and solving
};

// The zone graph's options for a game on `query`: Extra_LU+ with the query's
// clock constants in its bounds (every solver of control: queries uses them).
ZoneGraphOptions game_graph_options(const models::language::CheckedQuery& query, const QueryOptions& options);

// Solves `query` (a control: query) on `system`. Limits are returned
// (result.limit, solver/search.hpp); throws ModelError on run-time errors of the model
// and on games the solver does not support (check_game_restrictions is the
// caller's, once per system).
SolvedQuery solve_query(const models::language::CheckedSystem& system,
                        const models::language::CheckedQuery& query, const QueryOptions& options = {});

}  // namespace gotiga::solver::game
