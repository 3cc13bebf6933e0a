#include "gotiga/synthesis/run.hpp"

#include "gotiga/models/diagnostics.hpp"
#include "gotiga/synthesis/recheck.hpp"

namespace gotiga::synthesis {

namespace game = solver::game;
namespace lang = models::language;

solver::ZoneGraph& Outcome::strategy_graph() const {
  return fastest && fastest->winning ? *fastest->solved.graph : *solved.graph;
}

Outcome run(Game& g, const Request& request) {
  const lang::CheckedQuery& objective = g.objective();
  if (request.fastest && objective.kind != lang::QueryKind::control_reach &&
      objective.kind != lang::QueryKind::control_until)
    throw models::InputError(objective.where,
                             "the fastest controller needs something to complete (a program, or a goal to "
                             "reach); this game is safety only");
  if (request.fastest && request.controller)
    throw models::InputError(
        objective.where, "the controller export and its re-check do not handle the fastest controller yet");
  Outcome outcome;
  // The checker compiles the constraints' atoms into the system: before the zone graph.
  std::optional<RunChecker> checker;
  if (request.explain_loss) checker.emplace(g);
  outcome.solved = game::solve_query(g.system(), objective, request.options);
  const game::GameResult& result = outcome.solved.result;
  if (result.limit) return outcome;
  const std::size_t max_states = request.options.solver.max_states;
  if (request.fastest && result.winning)
    outcome.fastest = game::solve_time_optimal(g.system(), objective, request.options);
  if (request.strategy || request.controller) {
    if (outcome.fastest && outcome.fastest->winning)
      outcome.strategy =
          game::extract_strategy(*outcome.fastest->solved.graph, outcome.fastest->solved.result);
    else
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
