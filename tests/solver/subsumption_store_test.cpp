// The passed list shared by the searches: insert unless covered, the zones a
// new one covers, insertion order of the live zones.

#include "semantics/subsumption_store.hpp"

#include <gtest/gtest.h>

#include <deque>

namespace gotiga {
namespace {

using zones::Bound;
using zones::DBM;

// 0 <= x <= upper (one clock), x >= lower.
DBM interval(std::int32_t lower, std::int32_t upper) {
  DBM zone = DBM::universal(2);
  zone.constrain(1, 0, Bound::weak(upper));
  zone.constrain(0, 1, Bound::weak(-lower));
  return zone;
}

struct Fixture {
  std::deque<DBM> zones;
  std::deque<std::uint32_t> links;
  struct Nodes {
    Fixture* f;
    const DBM& zone(std::uint32_t k) const { return f->zones[k]; }
    std::uint32_t& next(std::uint32_t k) { return f->links[k]; }
  };
  solver::SubsumptionStore<Nodes> store;
  explicit Fixture(bool remove_covered) : store(Nodes{this}, remove_covered) {}
  // Inserts `zone` into discrete state d; returns the covering id or none.
  std::uint32_t insert(solver::DiscreteId d, DBM zone) {
    const auto id = static_cast<std::uint32_t>(zones.size());
    const std::uint32_t covering = store.insert(d, zone, id);
    if (covering == store.none) {
      zones.push_back(std::move(zone));
      links.push_back(store.none);
    }
    return covering;
  }
  std::vector<std::uint32_t> live(solver::DiscreteId d) {
    std::vector<std::uint32_t> out;
    store.for_each_live(d, [&](std::uint32_t k) { out.push_back(k); });
    return out;
  }
};

TEST(SubsumptionStore, IncludedAndEqualZonesAreCoveredAndChangeNothing) {
  Fixture f(true);
  EXPECT_EQ(f.insert(3, interval(0, 5)), f.store.none);
  EXPECT_EQ(f.insert(3, interval(1, 4)), 0u);  // strictly included
  EXPECT_EQ(f.insert(3, interval(0, 5)), 0u);  // equal
  EXPECT_EQ(f.store.live(), 1u);
  EXPECT_EQ(f.store.discrete_states(), 1u);
  // Another discrete state is apart: the same zone is new there.
  EXPECT_EQ(f.insert(1, interval(1, 4)), f.store.none);
  EXPECT_EQ(f.store.discrete_states(), 2u);
  EXPECT_EQ(f.live(0), std::vector<std::uint32_t>{});
}

TEST(SubsumptionStore, ALargerZoneRemovesTheZonesItIncludesAndKeepsTheOrder) {
  Fixture f(true);
  f.insert(0, interval(0, 1));  // id 0
  f.insert(0, interval(5, 6));  // id 1, incomparable
  f.insert(0, interval(2, 3));  // id 2
  EXPECT_EQ(f.live(0), (std::vector<std::uint32_t>{0, 1, 2}));
  // [0, 3] includes ids 0 and 2 (the first and the last), not id 1.
  EXPECT_EQ(f.insert(0, interval(0, 3)), f.store.none);  // id 3
  EXPECT_EQ(f.store.covered(), (std::vector<std::uint32_t>{0, 2}));
  EXPECT_EQ(f.live(0), (std::vector<std::uint32_t>{1, 3}));
  EXPECT_EQ(f.store.live(), 2u);
  // The tail moved back to id 1 and then forward to 3: appending still works.
  EXPECT_EQ(f.insert(0, interval(8, 9)), f.store.none);  // id 4
  EXPECT_EQ(f.live(0), (std::vector<std::uint32_t>{1, 3, 4}));
  // A zone included in two live zones is matched by the first in insertion order.
  EXPECT_EQ(f.insert(0, interval(0, 6)), f.store.none);  // id 5 covers 1 and 3
  EXPECT_EQ(f.insert(0, interval(5, 5)), 5u);
  EXPECT_EQ(f.live(0), (std::vector<std::uint32_t>{4, 5}));
  // A zone that covers every live zone empties the list before it is added:
  // still one discrete state.
  EXPECT_EQ(f.insert(0, interval(0, 9)), f.store.none);  // id 6
  EXPECT_EQ(f.live(0), std::vector<std::uint32_t>{6});
  EXPECT_EQ(f.store.live(), 1u);
  EXPECT_EQ(f.store.discrete_states(), 1u);
}

TEST(SubsumptionStore, WithoutRemovalIncludedZonesStayLiveAndAreReported) {
  Fixture f(false);
  f.insert(0, interval(1, 2));  // id 0
  f.insert(0, interval(0, 4));  // id 1 includes id 0
  EXPECT_EQ(f.store.covered(), std::vector<std::uint32_t>{0});
  EXPECT_EQ(f.live(0), (std::vector<std::uint32_t>{0, 1}));
  // The first including zone in insertion order is the smaller one.
  EXPECT_EQ(f.insert(0, interval(1, 1)), 0u);
  EXPECT_EQ(f.insert(0, interval(3, 4)), 1u);
  EXPECT_EQ(f.store.live(), 2u);
}

}  // namespace
}  // namespace gotiga
