#include "gotiga/synthesis/recheck.hpp"

#include "gotiga/mtl2ta/composition.hpp"

namespace gotiga::synthesis {

namespace game = solver::game;

game::ClosedLoop closed_loop_with_fresh_observers(const Game& g, const game::ClosedLoop& loop) {
  // build_controller keeps the game's templates in their order and appends
  // the controller's, so the origins of the game's templates still apply.
  if (loop.network.templates.size() != g.network().templates.size() + 1 ||
      g.template_origins().size() != g.network().templates.size())
    throw game::ControllerRefused("the closed loop is not the game's network plus one controller template");
  models::Diagnostics diagnostics;
  mtl2ta::ObserverOptions observer_options = g.observer_options();
  observer_options.shape = mtl2ta::ObserverShape::chain;
  observer_options.names = fresh_observer_names;
  const mtl2ta::ObserverSet fresh = mtl2ta::compile_observers(g.constraints(), diagnostics, observer_options);
  if (diagnostics.has_errors() || fresh.observers.size() != g.observers().observers.size())
    throw game::ControllerRefused("the constraints do not compile a second time");

  game::ClosedLoop check;
  check.network = loop.network;
  check.controller = loop.controller;
  mtl2ta::CompositionOptions options;
  for (std::size_t t = 0; t < g.template_origins().size(); ++t)
    if (g.template_origins()[t] == TemplateOrigin::program ||
        g.template_origins()[t] == TemplateOrigin::platform)
      options.plant_templates.push_back(t);
  options.earlier_splits = g.composition().split_locations;
  mtl2ta::compose_observers(check.network, fresh, diagnostics, options);
  if (diagnostics.has_errors()) {
    std::string first;
    for (const auto& d : diagnostics.all())
      if (d.severity == models::Severity::error && first.empty()) first = d.format();
    throw game::ControllerRefused("the fresh observers do not compose with the closed loop: " + first);
  }

  const bool constraints = !fresh.observers.empty();
  const std::string violated = fresh.error_predicate();
  game::RecheckQuery query;
  if (g.program() || !g.inputs().goal.empty()) {
    const std::string reached = g.program() ? "program_final" : "(" + g.inputs().goal + ")";
    query.formula = "A<> (" + reached +
                    (constraints ? " && " + fresh.settled_predicate() + " && !(" + violated + ")" : "") + ")";
    query.meaning =
        std::string("constraints (fresh observers): every run reaches a position where ") +
        (g.program() ? "the program has finished" : "the goal holds") +
        (constraints ? ", no response is pending and no constraint was violated at or before it" : "");
  } else {
    query.formula = "A[] !(" + violated + ")";
    query.meaning = "constraints (fresh observers): no run violates a constraint";
  }
  // Fresh observers have the game's slots; an overflow sets their violated
  // variable, so it fails the re-check instead of passing it.
  if (fresh.overflow_predicate() != "false") query.meaning += " (an observer overflow counts as a violation)";
  check.queries = {query};
  check.network.queries.clear();
  models::Query q;
  q.formula.text = query.formula;
  q.comment.text = query.meaning + " (gotiga: independent re-check)";
  check.network.queries.push_back(q);
  check.network.had_queries_element = true;
  return check;
}

game::RecheckResult recheck_constraints(const Game& g, const game::ClosedLoop& loop, std::size_t max_states) {
  game::RecheckOptions options;
  options.max_states = max_states;
  return game::recheck(closed_loop_with_fresh_observers(g, loop), options);
}

}  // namespace gotiga::synthesis
