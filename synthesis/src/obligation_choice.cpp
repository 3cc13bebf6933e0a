#include "gotiga/synthesis/obligation_choice.hpp"

#include <algorithm>

#include "gotiga/mtl2ta/composition.hpp"

namespace gotiga::synthesis {

namespace lang = models::language;

int ObligationChoice::largest() const {
  int k = 0;
  for (const auto& c : constraints) k = std::max(k, c.obligations);
  return k;
}

const char* ObligationChoice::how_name(How how) {
  switch (how) {
    case How::given:
      return "given";
    case How::model_checked:
      return "by model checking";
    case How::cap:
      return "cap";
    case How::limit:
      return "state limit";
  }
  return "given";
}

const char* ObligationChoice::summary_how() const {
  // The weakest reason among the constraints with the largest K decides.
  const auto rank = [](How how) {
    return how == How::limit ? 3 : how == How::cap ? 2 : how == How::given ? 1 : 0;
  };
  How how = How::given;
  int best = -1;
  for (const auto& c : constraints)
    if (c.obligations == largest() && rank(c.how) > best) {
      best = rank(c.how);
      how = c.how;
    }
  return how_name(how);
}

bool ObligationChoice::overflow_unreachable() const {
  return std::all_of(constraints.begin(), constraints.end(),
                     [](const Constraint& c) { return c.how == How::model_checked; });
}

solver::CheckResult check_reachable(lang::CheckedSystem& system, const std::string& predicate,
                                    const std::string& origin, std::size_t max_states) {
  models::Query q;
  q.formula.text = "E<> (" + predicate + ")";
  q.formula.origin = models::SourceLocation{origin, 0, 0, {}};
  std::vector<models::Query> queries{q};
  models::Diagnostics diagnostics;
  const auto checked = lang::check_queries(system, queries, diagnostics);
  diagnostics.throw_if_errors();
  solver::CheckOptions options;
  options.max_states = max_states;
  options.want_trace = false;
  return solver::check_query(system, checked.at(0), options);
}

namespace {

// The observer of `constraint` alone with K slots (empty set: outside the fragment).
mtl2ta::ObserverSet observer_alone(const mtl2ta::Constraint& constraint, const mtl2ta::ObserverOptions& base,
                                   int k) {
  mtl2ta::ObserverOptions options = base;
  options.constraint_obligations.clear();
  options.obligations = k;
  models::Diagnostics ignored;  // compile_observers reports rejections again later
  return mtl2ta::compile_observers({constraint}, ignored, options);
}

bool has_slots(const mtl2ta::ObserverSet& set) {
  return !set.observers.empty() && !set.observers.front().overflow_variable.empty();
}

}  // namespace

ObligationChoice given_obligations(const std::vector<mtl2ta::Constraint>& constraints,
                                   const mtl2ta::ObserverOptions& options, int obligations) {
  ObligationChoice choice;
  for (const auto& c : constraints) {
    if (!has_slots(observer_alone(c, options, 1))) continue;
    choice.constraints.push_back({c.name, obligations, ObligationChoice::How::given,
                                  "K = " + std::to_string(obligations) + " was given"});
  }
  return choice;
}

ObligationChoice choose_obligations(const models::Network& plant,
                                    const std::vector<mtl2ta::Constraint>& constraints,
                                    const mtl2ta::ObserverOptions& options, int cap, std::size_t max_states) {
  ObligationChoice choice;
  choice.cap = cap;
  for (const auto& c : constraints) {
    if (!has_slots(observer_alone(c, options, 1))) continue;
    ObligationChoice::Constraint chosen{
        c.name, cap, ObligationChoice::How::cap,
        "some play needs more than " + std::to_string(cap) + " slots (the cap) in one window"};
    for (int k = 1; k <= cap; ++k) {
      const mtl2ta::ObserverSet set = observer_alone(c, options, k);
      models::Network network = plant;
      models::Diagnostics diagnostics;
      mtl2ta::compose_observers(network, set, diagnostics);
      lang::CheckedSystem system = lang::check_network(network, diagnostics);
      // The whole game is checked again later and reports its own errors.
      if (diagnostics.has_errors()) return given_obligations(constraints, options, cap);
      const solver::CheckResult r = check_reachable(system, set.overflow_predicate(),
                                                    "<obligation count of " + c.name + ">", max_states);
      if (r.verdict == solver::Verdict::limit_reached) {
        // A plant too large to count on is too large for many slots too: the default.
        chosen = {c.name, mtl2ta::ObserverOptions::default_obligations, ObligationChoice::How::limit,
                  "the search for K stopped at its state limit while checking K = " + std::to_string(k) +
                      "; K = " + std::to_string(mtl2ta::ObserverOptions::default_obligations) +
                      ", the default"};
        break;
      }
      if (r.verdict != solver::Verdict::satisfied) {
        chosen = {c.name, k, ObligationChoice::How::model_checked,
                  "no play needs more than " + std::to_string(k) + (k == 1 ? " slot" : " slots") +
                      " in one window" + (k == 1 ? "" : ", and some play needs " + std::to_string(k))};
        break;
      }
    }
    choice.constraints.push_back(std::move(chosen));
  }
  return choice;
}

}  // namespace gotiga::synthesis
