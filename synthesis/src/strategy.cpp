#include "gotiga/synthesis/strategy.hpp"

namespace gotiga::synthesis {

namespace lang = models::language;
namespace game = solver::game;

game::Strategy plant_states_only(solver::ZoneGraph& graph, const Game& g, const game::Strategy& strategy,
                                 std::size_t& omitted) {
  omitted = 0;
  if (g.observers().observers.empty()) return game::within_invariants(graph, strategy);
  models::Diagnostics ignored;
  models::Text text{"obs_turn != 0", std::nullopt, {}, false};
  // Compiling a predicate only adds to the system's expression pool.
  auto& system = const_cast<lang::CheckedSystem&>(g.system());
  const lang::Constraint bookkeeping = lang::compile_predicate(system, text, ignored);
  // Where a constraint is already violated the run is lost whatever happens
  // next: the environment's counter-strategy there says nothing of interest.
  models::Text violated{g.observers().error_predicate(), std::nullopt, {}, false};
  const lang::Constraint lost = lang::compile_predicate(system, violated, ignored);
  game::Strategy out = strategy;
  out.states.clear();
  for (const auto& s : strategy.states) {
    if (graph.holds_discretely(bookkeeping, s.discrete) || graph.holds_discretely(lost, s.discrete))
      ++omitted;
    else
      out.states.push_back(s);
  }
  return game::within_invariants(graph, out);
}

}  // namespace gotiga::synthesis
