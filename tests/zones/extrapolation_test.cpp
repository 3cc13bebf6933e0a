// Extrapolation: over-approximation, membership kept below the constants, LU^+ coarser than M.

#include <gtest/gtest.h>

#include <stdexcept>

#include "gotiga/solver/zones/dbm.hpp"
#include "zones/zone_test_support.hpp"

namespace gotiga::zones {
namespace {

using testing::in_zone;
using testing::is_canonical;
using testing::Point;
using testing::Q;
using testing::ZoneRandom;

constexpr int kCases = 3000;
constexpr int K = 6;

std::vector<std::int32_t> random_constants(ZoneRandom& random, std::uint32_t n, int max) {
  std::vector<std::int32_t> m(n, 0);
  for (std::uint32_t k = 1; k < n; ++k) m[k] = random.uniform(0, max);
  return m;
}

bool within(const Point& p, const std::vector<std::int32_t>& limit) {
  for (std::size_t k = 1; k < p.size(); ++k) {
    if (p[k] > Q(limit[k])) return false;
  }
  return true;
}

TEST(Extrapolation, MaxBoundsSmallCase) {
  DBM z = DBM::universal(3);
  z.constrain(0, 1, Bound::weak(-7));  // x >= 7
  z.constrain(2, 0, Bound::weak(2));   // y <= 2
  const std::vector<std::int32_t> m{0, 3, 3};
  z.extrapolate_max_bounds(m);
  // x >= 7 becomes x > 3 ; y <= 2 stays.
  EXPECT_EQ(z.at(0, 1), Bound::strict(-3));
  EXPECT_EQ(z.at(2, 0), Bound::weak(2));
  EXPECT_THROW(z.extrapolate_max_bounds(std::vector<std::int32_t>{0, 3}), std::invalid_argument);
  EXPECT_THROW(z.extrapolate_max_bounds(std::vector<std::int32_t>{0, -1, 3}), std::invalid_argument);
}

TEST(Extrapolation, LuPlusDropsDiagonalsOfClocksAboveTheirLowerConstant) {
  // 5 <= x, x - y <= 1 with L = 3, U = 10: the diagonal's constant is below L(x), but x itself is
  // already above L(x), so Extra_LU^+ drops it; the lower bounds stay (below U).
  DBM z = DBM::universal(3);
  z.constrain(0, 1, Bound::weak(-5));
  z.constrain(1, 2, Bound::weak(1));
  const std::vector<std::int32_t> l{0, 3, 3};
  const std::vector<std::int32_t> u{0, 10, 10};
  z.extrapolate_lu_bounds(l, u);
  DBM expected = DBM::universal(3);
  expected.constrain(0, 1, Bound::weak(-5));
  expected.constrain(0, 2, Bound::weak(-4));
  EXPECT_EQ(z, expected);
}

TEST(ExtrapolationProperty, MaxBoundsOverApproximateAndKeepPointsBelowTheConstants) {
  ZoneRandom random(401);
  int changed = 0;
  for (int c = 0; c < kCases; ++c) {
    const std::uint32_t n = 1 + static_cast<std::uint32_t>(c % 5);
    const DBM z = random.zone(n, K);
    const auto m = random_constants(random, n, K);
    DBM e(z);
    e.extrapolate_max_bounds(m);
    ASSERT_TRUE(is_canonical(e));
    ASSERT_TRUE(z.is_subset_of(e));
    changed += !(e == z);
    DBM again(e);
    again.extrapolate_max_bounds(m);
    ASSERT_EQ(again, e);  // idempotent
    for (const Point& p : random.points_around({&z, &e}, n, K + 3, 16)) {
      if (within(p, m)) {
        ASSERT_EQ(in_zone(e, p), in_zone(z, p));
      }
    }
  }
  EXPECT_GT(changed, kCases / 5);
}

TEST(ExtrapolationProperty, LuPlusIsCoarserAndKeepsPointsBelowTheConstants) {
  ZoneRandom random(402);
  for (int c = 0; c < kCases; ++c) {
    const std::uint32_t n = 1 + static_cast<std::uint32_t>(c % 5);
    const DBM z = random.zone(n, K);
    const auto lower = random_constants(random, n, K);
    const auto upper = random_constants(random, n, K);
    std::vector<std::int32_t> low_end(n, 0);
    std::vector<std::int32_t> high_end(n, 0);
    for (std::uint32_t k = 1; k < n; ++k) {
      low_end[k] = std::min(lower[k], upper[k]);
      high_end[k] = std::max(lower[k], upper[k]);
    }
    DBM lu(z);
    lu.extrapolate_lu_bounds(lower, upper);
    ASSERT_TRUE(is_canonical(lu));
    ASSERT_TRUE(z.is_subset_of(lu));
    // With L = U = M the LU^+ abstraction contains Extra_M.
    DBM m_version(z);
    m_version.extrapolate_max_bounds(high_end);
    DBM lu_same(z);
    lu_same.extrapolate_lu_bounds(high_end, high_end);
    ASSERT_TRUE(m_version.is_subset_of(lu_same));
    for (const Point& p : random.points_around({&z, &lu}, n, K + 3, 16)) {
      if (within(p, low_end)) {
        ASSERT_EQ(in_zone(lu, p), in_zone(z, p));
      }
    }
  }
}

}  // namespace
}  // namespace gotiga::zones
