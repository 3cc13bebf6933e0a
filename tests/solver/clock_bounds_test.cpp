// Extrapolation bounds: Extra_LU+ / Extra_M with −∞ bounds in the DBM, and
// the per-location static analysis (−∞ where a clock is not compared before
// its next reset) as seen through verification answers and zone counts.

#include <gtest/gtest.h>

#include "gotiga/solver/semantics/zone_graph.hpp"
#include "gotiga/solver/zones/dbm.hpp"
#include "solver_test_support.hpp"
#include "zones/zone_test_support.hpp"

// The models below are aggregates with most fields left empty on purpose.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

using namespace gotiga;
using namespace gotiga::testing;
using zones::Bound;
using zones::DBM;
using zones::testing::is_canonical;
using zones::testing::ZoneRandom;

namespace {

constexpr std::int32_t minus_infinity = DBM::minus_infinity_bound;

solver::CheckOptions with_bounds(solver::Extrapolation e, bool local) {
  solver::CheckOptions o;
  o.extrapolation = e;
  o.local_bounds = local;
  return o;
}

// Fischer's protocol as in bench/solver/gen_families.py (k = 2).
std::unique_ptr<LoadedModel> fischer(int n, const std::vector<std::string>& queries) {
  Tmpl p{"P",
         "clock x;\nconst int k = 2;",
         {{"A"}, {"req", "x <= k"}, {"wait"}, {"cs"}},
         {{"A", "req", "id == 0", "", "x = 0"},
          {"req", "wait", "x <= k", "", "x = 0, id = pid"},
          {"wait", "req", "id == 0", "", "x = 0"},
          {"wait", "cs", "x > k && id == pid"},
          {"cs", "A", "", "", "id = 0"}},
         "const id_t pid"};
  return load_model("const int N = " + std::to_string(n) + ";\ntypedef int[1,N] id_t;\nint[0,N] id = 0;", {p},
                    "system P;", queries);
}

}  // namespace

TEST(MinusInfinityBounds, LuWithBothBoundsMinusInfinityFreesTheClock) {
  // 5 <= x <= 8, y <= 3, x - y <= 6.
  DBM z = DBM::universal(3);
  z.constrain(0, 1, Bound::weak(-5));
  z.constrain(1, 0, Bound::weak(8));
  z.constrain(2, 0, Bound::weak(3));
  z.constrain(1, 2, Bound::weak(6));
  DBM lu(z);
  lu.extrapolate_lu_bounds(std::vector<std::int32_t>{0, minus_infinity, 10},
                           std::vector<std::int32_t>{0, minus_infinity, 10});
  DBM freed(z);
  freed.free(1);
  EXPECT_EQ(lu, freed);
  DBM m(z);
  m.extrapolate_max_bounds(std::vector<std::int32_t>{0, minus_infinity, 10});
  EXPECT_EQ(m, freed);
}

TEST(MinusInfinityBounds, OnlyTheUpperBoundMinusInfinityDropsTheLowerBoundsOfTheClock) {
  // 5 <= x <= 8, y <= 3 (so x - y >= 2). U(x) = −∞, L(x) = 10: x's upper bound (8 <= L) stays,
  // its lower bound and every x_i - x bound go.
  DBM z = DBM::universal(3);
  z.constrain(0, 1, Bound::weak(-5));
  z.constrain(1, 0, Bound::weak(8));
  z.constrain(2, 0, Bound::weak(3));
  DBM lu(z);
  lu.extrapolate_lu_bounds(std::vector<std::int32_t>{0, 10, 10},
                           std::vector<std::int32_t>{0, minus_infinity, 10});
  DBM expected = DBM::universal(3);
  expected.constrain(1, 0, Bound::weak(8));
  expected.constrain(2, 0, Bound::weak(3));
  EXPECT_EQ(lu, expected);
  // L(x) = −∞ instead: x's row goes (no upper bound, no x - y bound); its lower bound stays.
  DBM lu2(z);
  lu2.extrapolate_lu_bounds(std::vector<std::int32_t>{0, minus_infinity, 10},
                            std::vector<std::int32_t>{0, 10, 10});
  DBM expected2 = DBM::universal(3);
  expected2.constrain(0, 1, Bound::weak(-5));
  expected2.constrain(2, 0, Bound::weak(3));
  EXPECT_EQ(lu2, expected2);
}

