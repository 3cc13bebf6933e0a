#include "gotiga/solver/game/solve_query.hpp"

#include <chrono>

#include "gotiga/models/diagnostics.hpp"
#include "gotiga/models/stopwatch.hpp"

namespace gotiga::solver::game {

ZoneGraphOptions game_graph_options(const models::language::CheckedQuery& query,
                                    const QueryOptions& options) {
  ZoneGraphOptions graph_options;
  // Any finite cover closed under successors is sound here (winning sets are
  // computed exactly on each zone), so the coarsest abstraction is used.
  graph_options.extrapolation = Extrapolation::lu_bounds;
  graph_options.extra_constraints = {&query.p, &query.q};
  graph_options.max_successors = options.max_successors;
  return graph_options;
}

SolvedQuery solve_query(const models::language::CheckedSystem& system,
                        const models::language::CheckedQuery& query, const QueryOptions& options) {
  if (models::language::is_cooperative_query(query.kind))
    throw models::InputError(query.where,
                             "a cooperative query (E<> control:) is not a game the controller wins alone: it "
                             "has no strategy to play or export (solve_cooperative answers it)");
  const auto start = std::chrono::steady_clock::now();
  SolvedQuery solved;
  try {
    solved.graph = std::make_unique<ZoneGraph>(system, game_graph_options(query, options));
  } catch (const models::ResourceLimit& e) {  // an edge's select alone exceeds max_successors
    solved.result.limit = SearchLimit{e.kind(), e.what()};
    solved.seconds = models::seconds_since(start);
    return solved;
  }
  solved.objective = objective_of(query);
  SolverOptions solver_options = options.solver;
  solver_options.backward_first = options.priority == Priority::automatic
                                      ? solved.objective.kind == ObjectiveKind::reachability
                                      : options.priority == Priority::backward;
  solved.result = solve(*solved.graph, solved.objective, solver_options);
  solved.seconds = models::seconds_since(start);
  return solved;
}

}  // namespace gotiga::solver::game
