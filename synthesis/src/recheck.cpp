#include "gotiga/synthesis/recheck.hpp"

#include "gotiga/models/label_edit.hpp"
#include "gotiga/models/stopwatch.hpp"
#include "gotiga/models/text.hpp"
#include "gotiga/mtl2ta/composition.hpp"

namespace gotiga::synthesis {

namespace game = solver::game;

namespace {

// Both observer sets observe each plant step in zero time, through committed
// locations, and read only the plant's state and their own, so the order in
// which they run does not change what either computes. Left free, the model
// checker explores every interleaving of the two evaluations (for six
// constraints on TACoS's robot with camera, 17 times the states of the
// closed loop alone). The game's observers therefore wait until the fresh
// ones are done (`chk_turn == 0`): every edge of theirs that does not receive
// the step, and the second half of every step the game's composition split.
// The fresh observers themselves are left as compiled, so their verdicts do
// not depend on the game's observers; and a fresh evaluation that blocked
// would block the plant without this order too.
void sequence_after_fresh_observers(models::Network& network, const Game& g, const std::string& fresh_turn) {
  const std::string done = fresh_turn + " == 0";
  for (std::size_t t = 0; t < g.template_origins().size(); ++t) {
    if (g.template_origins()[t] != TemplateOrigin::observer) continue;
    for (models::Edge& e : network.templates[t].edges)
      if (models::trimmed(e.synchronisation.text).empty()) models::conjoin_guard(e.guard, done);
  }
  for (const mtl2ta::SplitLocation& s : g.composition().split_locations)
    for (models::Edge& e : network.templates[s.template_index].edges)
      if (e.source == s.location) models::conjoin_guard(e.guard, done);
}

}  // namespace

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

  if (!fresh.observers.empty()) sequence_after_fresh_observers(check.network, g, fresh.names.turn_variable());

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
  const auto start = std::chrono::steady_clock::now();
  game::RecheckOptions options;
  options.max_states = max_states;
  game::RecheckResult result = game::recheck(closed_loop_with_fresh_observers(g, loop), options);
  result.seconds = models::seconds_since(start);  // compiling and composing the observers included
  return result;
}

}  // namespace gotiga::synthesis