TEST(MinusInfinityBounds, OtherNegativeConstantsAreRefused) {
  DBM z = DBM::universal(2);
  EXPECT_THROW(z.extrapolate_lu_bounds(std::vector<std::int32_t>{0, -1}, std::vector<std::int32_t>{0, 0}),
               std::invalid_argument);
  EXPECT_THROW(z.extrapolate_max_bounds(std::vector<std::int32_t>{0, -5}), std::invalid_argument);
}

TEST(MinusInfinityBoundsProperty, CoarserThanZeroBoundsAndIndependentOfTheIgnoredClocks) {
  ZoneRandom random(5150);
  int freed_clocks = 0;
  for (int c = 0; c < 3000; ++c) {
    const std::uint32_t n = 2 + static_cast<std::uint32_t>(c % 4);
    const DBM z = random.zone(n, 6);
    std::vector<std::int32_t> lower(n, 0), upper(n, 0), lower0(n, 0), upper0(n, 0);
    for (std::uint32_t k = 1; k < n; ++k) {
      lower0[k] = random.uniform(0, 6);
      upper0[k] = random.uniform(0, 6);
      lower[k] = random.uniform(0, 3) == 0 ? minus_infinity : lower0[k];
      upper[k] = random.uniform(0, 3) == 0 ? minus_infinity : upper0[k];
      if (lower[k] == minus_infinity) lower0[k] = 0;
      if (upper[k] == minus_infinity) upper0[k] = 0;
    }
    DBM lu(z);
    lu.extrapolate_lu_bounds(lower, upper);
    ASSERT_TRUE(is_canonical(lu));
    ASSERT_TRUE(z.is_subset_of(lu));
    DBM lu0(z);
    lu0.extrapolate_lu_bounds(lower0, upper0);  // −∞ read as 0
    ASSERT_TRUE(lu0.is_subset_of(lu));
    for (std::uint32_t k = 1; k < n; ++k) {
      if (lower[k] != minus_infinity || upper[k] != minus_infinity) continue;
      DBM f(lu);
      f.free(k);
      ASSERT_EQ(f, lu) << "clock " << k << " with L = U = −∞ must be free";
      ++freed_clocks;
    }
    std::vector<std::int32_t> m(n, 0);
    for (std::uint32_t k = 1; k < n; ++k) m[k] = std::max(lower[k], upper[k]);
    DBM em(z);
    em.extrapolate_max_bounds(m);
    ASSERT_TRUE(is_canonical(em));
    ASSERT_TRUE(z.is_subset_of(em));
    ASSERT_TRUE(em.is_subset_of(lu));
  }
  EXPECT_GT(freed_clocks, 300);
}

TEST(LocalClockBounds, InactiveClocksShrinkFischerAndKeepItsAnswers) {
  auto m = fischer(4, {"E<> P(1).cs && P(2).cs", "A[] not (P(1).cs && P(3).cs)", "E<> P(4).cs"});
  const auto lu = solver::Extrapolation::lu_bounds;
  const auto local = check(*m, 0, with_bounds(lu, true));
  const auto global = check(*m, 0, with_bounds(lu, false));
  EXPECT_EQ(verdict_letter(local), "N");
  EXPECT_EQ(verdict_letter(global), "N");
  // TChecker's covering reachability (tck-reach -a covreach, ExtraLU+ with local bounds) stores
  // 220 zones for this model; global bounds store many more.
  EXPECT_LE(local.statistics.stored, 220u);
  EXPECT_GT(global.statistics.stored, 2 * local.statistics.stored);
  for (bool l : {true, false})
    for (auto e : {solver::Extrapolation::lu_bounds, solver::Extrapolation::max_bounds})
      EXPECT_EQ(verdicts(*m, with_bounds(e, l)), "NSS") << "local " << l;
}

