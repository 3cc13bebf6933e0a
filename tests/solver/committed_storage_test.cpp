// E<> and A[] without storing committed states (CheckOptions::store_committed
// = false, as the closed loop's re-checks search): the same verdicts, fewer
// stored states, an end to zero-time cycles of committed states, and traces.

#include <gtest/gtest.h>

#include "solver_test_support.hpp"

#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

using namespace gotiga;
using namespace gotiga::testing;

namespace {

// P waits in N for x >= 1, then spins in the committed C, where a self-loop
// counts i modulo 70 (a zero-time cycle of 70 committed states, longer than
// the chains left unstored), and leaves to N or, at i == 68 on its second
// visit, to Bad.
std::unique_ptr<LoadedModel> spinning_model() {
  Tmpl p{"P",
         "clock x;",
         {{"N"}, {"C", "", false, true}, {"Bad"}},
         {{"N", "C", "x >= 1 && k < 2", "", "x = 0, k = k + 1"},
          {"C", "C", "", "", "i = (i + 1) % 70"},
          {"C", "N"},
          {"C", "Bad", "i == 68 && k == 2"}}};
  return load_model("int i = 0; int k = 0;", {p}, "system P;",
                    {"A[] !P.Bad", "E<> P.Bad", "A[] i < 70", "E<> P.C && i == 69 && k == 2",
                     "A[] !(P.C && i == 68 && k == 2 && P.x > 0)"});
}

// As spinning_model, but C has two zero-time self-loops (i + 1 and i + 2):
// a branching committed state, whose paths unstored would number 2^63.
std::unique_ptr<LoadedModel> branching_model() {
  Tmpl p{"P",
         "clock x;",
         {{"N"}, {"C", "", false, true}, {"Bad"}},
         {{"N", "C", "x >= 1 && k < 2", "", "x = 0, k = k + 1"},
          {"C", "C", "", "", "i = (i + 1) % 70"},
          {"C", "C", "", "", "i = (i + 2) % 70"},
          {"C", "N"},
          {"C", "Bad", "i == 68 && k == 2"}}};
  return load_model("int i = 0; int k = 0;", {p}, "system P;", {"A[] !P.Bad", "E<> P.Bad", "A[] i < 70"});
}

}  // namespace

TEST(CommittedStorage, SameVerdictsWithFewerStoredStates) {
  auto m = spinning_model();
  solver::CheckOptions unstored;
  unstored.store_committed = false;
  EXPECT_EQ(verdicts(*m), "NSSSS");
  EXPECT_EQ(verdicts(*m, unstored), "NSSSS");
  unstored.want_trace = false;
  EXPECT_EQ(verdicts(*m, unstored), "NSSSS");
  // Every state of the full search: 3 states of N (k = 0, 1, 2), 140 of C.
  unstored.want_trace = true;
  const solver::CheckResult all = check(*m, 2);
  const solver::CheckResult fewer = check(*m, 2, unstored);
  EXPECT_LT(fewer.statistics.stored, all.statistics.stored);
  EXPECT_GT(fewer.statistics.stored, 0u);
}

TEST(CommittedStorage, ACounterexampleThroughACommittedChainHasItsTrace) {
  auto m = spinning_model();
  solver::CheckOptions unstored;
  unstored.store_committed = false;
  const solver::CheckResult r = check(*m, 0, unstored);
  ASSERT_EQ(r.verdict, solver::Verdict::not_satisfied);
  ASSERT_TRUE(r.trace.has_value());
  ASSERT_FALSE(r.trace->symbolic.empty());
  const std::string last = m->system.describe_locations(r.trace->symbolic.back().state.locations);
  EXPECT_NE(last.find("Bad"), std::string::npos) << last;
  // N, C (i = 0), ..., C (i = 68), N, C, Bad: the whole unstored chain.
  EXPECT_GT(r.trace->symbolic.size(), 68u);
}

TEST(CommittedStorage, BranchingCommittedStatesAreStored) {
  auto m = branching_model();
  solver::CheckOptions unstored;
  unstored.store_committed = false;
  unstored.max_explored = 100000;  // far above the 3 x 140 + 3 states there are
  EXPECT_EQ(verdicts(*m, unstored), "NSS");
  unstored.want_trace = false;
  EXPECT_EQ(verdicts(*m, unstored), "NSS");
  const solver::CheckResult all = check(*m, 2);
  const solver::CheckResult fewer = check(*m, 2, unstored);
  EXPECT_LE(fewer.statistics.stored, all.statistics.stored);
}
