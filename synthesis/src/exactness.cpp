#include "gotiga/synthesis/exactness.hpp"

#include "gotiga/models/language/checked_system.hpp"
#include "gotiga/solver/checker/model_checker.hpp"

namespace gotiga::synthesis {

std::string Exactness::summary() const {
  switch (status) {
    case Status::exact:
      return "exact";
    case Status::overflow_reachable:
      return "sound with K = " + std::to_string(obligations) + "; overflow reachable";
    case Status::unknown:
      return "sound with K = " + std::to_string(obligations) + "; overflow not decided";
  }
  return "exact";
}

const char* Exactness::status_name() const {
  switch (status) {
    case Status::exact:
      return "exact";
    case Status::overflow_reachable:
      return "overflow_reachable";
    case Status::unknown:
      return "unknown";
  }
  return "exact";
}

Exactness decide_exactness(Game& game, bool winning, std::size_t max_states) {
  Exactness e;
  e.obligations = game.observer_options().obligations;
  const std::string overflow = game.observers().overflow_predicate();
  e.has_slots = overflow != "false";
  if (!e.has_slots) {
    e.reason = "no observer has bounded obligations";
    return e;
  }
  if (winning) {
    e.reason = "the controller's plays never overflow (an overflow counts as a violation)";
    return e;
  }
  models::Query q;
  q.formula.text = "E<> (" + overflow + ")";
  q.formula.origin = models::SourceLocation{"<overflow check>", 0, 0, {}};
  std::vector<models::Query> queries{q};
  models::Diagnostics diagnostics;
  const auto checked = models::language::check_queries(game.system(), queries, diagnostics);
  diagnostics.throw_if_errors();
  solver::CheckOptions options;
  options.max_states = max_states;
  options.want_trace = false;
  const solver::CheckResult r = solver::check_query(game.system(), checked.at(0), options);
  if (r.verdict == solver::Verdict::limit_reached) {
    e.status = Exactness::Status::unknown;
    e.reason = "the search for a reachable overflow stopped at its state limit: " + r.limit->message;
  } else if (r.verdict == solver::Verdict::satisfied) {
    e.status = Exactness::Status::overflow_reachable;
    e.reason = "some play needs more than " + std::to_string(e.obligations) +
               " pending obligations (or remembered positions) in one window";
  } else {
    e.reason =
        "no play of the game needs more than " + std::to_string(e.obligations) + " obligations in one window";
  }
  return e;
}

}  // namespace gotiga::synthesis