TEST(LocalClockBounds, ComparisonAfterAPathWithoutResetKeepsTheClock) {
  // B -> C resets y, not x; C compares x again: x must stay active in B and C.
  Tmpl p{"P",
         "clock x, y;",
         {{"A"}, {"B"}, {"C"}, {"D"}},
         {{"A", "B", "", "", "x = 0"}, {"B", "C", "x >= 5", "", "y = 0"}, {"C", "D", "x < 3"}}};
  auto m = load_model("", {p}, "system P;", {"E<> P.D", "E<> P.C", "A[] P.C imply P.x >= 5"});
  for (bool l : {true, false})
    for (auto e : {solver::Extrapolation::lu_bounds, solver::Extrapolation::max_bounds})
      EXPECT_EQ(verdicts(*m, with_bounds(e, l)), "NSS") << "local " << l;
}

TEST(LocalClockBounds, ASharedClockKeepsTheBoundsOfEveryProcess) {
  // P resets the global clock x once and never compares it; Q compares it later. Q's bounds must
  // count in P's location B (P's own analysis gives −∞ there).
  Tmpl p{"P", "", {{"A", "", false, true}, {"B"}}, {{"A", "B", "", "", "x = 0"}}};
  Tmpl q{"Q", "", {{"Q0"}, {"Q1"}, {"Q2"}}, {{"Q0", "Q1", "x >= 5"}, {"Q1", "Q2", "x < 3"}}};
  auto m =
      load_model("clock x;", {p, q}, "system P, Q;", {"E<> Q.Q2", "E<> Q.Q1 && P.B", "E<> P.A && x > 0"});
  for (bool l : {true, false})
    for (auto e : {solver::Extrapolation::lu_bounds, solver::Extrapolation::max_bounds})
      EXPECT_EQ(verdicts(*m, with_bounds(e, l)), "NSN") << "local " << l;
}

TEST(LocalClockBounds, QueryConstantsCountWhereTheModelComparesNothing) {
  // In C neither clock is compared by the model (−∞ bounds, both freed), but the query compares
  // them: x - y = 3 holds in C, so y > 1 && x < 4 is unreachable.
  Tmpl p{"P",
         "clock x, y;",
         {{"A"}, {"B"}, {"C"}},
         {{"A", "B", "", "", "x = 0"}, {"B", "C", "x == 3", "", "y = 0"}}};
  auto m = load_model(
      "", {p}, "system P;",
      {"E<> P.C && P.y > 1 && P.x < 4", "E<> P.C && P.y > 1 && P.x < 5", "A[] P.C imply P.x >= 3"});
  for (bool l : {true, false})
    for (auto e : {solver::Extrapolation::lu_bounds, solver::Extrapolation::max_bounds})
      EXPECT_EQ(verdicts(*m, with_bounds(e, l)), "NSS") << "local " << l;
}

TEST(LocalClockBounds, BroadcastReceiverGuardCountsBothWays) {
  // R's guard y <= 2 is also used negated (R stays behind when y > 2): a lower bound of y. Counted
  // only as an upper bound (L(y) = −∞), y's upper bounds (y - x <= 0) would be forgotten and R
  // could stay behind although y = x <= 2 at the broadcast.
  Tmpl s{"S", "clock x;", {{"s0"}, {"s1"}}, {{"s0", "s1", "x >= 1 && x <= 2", "b!"}}};
  Tmpl r{"R", "clock y;", {{"r0"}, {"r1"}}, {{"r0", "r1", "y <= 2", "b?"}}};
  auto m = load_model("broadcast chan b;", {s, r}, "system S, R;", {"E<> S.s1 && R.r1", "E<> S.s1 && R.r0"});
  for (bool l : {true, false})
    for (auto e : {solver::Extrapolation::lu_bounds, solver::Extrapolation::max_bounds})
      EXPECT_EQ(verdicts(*m, with_bounds(e, l)), "SN") << "local " << l;
}

