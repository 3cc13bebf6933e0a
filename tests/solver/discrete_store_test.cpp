// DiscreteStore: hash-consing of location and variable rows, across the
// fixed-size blocks the rows are kept in.

#include "gotiga/solver/semantics/discrete_store.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

using gotiga::solver::DiscreteId;
using gotiga::solver::DiscreteStore;

std::vector<std::int32_t> row(std::size_t width, std::int32_t seed) {
  std::vector<std::int32_t> r(width);
  for (std::size_t k = 0; k < width; ++k) r[k] = seed * 31 + static_cast<std::int32_t>(k % 7);
  return r;
}

// Wide rows fill several blocks (about a megabyte each): every row keeps its
// id and contents, and interning it again finds it.
TEST(DiscreteStore, RowsKeepIdsAndContentsAcrossBlocks) {
  const std::size_t locations = 3, variables = 997, width = locations + variables;
  DiscreteStore store(locations, variables);
  const std::int32_t count = 3000;  // about 12 MB of rows
  for (std::int32_t k = 0; k < count; ++k) {
    const auto r = row(width, k);
    bool inserted = false;
    const DiscreteId id = store.intern({r.data(), locations}, {r.data() + locations, variables}, &inserted);
    EXPECT_TRUE(inserted);
    EXPECT_EQ(id, static_cast<DiscreteId>(k));
  }
  EXPECT_EQ(store.size(), static_cast<std::size_t>(count));
  for (std::int32_t k = 0; k < count; k += 7) {
    const auto r = row(width, k);
    const auto l = store.locations(static_cast<DiscreteId>(k));
    const auto v = store.variables(static_cast<DiscreteId>(k));
    ASSERT_EQ(l.size(), locations);
    ASSERT_EQ(v.size(), variables);
    EXPECT_TRUE(std::equal(l.begin(), l.end(), r.begin()));
    EXPECT_TRUE(std::equal(v.begin(), v.end(), r.begin() + locations));
    bool inserted = true;
    EXPECT_EQ(store.intern(l, v, &inserted), static_cast<DiscreteId>(k));
    EXPECT_FALSE(inserted);
  }
}

TEST(DiscreteStore, EmptyRows) {
  DiscreteStore store(0, 0);
  bool inserted = false;
  EXPECT_EQ(store.intern({}, {}, &inserted), 0u);
  EXPECT_TRUE(inserted);
  EXPECT_EQ(store.intern({}, {}, &inserted), 0u);
  EXPECT_FALSE(inserted);
  EXPECT_EQ(store.size(), 1u);
}

}  // namespace
