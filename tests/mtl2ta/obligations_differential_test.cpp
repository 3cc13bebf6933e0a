// Bounded-obligation observers (window operators under G and timed past
// operators whose interval excludes 0) against the reference evaluator on
// random formulas and words, for every prefix: with enough slots for every
// position of the word they must never overflow and agree exactly; with 1 or
// 2 slots they overflow often, and (a) before the overflow they agree
// exactly, (b) the overflow is sticky and counts as a violation, so the
// observer is never more optimistic than the evaluator.
#include <gtest/gtest.h>

#include "formula_generator.hpp"
#include "test_support.hpp"

namespace gotiga::mtl2ta::testing {
namespace {

std::string trace_of(const TimedWord& word, std::size_t last) {
  std::string trace;
  for (std::size_t j = 0; j <= last; ++j) {
    trace += std::string("  @") + word[j].time.to_string() + " {";
    for (const auto& a : word[j].true_atoms) trace += a + " ";
    trace += "}\n";
  }
  return trace;
}

struct Counts {
  int formulas = 0, windowed = 0, prefixes = 0, violations = 0, overflowed = 0, exact_after_overflow_free = 0;
};

void run_obligation_differential(ObserverShape shape, std::uint64_t seed, int count, Counts& counts,
                                 bool nested = false) {
  Generator gen(static_cast<unsigned>(seed));
  gen.windows = true;
  gen.nested_windows = nested;
  constexpr int max_length = 9;
  for (int k = 0; k < count; ++k) {
    const std::string text = gen.top(2);
    const Constraint c = ground_constraint(text);
    std::vector<Observer> observers;  // slots: enough for every position, 1, 2
    for (int slots : {max_length + 1, 1, 2}) {
      ObserverOptions options;
      options.shape = shape;
      options.obligations = slots;
      models::Diagnostics d;
      ObserverSet set = compile_observers({c}, d, options);
      ASSERT_FALSE(d.has_errors()) << text << "\n" << d.all().front().format();
      observers.push_back(set.observers.at(0));
    }
    ++counts.formulas;
    counts.windowed += !observers[0].overflow_variable.empty();
    for (int w = 0; w < 8; ++w) {
      const TimedWord word = gen.word(false, max_length);
      const std::vector<bool> expected = reference_verdicts(*c.formula, word);
      for (std::size_t o = 0; o < observers.size(); ++o) {
        ObserverRunner run(observers[o], 1);
        bool overflowed = false;
        for (std::size_t i = 0; i < word.size(); ++i) {
          try {
            run.step(word[i].time, valuation_of(word[i], {}, observers[o].atoms));
          } catch (const std::exception& e) {
            FAIL() << text << " (" << observers[o].obligation_slots << " slots): " << e.what();
          }
          const bool in_overflow = run.location() == "overflow";
          ASSERT_TRUE(!overflowed || in_overflow) << text << ": left the overflow sink\n"
                                                  << trace_of(word, i);
          overflowed = in_overflow;
          if (o == 0) {
            ++counts.prefixes;
            counts.violations += expected[i];
            ASSERT_FALSE(in_overflow) << text << ": overflow with a slot per position\n" << trace_of(word, i);
          }
          if (in_overflow) {
            ++counts.overflowed;
            ASSERT_TRUE(run.violated()) << text << ": overflow must set the violated variable";
            ASSERT_TRUE(run.verdict_violation()) << text;
          } else {
            counts.exact_after_overflow_free += o > 0;
            ASSERT_EQ(run.verdict_violation(), expected[i])
                << "formula " << text << " with " << observers[o].obligation_slots
                << " slots, no overflow, prefix of length " << i + 1 << ": evaluator says "
                << (expected[i] ? "violated" : "satisfied") << "\n"
                << trace_of(word, i);
          }
        }
      }
    }
  }
}

void expect_substantial(const Counts& c, const char* what) {
  EXPECT_GT(c.windowed, c.formulas / 3);
  EXPECT_GT(c.violations, c.prefixes / 10);
  EXPECT_LT(c.violations, c.prefixes * 9 / 10);
  EXPECT_GT(c.overflowed, c.prefixes / 50);            // small K overflows often enough to be tested
  EXPECT_GT(c.exact_after_overflow_free, c.prefixes);  // and is compared exactly on most prefixes
  std::cout << "[" << what << "] " << c.formulas << " formulas (" << c.windowed << " with slots), "
            << c.prefixes << " prefixes, " << c.violations
            << " violating; with 1 or 2 slots: " << c.overflowed << " prefixes in overflow, "
            << c.exact_after_overflow_free << " compared exactly\n";
}

TEST(ObligationDifferential, WindowObserversAgreeWithTheEvaluatorUntilTheyOverflow) {
  Counts counts;
  run_obligation_differential(ObserverShape::collapsed, 20270117, 800, counts);
  expect_substantial(counts, "obligations");
}

TEST(ObligationDifferential, ChainedWindowObserversAgreeWithTheEvaluatorUntilTheyOverflow) {
  Counts counts;
  run_obligation_differential(ObserverShape::chain, 20270118, 250, counts);
  expect_substantial(counts, "obligations, chain");
}

// Windows nested in windows: the argument of a window operator is a windowed
// past formula, windowed G over windowed responses (docs/observers.md,
// "Nesting").
TEST(ObligationDifferential, NestedWindowObserversAgreeWithTheEvaluatorUntilTheyOverflow) {
  Counts counts;
  run_obligation_differential(ObserverShape::collapsed, 20270119, 500, counts, true);
  expect_substantial(counts, "nested windows");
}

TEST(ObligationDifferential, ChainedNestedWindowObserversAgreeWithTheEvaluatorUntilTheyOverflow) {
  Counts counts;
  run_obligation_differential(ObserverShape::chain, 20270120, 150, counts, true);
  expect_substantial(counts, "nested windows, chain");
}

}  // namespace
}  // namespace gotiga::mtl2ta::testing