namespace {
// CSMA/CD as in bench/solver/gen_families.py (TChecker's csmacd): the stations receive busy? and
// cd[id]? on binary channels with upper-bound guards only.
std::unique_ptr<LoadedModel> csma(int n, const std::vector<std::string>& queries) {
  Tmpl bus{"Bus",
           "clock y;",
           {{"Idle"}, {"Active"}, {"Collision", "y < SIGMA"}, {"Loop", "", false, true}},
           {{"Idle", "Active", "", "begin?", "y = 0"},
            {"Active", "Collision", "y < SIGMA", "begin?", "y = 0"},
            {"Active", "Active", "y >= SIGMA", "busy!"},
            {"Active", "Idle", "", "end?", "y = 0"},
            {"Collision", "Loop", "y < SIGMA", "", "j = 1"},
            {"Loop", "Idle", "j == N + 1 && y < SIGMA", "", "y = 0, j = 1"},
            {"Loop", "Loop", "j <= N", "cd[j]!", "j = j + 1"}}};
  Tmpl station{"Station",
               "clock x;",
               {{"Wait"}, {"Start", "x <= LAMBDA"}, {"Retry", "x < 2 * SIGMA"}},
               {{"Wait", "Start", "", "begin!", "x = 0"},
                {"Wait", "Retry", "", "busy?", "x = 0"},
                {"Wait", "Wait", "", "cd[id]?", "x = 0"},
                {"Wait", "Retry", "", "cd[id]?", "x = 0"},
                {"Start", "Wait", "x == LAMBDA", "end!", "x = 0"},
                {"Start", "Retry", "x < SIGMA", "cd[id]?", "x = 0"},
                {"Retry", "Start", "x < 2 * SIGMA", "begin!", "x = 0"},
                {"Retry", "Retry", "x < 2 * SIGMA", "busy?", "x = 0"},
                {"Retry", "Retry", "x < 2 * SIGMA", "cd[id]?", "x = 0"}},
               "const id_t id"};
  return load_model("const int N = " + std::to_string(n) +
                        ";\nconst int LAMBDA = 808;\nconst int SIGMA = 26;\ntypedef int[1,N] id_t;\n"
                        "chan begin, busy, end;\nchan cd[N + 1];\nint[1,N+1] j = 1;",
                    {bus, station}, "system Bus, Station;", queries);
}
}  // namespace

TEST(LocalClockBounds, BinaryReceiverGuardIsOnlyAnUpperBound) {
  // Only a broadcast receiver's guard is ever used negated. A station waiting in Retry compares x
  // only from above (x < 2 * SIGMA), so L(x) = −∞ there and Extra_LU+ forgets x's upper bounds.
  auto m =
      csma(3, {"E<> false", "E<> Bus.Collision", "E<> Bus.Active && Station(1).Start && Station(2).Start",
               "E<> Bus.Idle && Station(1).Retry && Station(2).Retry && Station(3).Retry",
               "A[] Station(1).Retry imply Station(1).x < 52"});
  const auto whole = check(*m, 0, with_bounds(solver::Extrapolation::lu_bounds, true));
  // TChecker's covering reachability (tck-reach -a covreach) stores 70 zones for this model.
  EXPECT_EQ(whole.statistics.stored, 70u);
  for (bool l : {true, false})
    for (auto e : {solver::Extrapolation::lu_bounds, solver::Extrapolation::max_bounds})
      EXPECT_EQ(verdicts(*m, with_bounds(e, l)), "NSNSS") << "local " << l;
}
