#include "gotiga/solver/game/objective.hpp"

#include "gotiga/models/diagnostics.hpp"

namespace gotiga::solver::game {

namespace lang = models::language;

Objective objective_of(const lang::CheckedQuery& query) {
  Objective o;
  o.text = query.formula;
  if (query.uses_deadlock)
    throw models::InputError(query.where, "'deadlock' is not supported in control: objectives");
  switch (query.kind) {
    case lang::QueryKind::control_reach:
    case lang::QueryKind::cooperative_reach:  // the game the environment may help in
      o.kind = ObjectiveKind::reachability;
      o.goal = &query.p;
      break;
    case lang::QueryKind::control_until:
    case lang::QueryKind::cooperative_until:
      o.kind = ObjectiveKind::reachability;
      o.stay = &query.p;
      o.goal = &query.q;
      break;
    case lang::QueryKind::control_safety:
      o.kind = ObjectiveKind::safety;
      o.stay = &query.p;
      break;
    case lang::QueryKind::control_weak_until:
      o.kind = ObjectiveKind::safety;
      o.stay = &query.p;
      o.goal = &query.q;
      break;
    default:
      throw models::InputError(query.where, std::string("query kind '") + lang::query_kind_name(query.kind) +
                                                "' is not a control: objective");
  }
  return o;
}

namespace {

bool has_strict_clock_constraint(const lang::Constraint& c) {
  for (const auto& node : c.nodes)
    if (node.kind == lang::ConstraintNode::Kind::clock && node.clock.strict) return true;
  for (const auto& clock : c.clocks)
    if (clock.strict) return true;
  return false;
}

}  // namespace

void check_game_restrictions(const lang::CheckedSystem& system) {
  if (system.has_process_priorities || system.has_channel_priorities)
    throw models::InputError(models::SourceLocation{},
                             "control: queries are refused for models with priorities (as UPPAAL-TIGA does)");
  models::Diagnostics errors;
  for (const auto& process : system.processes) {
    for (const auto& location : process.locations) {
      if (!has_strict_clock_constraint(location.invariant)) continue;
      models::SourceLocation where = location.invariant.where;
      errors.error(where,
                   "control: queries are refused for models with strict invariants (as UPPAAL-TIGA "
                   "does): location " +
                       process.name + "." + location.name + " has invariant '" + location.invariant.text +
                       "'; use a non-strict bound");
    }
  }
  errors.throw_if_errors();
}

}  // namespace gotiga::solver::game
