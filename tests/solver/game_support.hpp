#pragma once
// Solving the control: queries of a loaded model in the game tests.

#include "gotiga/solver/game/game_solver.hpp"
#include "gotiga/solver/game/strategy.hpp"
#include "solver_test_support.hpp"

namespace gotiga::testing {

inline bool is_control_query(const lang::CheckedQuery& q) {
  return lang::is_control_query(q.kind);
}

struct SolvedGame {
  std::unique_ptr<solver::ZoneGraph> graph;
  solver::game::GameResult result;
};

inline SolvedGame solve_game(const LoadedModel& m, std::size_t k,
                             solver::game::Algorithm algorithm = solver::game::Algorithm::on_the_fly) {
  const auto& q = m.queries.at(k);
  solver::ZoneGraphOptions graph_options;
  graph_options.extrapolation = solver::Extrapolation::lu_bounds;
  graph_options.extra_constraints = {&q.p, &q.q};
  SolvedGame g;
  g.graph = std::make_unique<solver::ZoneGraph>(m.system, graph_options);
  solver::game::SolverOptions options;
  options.algorithm = algorithm;
  g.result = solver::game::solve(*g.graph, solver::game::objective_of(q), options);
  return g;
}

inline bool won(const LoadedModel& m, std::size_t k,
                solver::game::Algorithm algorithm = solver::game::Algorithm::on_the_fly) {
  return solve_game(m, k, algorithm).result.winning;
}

// One template P with clock x (the first location initial), its queries checked.
inline std::unique_ptr<LoadedModel> one_clock_game(std::vector<Loc> locations, std::vector<Edge> edges,
                                                   const std::vector<std::string>& queries) {
  Tmpl t{"P", "clock x;", std::move(locations), std::move(edges), ""};
  auto m = load_text(make_xml("", {t}, "system P;"), queries);
  EXPECT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
  return m;
}

}  // namespace gotiga::testing
