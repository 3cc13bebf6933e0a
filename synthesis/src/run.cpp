#include "gotiga/synthesis/run.hpp"

#include "gotiga/synthesis/recheck.hpp"

namespace gotiga::synthesis {

namespace game = solver::game;

Outcome run(Game& g, const Request& request) {
  Outcome outcome;
  // The checker compiles the constraints' atoms into the system: before the zone graph.
  std::optional<RunChecker> checker;
  if (request.explain_loss) checker.emplace(g);
  outcome.solved = game::solve_query(g.system(), g.objective(), request.options);
  const game::GameResult& result = outcome.solved.result;
  if (result.limit) return outcome;
  const std::size_t max_states = request.options.solver.max_states;
  if (request.strategy || request.controller) {
    outcome.strategy = game::extract_strategy(*outcome.solved.graph, result);
    if (request.controller) {
      game::RecheckOptions recheck;
      recheck.max_states = max_states;
      outcome.controller = game::verify_controller(
          *outcome.solved.graph, result, *outcome.strategy, outcome.solved.objective, recheck,
          [&](const game::ClosedLoop& loop) { return recheck_constraints(g, loop, max_states); });
    }
  }
  outcome.exactness = decide_exactness(g, result.winning, max_states);
  if (checker && !result.winning)
    outcome.loss = explain_loss(g, *checker, *outcome.solved.graph, outcome.solved.objective, result);
  return outcome;
}

}  // namespace gotiga::synthesis
