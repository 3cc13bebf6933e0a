// Pred_t(G, B) against the definition, with an exact oracle on rational points.

#include <gtest/gtest.h>

#include "gotiga/solver/zones/federation.hpp"
#include "zones/zone_test_support.hpp"

namespace gotiga::zones {
namespace {

using testing::contains;
using testing::Point;
using testing::Q;
using testing::ZoneRandom;

DBM interval(Bound lower, Bound upper) {  // one clock: -lower ≺ x ≺ upper, written as DBM bounds
  DBM z = DBM::universal(2);
  z.constrain(0, 1, lower);
  z.constrain(1, 0, upper);
  return z;
}

Point at(Q x) {
  return {Q(0), x};
}

TEST(PredT, EnvironmentWinsTies) {
  const DBM one = interval(Bound::weak(-1), Bound::weak(1));  // x == 1
  EXPECT_TRUE(predecessor_safe_delay(Federation(one), one).is_empty());
  // G: x <= 1, B: x >= 1  →  x < 1 (at x == 1 both hold; the environment wins).
  const Federation p = predecessor_safe_delay(Federation(interval(Bound::le_zero(), Bound::weak(1))),
                                              interval(Bound::weak(-1), Bound::infinity()));
  EXPECT_TRUE(contains(p, at(Q(99, 100))));
  EXPECT_FALSE(contains(p, at(Q(1))));
  EXPECT_TRUE(p.set_equals(Federation(interval(Bound::le_zero(), Bound::strict(1)))));
  // G: x >= 1, B: x > 1  →  x <= 1 (reaching x == 1 never touches B).
  const Federation q = predecessor_safe_delay(Federation(interval(Bound::weak(-1), Bound::infinity())),
                                              interval(Bound::strict(-1), Bound::infinity()));
  EXPECT_TRUE(q.set_equals(Federation(interval(Bound::le_zero(), Bound::weak(1)))));
}

TEST(PredT, BadZoneOnTheWayBlocks) {
  // G: x == 2. B: 1 < x < 2 leaves only x == 2 itself; B: x == 1 (a single instant) blocks x <= 1.
  const Federation g(interval(Bound::weak(-2), Bound::weak(2)));
  EXPECT_TRUE(predecessor_safe_delay(g, interval(Bound::strict(-1), Bound::strict(2))).set_equals(g));
  const Federation p = predecessor_safe_delay(g, interval(Bound::weak(-1), Bound::weak(1)));
  EXPECT_TRUE(p.set_equals(Federation(interval(Bound::strict(-1), Bound::weak(2)))));
  EXPECT_TRUE(predecessor_safe_delay(g, Federation(2))
                  .set_equals(Federation(interval(Bound::le_zero(), Bound::weak(2)))));
}

TEST(PredT, SeveralBadZonesMustAllBeAvoided) {
  // G: x >= 5; B1: x == 1, B2: x == 3. From x < 1 both block; from 1 < x < 3, B2 blocks.
  const Federation g(interval(Bound::weak(-5), Bound::infinity()));
  Federation b(2);
  b.append(interval(Bound::weak(-1), Bound::weak(1)));
  b.append(interval(Bound::weak(-3), Bound::weak(3)));
  const Federation p = predecessor_safe_delay(g, b);
  EXPECT_TRUE(p.set_equals(Federation(interval(Bound::strict(-3), Bound::infinity()))));
}

// Random G and B federations; membership of random rational points in `predecessor(G, B)` is
// compared with the exact `oracle`; `also(G, B, P)` adds checks of its own. At least
// `min_blocked_share` of the cases must have B remove something from G's past.
template <typename Predecessor, typename Oracle, typename Also>
void check_random_predecessor(std::uint64_t seed, int cases, std::uint32_t min_dim, std::uint32_t max_dim,
                              int max_good, int max_bad, Predecessor predecessor, Oracle oracle, Also also,
                              int min_blocked_share) {
  ZoneRandom random(seed);
  constexpr int K = 4;
  int nonempty = 0;
  int blocked_somewhere = 0;
  for (int c = 0; c < cases; ++c) {
    const std::uint32_t n = min_dim + static_cast<std::uint32_t>(c) % (max_dim - min_dim + 1);
    const Federation good = random.federation(n, K, max_good);
    const Federation bad = random.federation(n, K, max_bad);
    const Federation p = predecessor(good, bad);
    nonempty += !p.is_empty();
    also(random, good, bad, p, c);
    Federation good_down(good);
    good_down.down();
    ASSERT_TRUE(p.is_subset_of(good_down));
    blocked_somewhere += !good_down.is_subset_of(p);
    std::vector<const DBM*> around;
    for (const DBM& z : good) around.push_back(&z);
    for (const DBM& z : bad) around.push_back(&z);
    for (const DBM& z : good_down) around.push_back(&z);
    for (const DBM& z : p) around.push_back(&z);
    for (const Point& x : random.points_around(around, n, K + 2, 16)) {
      ASSERT_EQ(contains(p, x), oracle(good, bad, x)) << "case " << c;
    }
  }
  EXPECT_GT(nonempty, cases / 3);
  EXPECT_GT(blocked_somewhere, cases / min_blocked_share);
}

// Pred_t against testing::in_pred_t; the `within` variant equals cutting afterwards.
void check_random_pred_t(std::uint64_t seed, int cases, std::uint32_t min_dim, std::uint32_t max_dim,
                         int max_good, int max_bad) {
  auto within_variant = [](ZoneRandom& random, const Federation& good, const Federation& bad,
                           const Federation& p, int c) {
    const DBM within = random.zone(good.dimension(), 4);
    const Federation restricted = predecessor_safe_delay(good, bad, within);
    ASSERT_TRUE(restricted.set_equals(p & Federation(within))) << "case " << c;
  };
  check_random_predecessor(
      seed, cases, min_dim, max_dim, max_good, max_bad,
      [](const Federation& g, const Federation& b) { return predecessor_safe_delay(g, b); },
      testing::in_pred_t, within_variant, 10);
}

// The environment's predecessor against testing::in_pred_environment; it blocks less than Pred_t
// (ties go to the environment both ways), so convex escapes block less often.
void check_random_pred_environment(std::uint64_t seed, int cases, std::uint32_t min_dim,
                                   std::uint32_t max_dim, int max_good, int max_escape) {
  auto contains_pred_t = [](ZoneRandom&, const Federation& good, const Federation& escape,
                            const Federation& p, int c) {
    ASSERT_TRUE(predecessor_safe_delay(good, escape).is_subset_of(p)) << "case " << c;
  };
  check_random_predecessor(
      seed, cases, min_dim, max_dim, max_good, max_escape,
      [](const Federation& g, const Federation& e) { return predecessor_delay_environment(g, e); },
      testing::in_pred_environment, contains_pred_t, 40);
}

TEST(PredTProperty, ConvexGoodConvexBad) {
  check_random_pred_t(301, 3000, 1, 4, 1, 1);
}
TEST(PredTProperty, UnionsOfGoodAndBad) {
  check_random_pred_t(302, 3000, 2, 4, 3, 3);
}
TEST(PredTProperty, ManyBadZones) {
  check_random_pred_t(303, 1500, 2, 3, 2, 5);
}
TEST(PredTProperty, LargerDimensions) {
  check_random_pred_t(304, 500, 5, 6, 2, 2);
}

// The game solver cuts G and B to the future of its zone within the (convex) invariant before
// Pred_t (Arena::timed_predecessor): on the zone nothing changes, since every delay path from it
// stays there. Checked exactly (set equality) and against the oracle on points.
TEST(PredTProperty, CuttingToTheZonesFutureIsExact) {
  ZoneRandom random(305);
  constexpr int K = 4;
  int cut_bad = 0;
  for (int c = 0; c < 1500; ++c) {
    const std::uint32_t n = 2 + static_cast<std::uint32_t>(c) % 4;
    const Federation good = random.federation(n, K, 3);
    const Federation bad = random.federation(n, K, 4);
    DBM zone = random.zone(n, K);
    const DBM invariant = c % 3 == 0 ? DBM::universal(n) : random.zone(n, K);
    if (!zone.intersect(invariant)) continue;
    DBM future(zone);
    future.up();
    ASSERT_TRUE(future.intersect(invariant));
    const Federation cut = predecessor_safe_delay(good & Federation(future), bad & Federation(future), zone);
    const Federation whole = predecessor_safe_delay(good & Federation(invariant), bad) & Federation(zone);
    ASSERT_TRUE(cut.set_equals(whole)) << "case " << c;
    cut_bad += !bad.is_subset_of(Federation(future));
    std::vector<const DBM*> around{&zone, &future};
    for (const DBM& z : good) around.push_back(&z);
    for (const DBM& z : bad) around.push_back(&z);
    for (const Point& x : random.points_around(around, n, K + 2, 16)) {
      const bool expected =
          testing::in_zone(zone, x) && testing::in_pred_t(good & Federation(invariant), bad, x);
      ASSERT_EQ(contains(cut, x), expected) << "case " << c;
    }
  }
  EXPECT_GT(cut_bad, 300);
}

TEST(PredEnvironment, EscapeAtTheArrivalInstantDoesNotBlock) {
  // good: x = 2; escape: x >= 2 (the controller could escape exactly when the environment arrives).
  const Federation good(interval(Bound::weak(-2), Bound::weak(2)));
  const Federation escape(interval(Bound::weak(-2), Bound::infinity()));
  const Federation p = predecessor_delay_environment(good, escape);
  EXPECT_TRUE(contains(p, at(Q(1))));
  EXPECT_TRUE(contains(p, at(Q(2))));
  // An escape strictly before the arrival blocks: escape at x = 1.
  const Federation early(interval(Bound::weak(-1), Bound::weak(1)));
  const Federation q = predecessor_delay_environment(good, early);
  EXPECT_FALSE(contains(q, at(Q(0))));
  EXPECT_TRUE(contains(q, at(Q(3, 2))));
}

TEST(PredEnvironmentProperty, ConvexGoodConvexEscape) {
  check_random_pred_environment(311, 3000, 1, 4, 1, 1);
}
TEST(PredEnvironmentProperty, UnionsOfGoodAndEscape) {
  check_random_pred_environment(312, 3000, 2, 4, 3, 3);
}
TEST(PredEnvironmentProperty, ManyEscapeZones) {
  check_random_pred_environment(313, 1500, 2, 3, 2, 5);
}

}  // namespace
}  // namespace gotiga::zones
