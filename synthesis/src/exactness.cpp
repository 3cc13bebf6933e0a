#include "gotiga/synthesis/exactness.hpp"

#include "gotiga/synthesis/obligation_choice.hpp"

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
  e.obligations = game.obligation_choice().largest();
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
  if (game.obligation_choice().overflow_unreachable()) {
    e.reason = "each K was chosen by model checking so that no play of the plant needs more";
    return e;
  }
  const solver::CheckResult r = check_reachable(game.system(), overflow, "<overflow check>", max_states);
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
