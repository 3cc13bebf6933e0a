#include "gotiga/models/spelling.hpp"

#include <gtest/gtest.h>

namespace models = gotiga::models;

TEST(Spelling, DistanceCountsInsertionsDeletionsSubstitutionsAndSwaps) {
  EXPECT_EQ(models::spelling_distance("controllable", "controllable"), 0u);
  EXPECT_EQ(models::spelling_distance("controlable", "controllable"), 1u);
  EXPECT_EQ(models::spelling_distance("transiton", "transition"), 1u);
  EXPECT_EQ(models::spelling_distance("trasnition", "transition"), 1u);
  EXPECT_EQ(models::spelling_distance("", "abc"), 3u);
  EXPECT_EQ(models::spelling_distance("kitten", "sitting"), 3u);
}

TEST(Spelling, ClosestNameAllowsOneEditForShortNamesAndTwoForLongerOnes) {
  const std::vector<std::string_view> known = {"id", "x", "y", "color", "controllable", "action"};
  EXPECT_EQ(models::closest_name("controlable", known), "controllable");
  EXPECT_EQ(models::closest_name("Controllabel", known), "controllable");  // 2 edits, long name
  EXPECT_EQ(models::closest_name("colour", known), "color");
  EXPECT_EQ(models::closest_name("actn", known), std::nullopt);  // 2 edits, short name
  EXPECT_EQ(models::closest_name("tag", known), std::nullopt);
  EXPECT_EQ(models::closest_name("color", known), std::nullopt);  // known itself
  EXPECT_EQ(models::closest_name("z", known), "x");               // ties: the first candidate
}
