// The observers run by the project's own network semantics: each random
// timed word becomes a word-generating automaton W (a chain of locations
// whose edges fire exactly at the word's time stamps and set p, q, r),
// composed with the observer through compose_observers(); the solver's
// model checker then decides, for every prefix length k,
//   E<> (W.wk && obs_turn == 0 && (violated || pending))
// which must hold exactly when the reference evaluator says the prefix
// violates the formula. `E<> (W.wk && obs_turn == 0)` must hold too (the
// observer never blocks the plant). Steps are plain edges, senders of binary
// or broadcast synchronisations (split by the composition), and leave
// committed locations when the next step has the same time stamp.
// Stacked: a second observer set (other names, chain shape) composed onto a
// network that already has one, as the controller's independent re-check
// does; the second set must see every plant step exactly once too.
#include <gtest/gtest.h>

#include "clock_atoms.hpp"
#include "formula_generator.hpp"
#include "gotiga/models/language/checked_system.hpp"
#include "gotiga/mtl2ta/composition.hpp"
#include "gotiga/solver/checker/model_checker.hpp"
#include "test_support.hpp"

namespace gotiga::mtl2ta::testing {
namespace {

std::string bits(const Position& p) {
  std::string s;
  for (const char* a : {"p", "q", "r"})
    s += std::string(s.empty() ? "" : ", ") + a + " = " + (p.true_atoms.count(a) ? "true" : "false");
  return s;
}

// How the plant performs step i: alone, as the sender of a binary or a
// broadcast synchronisation whose receiver R makes the step's updates, and
// from a committed location when the next step happens at the same time.
enum class StepKind { plain, binary, broadcast };

models::Location location(const std::string& id, const std::string& name, bool committed = false) {
  models::Location l;
  l.id = id;
  l.name = models::Text{name, {}, {}, false};
  l.internal_name = name;
  l.committed = committed;
  return l;
}

// `resets`: with clock atoms, the plant's global clocks gc (reset by the
// steps marked) and gd (never reset).
models::Network word_automaton(const TimedWord& w, const std::vector<StepKind>& kinds,
                               const std::vector<bool>& resets = {}) {
  models::Network n;
  n.format = models::FormatVersion::flat_1_6;
  n.declarations.text = "bool " + bits(w[0]) + ";\nchan go;\nbroadcast chan bgo;\nint[0,16] step = 0;\n";
  if (!resets.empty()) n.declarations.text += "clock gc, gd;\n";
  models::Template t;
  t.name.text = "W";
  t.declarations.text = "clock t;\n";
  models::Template r;
  r.name.text = "R";
  r.locations.push_back(location("r_0", "r0"));
  r.initial = "r_0";
  for (std::size_t i = 0; i < w.size(); ++i) {
    bool zero_delay_next = i + 1 < w.size() && w[i + 1].time == w[i].time;
    t.locations.push_back(location("w_" + std::to_string(i), "w" + std::to_string(i), zero_delay_next));
    if (i == 0) continue;
    models::Edge e;
    e.id = "we" + std::to_string(i);
    e.source = "w_" + std::to_string(i - 1);
    e.target = "w_" + std::to_string(i);
    e.guard.text = "t == " + w[i].time.to_string();
    e.controllable = i % 2 == 0;  // both kinds: the observer must not care
    std::string update = bits(w[i]) + ", step = " + std::to_string(i);
    if (!resets.empty() && resets[i]) update += ", gc = 0";
    if (kinds[i] == StepKind::plain) {
      e.assignment.text = update;
    } else {
      bool binary = kinds[i] == StepKind::binary;
      e.synchronisation.text = binary ? "go!" : "bgo!";
      models::Edge recv;
      recv.id = "re" + std::to_string(i);
      recv.source = recv.target = "r_0";
      recv.guard.text = "step == " + std::to_string(i - 1);
      recv.synchronisation.text = binary ? "go?" : "bgo?";
      recv.assignment.text = update;  // the receiver's updates are part of the step
      r.edges.push_back(recv);
    }
    t.edges.push_back(e);
  }
  t.initial = "w_0";
  n.templates = {t, r};
  n.system.text = "system W, R;\n";
  return n;
}

const ObserverNames second_names{"chk_", "Chk_"};

// Composes `set` onto the word automaton; stacked: after a first set for the
// same constraint (default names), instrumenting only W and R.
void compose(models::Network& n, const Constraint& c, const ObserverSet& set, bool stacked,
             models::Diagnostics& d) {
  if (!stacked) {
    compose_observers(n, set, d);
    return;
  }
  CompositionOptions options;
  options.plant_templates = {0, 1};
  options.earlier_splits = compose_observers(n, compile_observers({c}, d), d).split_locations;
  compose_observers(n, set, d, options);
}

// Model-checks `E<> (W.wi && turn == 0 && (condition))` for every position i
// of a word of `positions` steps and every condition, on the composed network
// `n`: verdict [i * conditions.size() + j]. Errors of the network or of a query
// go to `error`.
std::vector<bool> reachable_at_positions(models::Network n, std::size_t positions, const std::string& turn,
                                         const std::vector<std::string>& conditions, std::string& error) {
  for (std::size_t i = 0; i < positions; ++i)
    for (const std::string& condition : conditions) {
      models::Query q;
      q.formula.text = "E<> (W.w" + std::to_string(i) + " && " + turn + " == 0 && (" + condition + "))";
      n.queries.push_back(q);
    }
  models::Diagnostics d;
  auto system = models::language::check_network(n, d);
  auto checked = d.has_errors() ? std::vector<models::language::CheckedQuery>{}
                                : models::language::check_queries(system, n.queries, d);
  if (d.has_errors()) {
    error = d.all().front().format();
    return {};
  }
  solver::CheckOptions options;
  options.want_trace = false;
  std::vector<bool> verdicts;
  for (const auto& q : checked)
    verdicts.push_back(solver::check_query(system, q, options).verdict == solver::Verdict::satisfied);
  return verdicts;
}

void run_network_differential(ObserverShape shape, std::uint64_t seed, int count, bool stacked = false,
                              bool with_clock_atoms = false) {
  Generator gen(seed);
  if (with_clock_atoms) gen.extra_atoms = clock_atom_keys();
  int words = 0, queries = 0, violations = 0;
  for (int k = 0; k < count; ++k) {
    std::string text = gen.top(2);
    Constraint c = ground_constraint(text);
    models::Diagnostics d;
    ObserverOptions observer_options;
    observer_options.shape = shape;
    if (stacked) observer_options.names = second_names;
    if (with_clock_atoms) observer_options.plant_clocks = {"gc", "gd"};
    ObserverSet set = compile_observers({c}, d, observer_options);
    ASSERT_FALSE(d.has_errors()) << text;
    const Observer& o = set.observers[0];
    const std::string turn = set.names.turn_variable();
    for (int wi = 0; wi < 3; ++wi) {
      TimedWord w = gen.word(/*integer_steps=*/true, /*max_length=*/6);
      std::vector<bool> resets;
      if (with_clock_atoms) {
        for (std::size_t i = 0; i < w.size(); ++i) resets.push_back(gen.pick(3) == 0);
        add_clock_atoms(w, plant_clocks(w, resets));
      }
      std::vector<bool> expected = reference_verdicts(*c.formula, w);
      std::vector<StepKind> kinds;
      for (std::size_t i = 0; i < w.size(); ++i) kinds.push_back(static_cast<StepKind>(gen.pick(3)));
      models::Network n = word_automaton(w, kinds, resets);
      models::Diagnostics cd;
      compose(n, c, set, stacked, cd);
      ASSERT_FALSE(cd.has_errors()) << cd.all().front().format();
      std::string verdict =
          o.violated_variable + (o.pending_variable.empty() ? "" : " || " + o.pending_variable);
      std::string error;
      const std::vector<bool> holds = reachable_at_positions(n, w.size(), turn, {"true", verdict}, error);
      ASSERT_TRUE(error.empty()) << text << ": " << error;
      ++words;
      for (std::size_t i = 0; i < w.size(); ++i) {
        queries += 2;
        ASSERT_TRUE(holds[2 * i]) << text << ": position " << i << " unreachable";
        const bool observed = holds[2 * i + 1];
        violations += expected[i];
        std::string trace;
        for (std::size_t j = 0; j <= i; ++j) trace += " @" + w[j].time.to_string() + "{" + bits(w[j]) + "}";
        ASSERT_EQ(observed, expected[i]) << "formula " << text << ", prefix " << i + 1 << ":" << trace;
      }
    }
  }
  EXPECT_GT(violations, queries / 20);
  std::cout << "[network differential] " << words << " words, " << queries << " model-checking queries, "
            << violations << " violating prefixes\n";
}

TEST(NetworkDifferential, ComposedObserversAgreeWithTheEvaluatorUnderTheModelChecker) {
  run_network_differential(ObserverShape::collapsed, 424242, 500);
}

TEST(NetworkDifferential, ChainedObserversAgreeUnderTheModelChecker) {
  run_network_differential(ObserverShape::chain, 424243, 150);
}

TEST(NetworkDifferential, ClockAtomsAgreeUnderTheModelChecker) {
  run_network_differential(ObserverShape::collapsed, 424245, 120, false, /*with_clock_atoms=*/true);
  run_network_differential(ObserverShape::chain, 424246, 60, false, /*with_clock_atoms=*/true);
}

TEST(NetworkDifferential, SecondObserverSetOnAComposedNetworkAgrees) {
  run_network_differential(ObserverShape::chain, 424244, 60, /*stacked=*/true);
}

// Bounded-obligation observers under the model checker, with K slots (one
// per position: never overflows; 1 and 2: overflow happens). Per prefix k:
// `E<> (W.wk && obs_turn == 0 && overflow)`; without overflow the verdict
// equals the evaluator's, with it the prefix counts as violated, and the
// overflow is sticky. The hand-written formulas name every construction
// (F/U/G/!F[a,b] under G, O/H/S[a,b], closed, open and half-open ends,
// (0,b]); the random ones nest them. Integer time stamps put positions
// exactly at a and b and at equal times.
struct ObligationCounts {
  int formulas = 0, with_slots = 0, prefixes = 0, violations = 0, overflowed = 0, compared_after_small_k = 0;
};

void check_obligation_formula(const std::string& text, Generator& gen, int words, ObligationCounts& counts) {
  constexpr int max_length = 6;
  const Constraint c = ground_constraint(text);
  std::vector<ObserverSet> sets;
  for (int slots : {max_length, 1, 2}) {
    ObserverOptions options;
    options.shape = gen.pick(2) ? ObserverShape::chain : ObserverShape::collapsed;
    options.obligations = slots;
    models::Diagnostics d;
    sets.push_back(compile_observers({c}, d, options));
    ASSERT_FALSE(d.has_errors()) << text << "\n" << d.all().front().format();
  }
  ++counts.formulas;
  counts.with_slots += !sets[0].observers.at(0).overflow_variable.empty();
  for (int wi = 0; wi < words; ++wi) {
    TimedWord w = gen.word(/*integer_steps=*/true, max_length);
    const std::vector<bool> expected = reference_verdicts(*c.formula, w);
    std::vector<StepKind> kinds;
    for (std::size_t i = 0; i < w.size(); ++i) kinds.push_back(static_cast<StepKind>(gen.pick(3)));
    std::string trace;
    for (const Position& p : w) trace += " @" + p.time.to_string() + "{" + bits(p) + "}";
    for (std::size_t s = 0; s < sets.size(); ++s) {
      const Observer& o = sets[s].observers.at(0);
      const std::string turn = sets[s].names.turn_variable();
      const std::string overflow = o.overflow_variable.empty() ? "false" : o.overflow_variable;
      models::Network n = word_automaton(w, kinds);
      models::Diagnostics cd;
      compose_observers(n, sets[s], cd);
      ASSERT_FALSE(cd.has_errors()) << cd.all().front().format();
      const std::string verdict =
          o.violated_variable + (o.pending_variable.empty() ? "" : " || " + o.pending_variable);
      std::string error;
      const std::vector<bool> verdicts = reachable_at_positions(
          n, w.size(), turn, {"true", verdict, overflow, "!(" + overflow + ")"}, error);
      ASSERT_TRUE(error.empty()) << text << ": " << error;
      auto holds = [&](std::size_t i, std::size_t which) { return verdicts[4 * i + which]; };
      bool overflowed = false;
      for (std::size_t i = 0; i < w.size(); ++i) {
        const std::string where = "formula " + text + " with " + std::to_string(o.obligation_slots) +
                                  " slots, prefix " + std::to_string(i + 1) + ":" + trace;
        ASSERT_TRUE(holds(i, 0)) << where << ": position unreachable";
        const bool bad = holds(i, 1), in_overflow = holds(i, 2), overflow_free = holds(i, 3);
        // The word automaton has one run: the overflow bit is decided.
        ASSERT_NE(in_overflow, overflow_free) << where;
        ASSERT_TRUE(!overflowed || in_overflow) << where << ": left the overflow";
        overflowed = in_overflow;
        if (s == 0) {
          ASSERT_FALSE(in_overflow) << where << ": overflow with a slot per position";
          ++counts.prefixes;
          counts.violations += expected[i];
        }
        if (in_overflow) {
          ++counts.overflowed;
          ASSERT_TRUE(bad) << where << ": an overflow must count as a violation";
        } else {
          counts.compared_after_small_k += s > 0;
          ASSERT_EQ(bad, expected[i])
              << where << ": evaluator says " << (expected[i] ? "violated" : "satisfied");
        }
      }
    }
  }
}

TEST(NetworkDifferential, BoundedObligationObserversAgreeUnderTheModelCheckerUntilTheyOverflow) {
  Generator gen(20271217);
  ObligationCounts counts;
  for (const char* text : {"G (p -> F[1,2] q)",
                           "G (p -> F(0,2] q)",
                           "G (p -> F(1,3) q)",
                           "G (p -> F[2,3) q)",
                           "G (p -> (q U[1,2] r))",
                           "G (p -> (q U(0,2] r))",
                           "G (p -> (q U(1,3) r))",
                           "G (p -> G[1,2] q)",
                           "G (p -> G(0,2] q)",
                           "G (p -> G(1,2) q)",
                           "G (p -> !F[1,2] q)",
                           "G (p -> !F(0,1] q)",
                           "G (p -> !F[1,3) q)",
                           "G (p -> O[1,2] q)",
                           "G (p -> O(0,2] q)",
                           "G (p -> O(1,3) q)",
                           "G (p -> H[1,2] q)",
                           "G (p -> H(0,2] q)",
                           "G (p -> H[1,3) q)",
                           "G (p -> (q S[1,2] r))",
                           "G (p -> (q S(0,2] r))",
                           "G (p -> (q S(1,3) r))",
                           "G (p -> (F[1,2] q & O[1,2] r))",
                           "G (O[1,2] p -> F[1,2] q)",
                           "G (p -> F[1,2] (q S[0,1] r))"}) {
    check_obligation_formula(text, gen, 12, counts);
    if (HasFatalFailure()) return;
  }
  ASSERT_EQ(counts.with_slots, counts.formulas) << "every hand-written formula has a bounded obligation";
  gen.windows = true;
  for (int k = 0; k < 150; ++k) {
    check_obligation_formula(gen.top(2), gen, 3, counts);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(counts.with_slots, counts.formulas / 3);
  EXPECT_GT(counts.violations, counts.prefixes / 10);
  EXPECT_LT(counts.violations, counts.prefixes * 9 / 10);
  EXPECT_GT(counts.overflowed, counts.prefixes / 50);
  EXPECT_GT(counts.compared_after_small_k, counts.prefixes);
  std::cout << "[network obligations] " << counts.formulas << " formulas (" << counts.with_slots
            << " with slots), " << counts.prefixes << " prefixes, " << counts.violations
            << " violating; with 1 or 2 slots: " << counts.overflowed << " in overflow, "
            << counts.compared_after_small_k << " compared exactly\n";
}

// Location atoms {W.wk} become tracker variables maintained by W's edges.
void run_location_atoms(bool stacked) {
  Generator gen(777);
  int checked = 0;
  for (const char* text :
       {"G ({W.w2} -> O[0,2] p)", "G (p -> F[0,2] {W.w3})", "G ({W.w1} -> !F<=1 {W.w2})", "G H<=3 !{W.w4}"}) {
    Constraint c = ground_constraint(text);
    models::Diagnostics d;
    ObserverOptions observer_options;
    if (stacked) observer_options = {ObserverShape::chain, second_names, {}};
    ObserverSet set = compile_observers({c}, d, observer_options);
    ASSERT_FALSE(d.has_errors()) << text;
    const Observer& o = set.observers[0];
    const std::string turn = set.names.turn_variable();
    for (int wi = 0; wi < 40; ++wi) {
      TimedWord w;
      while (w.size() < 5) w = gen.word(/*integer_steps=*/true, /*max_length=*/7);  // W has w0..w4 at least
      for (std::size_t i = 0; i < w.size(); ++i) w[i].true_atoms.insert("{W.w" + std::to_string(i) + "}");
      std::vector<bool> expected = reference_verdicts(*c.formula, w);
      std::vector<StepKind> kinds;
      for (std::size_t i = 0; i < w.size(); ++i) kinds.push_back(static_cast<StepKind>(gen.pick(3)));
      models::Network n = word_automaton(w, kinds);
      models::Diagnostics cd;
      compose(n, c, set, stacked, cd);
      ASSERT_FALSE(cd.has_errors()) << cd.all().front().format();
      std::string verdict =
          o.violated_variable + (o.pending_variable.empty() ? "" : " || " + o.pending_variable);
      for (std::size_t i = 0; i < w.size(); ++i) {
        models::Query bad;
        bad.formula.text = "E<> (W.w" + std::to_string(i) + " && " + turn + " == 0 && (" + verdict + "))";
        n.queries.push_back(bad);
      }
      auto system = models::language::check_network(n, cd);
      ASSERT_FALSE(cd.has_errors()) << text << ": " << cd.all().front().format();
      auto queries = models::language::check_queries(system, n.queries, cd);
      solver::CheckOptions options;
      options.want_trace = false;
      for (std::size_t i = 0; i < w.size(); ++i) {
        bool observed =
            solver::check_query(system, queries[i], options).verdict == solver::Verdict::satisfied;
        ASSERT_EQ(observed, expected[i]) << text << ", prefix " << i + 1;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 200);
}

TEST(NetworkDifferential, LocationAtomsFollowThePlant) {
  run_location_atoms(false);
}

TEST(NetworkDifferential, LocationAtomsOfASecondObserverSetFollowThePlant) {
  run_location_atoms(true);
}

}  // namespace
}  // namespace gotiga::mtl2ta::testing
