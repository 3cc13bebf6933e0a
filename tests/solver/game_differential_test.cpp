// The on-the-fly solver against the naive backward fixed point on hundreds of
// small random games (seeded, random_game_support.hpp).

#include <gtest/gtest.h>

#include "random_game_support.hpp"

using namespace gotiga;
using namespace gotiga::testing;

TEST(GameDifferential, OnTheFlyAgreesWithBackwardFixedPoint) {
  std::mt19937 rng(20261213);
  int games = 0, won_count = 0, lost_count = 0;
  for (int g = 0; g < 300; ++g) {
    std::string xml;
    auto m = random_game(rng, xml);
    ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
    for (std::size_t k = 0; k < m->queries.size(); ++k) {
      const bool otf = won(*m, k, solver::game::Algorithm::on_the_fly);
      const bool backward = won(*m, k, solver::game::Algorithm::backward);
      ASSERT_EQ(otf, backward) << "game " << g << ", query " << m->queries[k].formula << "\n" << xml;
      (otf ? won_count : lost_count)++;
    }
    ++games;
  }
  EXPECT_EQ(games, 300);
  // Both outcomes must be well represented, or the test says little.
  EXPECT_GT(won_count, 150);
  EXPECT_GT(lost_count, 150);
  RecordProperty("won", won_count);
  RecordProperty("lost", lost_count);
}
