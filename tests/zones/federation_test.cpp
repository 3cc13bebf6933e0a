// Federation operations against exact set semantics on rational points.

#include "gotiga/solver/zones/federation.hpp"

#include <gtest/gtest.h>

#include "zones/zone_test_support.hpp"

namespace gotiga::zones {
namespace {

using testing::contains;
using testing::in_zone;
using testing::is_canonical;
using testing::Point;
using testing::Q;
using testing::ZoneRandom;

constexpr int kCases = 2000;
constexpr int kPointsPerCase = 16;
constexpr int K = 4;

// Mostly dimension 1..4; every tenth case 7.
std::uint32_t dimension_for(int c) {
  return c % 10 == 9 ? 7u : static_cast<std::uint32_t>(1 + c % 4);
}

std::vector<const DBM*> members(std::initializer_list<const Federation*> feds) {
  std::vector<const DBM*> out;
  for (const Federation* f : feds) {
    for (const DBM& z : *f) out.push_back(&z);
  }
  return out;
}

void expect_well_formed(const Federation& f) {
  for (const DBM& z : f) {
    ASSERT_FALSE(z.is_empty());
    ASSERT_EQ(z.dimension(), f.dimension());
    ASSERT_TRUE(is_canonical(z));
  }
}

TEST(Federation, SubtractionOfOverlappingSquares) {
  // [0,2]² − (1,3)²: points with x <= 1 or y <= 1 inside the first square.
  DBM a = DBM::universal(3);
  a.constrain(1, 0, Bound::weak(2));
  a.constrain(2, 0, Bound::weak(2));
  DBM b = DBM::universal(3);
  b.constrain(0, 1, Bound::strict(-1));
  b.constrain(1, 0, Bound::strict(3));
  b.constrain(0, 2, Bound::strict(-1));
  b.constrain(2, 0, Bound::strict(3));
  const Federation d = subtract(a, b);
  EXPECT_EQ(d.size(), 2u);  // only the two constraints of b that cut a
  EXPECT_TRUE(contains(d, {Q(0), Q(1), Q(2)}));
  EXPECT_FALSE(contains(d, {Q(0), Q(3, 2), Q(3, 2)}));
  EXPECT_TRUE(contains(d, {Q(0), Q(2), Q(1)}));
  EXPECT_FALSE(contains(d, {Q(0), Q(2), Q(11, 10)}));
}

TEST(Federation, DimensionOne) {
  const Federation u = Federation::universal(1);
  EXPECT_TRUE((u - u).is_empty());
  EXPECT_TRUE(Federation(1).is_subset_of(u));
  EXPECT_FALSE(u.is_subset_of(Federation(1)));
  EXPECT_TRUE(predecessor_safe_delay(u, u).is_empty());
  EXPECT_TRUE(predecessor_safe_delay(u, Federation(1)).set_equals(u));
}

TEST(Federation, AddSkipsIncludedZones) {
  Federation f(2);
  DBM small = DBM::universal(2);
  small.constrain(1, 0, Bound::weak(1));
  f.add(small);
  f.add(small);
  EXPECT_EQ(f.size(), 1u);
  f.add(DBM::universal(2));
  EXPECT_EQ(f.size(), 1u);
  EXPECT_EQ(f.zones()[0], DBM::universal(2));
  f.add(DBM::empty(2));
  EXPECT_EQ(f.size(), 1u);
}

TEST(Federation, ReduceMergesAdjacentZones) {
  // [0,1] ∪ (1,2]  =  [0,2];  [0,1) ∪ (1,2] stays two zones.
  auto interval = [](Bound lower, Bound upper) {
    DBM z = DBM::universal(2);
    z.constrain(0, 1, lower);
    z.constrain(1, 0, upper);
    return z;
  };
  Federation f(2);
  f.append(interval(Bound::weak(0), Bound::weak(1)));
  f.append(interval(Bound::strict(-1), Bound::weak(2)));
  f.reduce();
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f.zones()[0], interval(Bound::weak(0), Bound::weak(2)));
  Federation g(2);
  g.append(interval(Bound::weak(0), Bound::strict(1)));
  g.append(interval(Bound::strict(-1), Bound::weak(2)));
  g.reduce();
  EXPECT_EQ(g.size(), 2u);
  // Closures apart: [0,1] ∪ [2,3] is rejected before the exact test; it stays two zones.
  Federation h(2);
  h.append(interval(Bound::weak(0), Bound::weak(1)));
  h.append(interval(Bound::weak(-2), Bound::weak(3)));
  h.reduce();
  EXPECT_EQ(h.size(), 2u);
  // Touching closures with the shared point on one side only: [0,1) ∪ [1,2] = [0,2].
  Federation k(2);
  k.append(interval(Bound::weak(0), Bound::strict(1)));
  k.append(interval(Bound::weak(-1), Bound::weak(2)));
  k.reduce();
  ASSERT_EQ(k.size(), 1u);
  EXPECT_EQ(k.zones()[0], interval(Bound::weak(0), Bound::weak(2)));
}

// Two clocks: the merge test must look at diagonal bounds and their strictness too.
TEST(Federation, ReduceMergesAcrossDiagonals) {
  auto triangle = [](Bound x_minus_y) {  // x <= 2, y <= 2, x - y ≺ c
    DBM z = DBM::universal(3);
    z.constrain(1, 0, Bound::weak(2));
    z.constrain(2, 0, Bound::weak(2));
    z.constrain(1, 2, x_minus_y);
    return z;
  };
  auto below = [&](Bound y_minus_x) {  // x <= 2, y <= 2, y - x ≺ c
    DBM z = DBM::universal(3);
    z.constrain(1, 0, Bound::weak(2));
    z.constrain(2, 0, Bound::weak(2));
    z.constrain(2, 1, y_minus_x);
    return z;
  };
  DBM square = DBM::universal(3);
  square.constrain(1, 0, Bound::weak(2));
  square.constrain(2, 0, Bound::weak(2));
  // x <= y and y < x: the two halves of the square, the diagonal in one of them.
  Federation halves(3);
  halves.append(triangle(Bound::weak(0)));
  halves.append(below(Bound::strict(0)));
  halves.reduce();
  ASSERT_EQ(halves.size(), 1u);
  EXPECT_EQ(halves.zones()[0], square);
  // x < y and y < x: the diagonal is missing, so the union is not convex.
  Federation open_halves(3);
  open_halves.append(triangle(Bound::strict(0)));
  open_halves.append(below(Bound::strict(0)));
  open_halves.reduce();
  EXPECT_EQ(open_halves.size(), 2u);
  EXPECT_FALSE(open_halves.contains(std::vector<std::int64_t>{0, 1, 1}, 1));
  // An L shape (the square minus its corner x > 1, y > 1) is not convex.
  DBM corner = square;
  corner.constrain(0, 1, Bound::strict(-1));
  corner.constrain(0, 2, Bound::strict(-1));
  Federation l_shape = subtract(square, corner);
  const std::size_t pieces = l_shape.size();
  l_shape.reduce();
  EXPECT_EQ(l_shape.size(), pieces);
  EXPECT_TRUE(l_shape.set_equals(subtract(square, corner)));
  // Equal members (a tie) leave one; the empty federation stays empty.
  Federation twice(3);
  twice.append(square);
  twice.append(square);
  twice.reduce();
  EXPECT_EQ(twice.size(), 1u);
  Federation none(3);
  none.reduce();
  EXPECT_TRUE(none.is_empty());
}

TEST(FederationProperty, UnionIntersectionSubtraction) {
  ZoneRandom random(201);
  for (int c = 0; c < kCases; ++c) {
    const std::uint32_t n = dimension_for(c);
    const Federation a = random.federation(n, K, 3);
    const Federation b = random.federation(n, K, 3);
    const Federation u = a | b;
    const Federation i = a & b;
    const Federation d = a - b;
    expect_well_formed(u);
    expect_well_formed(i);
    expect_well_formed(d);
    for (const Point& p : random.points_around(members({&a, &b, &d}), n, K + 2, kPointsPerCase)) {
      const bool in_a = contains(a, p);
      const bool in_b = contains(b, p);
      ASSERT_EQ(contains(u, p), in_a || in_b);
      ASSERT_EQ(contains(i, p), in_a && in_b);
      ASSERT_EQ(contains(d, p), in_a && !in_b);
    }
    ASSERT_EQ(a.intersects(b), !i.is_empty());
  }
}

TEST(FederationProperty, SubtractionPiecesAreDisjointAndFew) {
  ZoneRandom random(202);
  for (int c = 0; c < kCases; ++c) {
    const std::uint32_t n = dimension_for(c);
    const DBM a = random.zone(n, K);
    const DBM b = random.zone(n, K);
    const Federation d = subtract(a, b);
    ASSERT_LE(d.size(), std::max<std::size_t>(1, b.minimal_constraints().size()));
    for (std::size_t x = 0; x < d.size(); ++x) {
      for (std::size_t y = x + 1; y < d.size(); ++y) ASSERT_FALSE(d.zones()[x].intersects(d.zones()[y]));
    }
    if (!a.intersects(b)) {
      ASSERT_EQ(d.size(), a.is_empty() ? 0u : 1u);
    }
  }
}

TEST(FederationProperty, UpDownResetFree) {
  ZoneRandom random(203);
  for (int c = 0; c < kCases; ++c) {
    const std::uint32_t n = 2 + c % 3;
    const Federation f = random.federation(n, K, 3);
    Federation up(f), down(f), reset(f), freed(f);
    up.up();
    down.down();
    const auto clock = static_cast<std::uint32_t>(random.uniform(1, static_cast<int>(n) - 1));
    const int value = random.uniform(0, K);
    reset.reset(clock, value);
    freed.free(clock);
    for (Point p : random.points_around(members({&f, &up, &down, &freed}), n, K + 3, kPointsPerCase)) {
      bool in_up = false, in_down = false, in_reset = false, in_free = false;
      for (const DBM& z : f) {
        in_up |= testing::in_up(z, p);
        in_down |= testing::in_down(z, p);
        in_free |= testing::in_free(z, p, clock);
      }
      ASSERT_EQ(contains(up, p), in_up);
      ASSERT_EQ(contains(down, p), in_down);
      ASSERT_EQ(contains(freed, p), in_free);
      p[clock] = Q(value);
      for (const DBM& z : f) in_reset |= testing::in_reset(z, p, clock, value);
      ASSERT_EQ(contains(reset, p), in_reset);
    }
  }
}

TEST(FederationProperty, ReduceAndRemoveIncludedKeepTheSet) {
  ZoneRandom random(204);
  int merged = 0;
  for (int c = 0; c < kCases; ++c) {
    const std::uint32_t n = dimension_for(c);
    Federation f = random.federation(n, K, 4);
    // Add pieces of a zone so that merging has something to find.
    if (c % 2 == 0 && n > 1) {
      const DBM whole = random.zone(n, K);
      const DBM cut = random.zone(n, K);
      f.add(subtract(whole, cut));
      DBM inside(whole);
      inside.intersect(cut);
      f.append(std::move(inside));
    }
    Federation reduced(f), pruned(f);
    reduced.reduce();
    pruned.remove_included();
    expect_well_formed(reduced);
    ASSERT_LE(reduced.size(), pruned.size());
    merged += reduced.size() < pruned.size();
    ASSERT_TRUE(reduced.set_equals(f));
    ASSERT_TRUE(pruned.set_equals(f));
    for (const Point& p : random.points_around(members({&f}), n, K + 2, kPointsPerCase)) {
      ASSERT_EQ(contains(reduced, p), contains(f, p));
      ASSERT_EQ(contains(pruned, p), contains(f, p));
    }
    for (std::size_t x = 0; x < reduced.size(); ++x) {
      for (std::size_t y = 0; y < reduced.size(); ++y) {
        if (x != y) {
          ASSERT_FALSE(reduced.zones()[x].is_subset_of(reduced.zones()[y]));
        }
      }
    }
  }
  EXPECT_GT(merged, kCases / 20);
}

TEST(FederationProperty, ExactInclusionAndEquality) {
  ZoneRandom random(205);
  int subsets = 0;
  for (int c = 0; c < kCases; ++c) {
    const std::uint32_t n = dimension_for(c);
    const Federation b = random.federation(n, K, 3);
    Federation a = random.federation(n, K, 3);
    if (c % 3 == 0) a = a & b;
    if (c % 3 == 1) {
      // The same set in another shape: b's members cut into pieces.
      a = Federation(n);
      for (const DBM& z : b) {
        const DBM cut = random.zone(n, K);
        a.add(subtract(z, cut));
        DBM inside(z);
        inside.intersect(cut);
        a.append(std::move(inside));
      }
    }
    const bool subset = a.is_subset_of(b);
    subsets += subset;
    ASSERT_EQ(subset, (a - b).is_empty());
    ASSERT_EQ(a.set_equals(b), subset && b.is_subset_of(a));
    if (c % 3 == 1) {
      ASSERT_TRUE(a.set_equals(b));
    }
    if (subset) {
      for (const Point& p : random.points_around(members({&a}), n, K + 2, kPointsPerCase)) {
        if (contains(a, p)) {
          ASSERT_TRUE(contains(b, p));
        }
      }
    } else {
      for (const DBM& piece : a - b) {
        const Point p = random.point_in(piece);
        ASSERT_TRUE(contains(a, p));
        ASSERT_FALSE(contains(b, p));
      }
    }
    if (b.size() == 1) {
      ASSERT_EQ(subset, a.is_subset_of(b.zones()[0]));
    }
  }
  EXPECT_GT(subsets, kCases / 3);
}

TEST(FederationProperty, ConvexHull) {
  ZoneRandom random(206);
  for (int c = 0; c < kCases; ++c) {
    const std::uint32_t n = dimension_for(c);
    const Federation f = random.federation(n, K, 3);
    const DBM h = f.convex_hull();
    ASSERT_EQ(h.is_empty(), f.is_empty());
    ASSERT_TRUE(f.is_subset_of(h));
  }
}

}  // namespace
}  // namespace gotiga::zones
