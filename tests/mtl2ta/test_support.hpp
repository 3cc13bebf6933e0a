#pragma once
// Helpers shared by the mtl2ta tests: compile one formula, run its observer on a word.

#include <gtest/gtest.h>

#include <string>

#include "gotiga/mtl2ta/evaluator.hpp"
#include "gotiga/mtl2ta/grounding.hpp"
#include "gotiga/mtl2ta/observer.hpp"
#include "gotiga/mtl2ta/parser.hpp"
#include "support/observer_runner.hpp"

namespace gotiga::mtl2ta::testing {

inline Constraint ground_constraint(const std::string& text, const Vocabulary& vocabulary = {},
                                    const std::string& name = "c") {
  models::Diagnostics d;
  FormulaPtr f = ground(parse_formula(text), vocabulary, d);
  d.throw_if_errors();
  return Constraint{name, f, {}};
}

// The observer of one formula; fails the test (with the diagnostics) if it is rejected.
inline Observer observer_of(const Constraint& c, std::string* error = nullptr,
                            ObserverShape shape = ObserverShape::collapsed) {
  models::Diagnostics d;
  ObserverSet set = compile_observers({c}, d, shape);
  if (d.has_errors()) {
    if (error) *error = d.all().front().message;
    return {};
  }
  return set.observers.at(0);
}

inline std::string rejection_of(const std::string& text) {
  std::string error;
  Observer o = observer_of(ground_constraint(text), &error);
  return error;
}

inline Position at(Time t, std::set<std::string> atoms, std::string action = "") {
  return Position{t, std::move(atoms), std::move(action)};
}

// Observer verdict ("violated or pending") after each prefix of the word.
inline std::vector<bool> observer_verdicts(const Observer& o, const TimedWord& w,
                                           const Vocabulary& vocabulary = {}, int turn_count = 1) {
  ObserverRunner run(o, turn_count);
  std::vector<bool> out;
  for (const Position& p : w) {
    run.step(p.time, valuation_of(p, vocabulary, o.atoms));
    out.push_back(run.verdict_violation());
  }
  return out;
}

inline std::vector<bool> reference_verdicts(const Formula& f, const TimedWord& w) {
  std::vector<bool> out;
  for (std::size_t n = 1; n <= w.size(); ++n) {
    TimedWord prefix(w.begin(), w.begin() + static_cast<long>(n));
    out.push_back(!holds(f, prefix));
  }
  return out;
}

}  // namespace gotiga::mtl2ta::testing
