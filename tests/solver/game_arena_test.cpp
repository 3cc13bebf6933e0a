// The on-the-fly arena covers a node by a later node of the same discrete
// state whose zone includes it: the covered node's sets are the cover's,
// restricted to its zone, and the answers are those of the backward fixed
// point, which keeps every node.

#include <gtest/gtest.h>

#include "game_support.hpp"

#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

using namespace gotiga;
using namespace gotiga::testing;
using solver::game::Algorithm;
using solver::game::explored_state;
using solver::game::ExploredState;
using zones::Federation;

namespace {

// bench/games/gen-doors.py with 2 doors: each door opens and closes on the environment's timing
// (closed at most 4, open 2 to 3); the robot needs y >= 1 between doors and passes a door only
// while it is open. The door clocks' phases make a state's forward zones grow as the search goes on.
std::unique_ptr<LoadedModel> doors(const std::vector<std::string>& queries) {
  std::vector<Tmpl> templates;
  for (int i = 0; i < 2; ++i) {
    const std::string k = std::to_string(i);
    templates.push_back({"Door" + k,
                         "clock x;",
                         {{"Closed", "x <= 4"}, {"Open", "x <= 3"}},
                         {{"Closed", "Open", "x >= 1", "", "x = 0, open[" + k + "] = true", "", false},
                          {"Open", "Closed", "x >= 2", "", "x = 0, open[" + k + "] = false", "", false}}});
  }
  templates.push_back({"Robot",
                       "clock y;",
                       {{"At0"}, {"At1"}, {"Done"}},
                       {{"At0", "At1", "open[0] && y >= 1", "", "y = 0"},
                        {"At1", "Done", "open[1] && y >= 1", "", "y = 0"}}});
  return load_model("bool open[2];\nclock total;", templates, "system Robot, Door0, Door1;", queries);
}

}  // namespace

TEST(GameArena, CoveredNodesTakeTheSetsOfTheirCover) {
  auto m = doors({"control: A<> Robot.Done", "control: A<> Robot.Done && total <= 2",
                  "control: A[] !Robot.Done", "control: A[] total <= 20"});
  // The robot always gets through, not within 2; it may stay away from Done forever (never move);
  // time cannot be stopped.
  const std::string expected = "YNYN";
  for (std::size_t q = 0; q < m->queries.size(); ++q) {
    const auto otf = solve_game(*m, q, Algorithm::on_the_fly);
    const auto backward = solve_game(*m, q, Algorithm::backward);
    EXPECT_EQ(otf.result.winning, expected[q] == 'Y') << q;
    EXPECT_EQ(backward.result.winning, expected[q] == 'Y') << q;
    std::size_t covered = 0;
    for (std::uint32_t n = 0; n < otf.result.states; ++n) {
      const ExploredState node = explored_state(otf.result, n);
      if (!node.covered_by) continue;
      ++covered;
      ASSERT_LT(*node.covered_by, otf.result.states);
      const ExploredState cover = explored_state(otf.result, *node.covered_by);
      EXPECT_EQ(cover.discrete, node.discrete);
      EXPECT_TRUE(node.zone.is_subset_of(cover.zone));
      if (!otf.result.decided_early) {
        Federation expected_winning(cover.winning);
        expected_winning.intersect(node.zone);
        EXPECT_TRUE(node.winning.set_equals(expected_winning)) << q;
      }
    }
    for (std::uint32_t n = 0; n < backward.result.states; ++n)
      EXPECT_FALSE(explored_state(backward.result, n).covered_by);
    if (q == 0) {
      EXPECT_GT(covered, 0u) << "the forward zones of some state grow";
    }
  }
}
