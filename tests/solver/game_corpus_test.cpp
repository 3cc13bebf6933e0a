// The control: queries of the UPPAAL-TIGA demo models, against the answers
// written above each query in its .q file, with both game algorithms.

#include <gtest/gtest.h>

#include "game_support.hpp"
#include "gotiga/report/strategy.hpp"

using namespace gotiga;
using namespace gotiga::testing;

namespace {

void expect_documented_control_answers(const std::string& name, std::size_t expected_count) {
  auto m = load_file(corpus_path("tiga/" + name + ".xml"), corpus_path("tiga/" + name + ".q"));
  ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
  solver::game::check_game_restrictions(m->system);
  std::size_t checked = 0;
  for (std::size_t k = 0; k < m->queries.size(); ++k) {
    const auto& q = m->queries[k];
    if (!is_control_query(q)) continue;
    const std::string comment = q.document ? q.document->comment.text : q.comment;
    ASSERT_NE(comment.find("satisfied"), std::string::npos)
        << name << ": no documented answer for " << q.formula;
    const bool expected = comment.find("NOT satisfied") == std::string::npos;
    EXPECT_EQ(won(*m, k, solver::game::Algorithm::on_the_fly), expected)
        << name << " (on-the-fly): " << q.formula;
    EXPECT_EQ(won(*m, k, solver::game::Algorithm::backward), expected)
        << name << " (backward): " << q.formula;
    ++checked;
  }
  EXPECT_EQ(checked, expected_count) << name;
}

}  // namespace

TEST(GameCorpus, Concur05AllEighteenQueries) {
  expect_documented_control_answers("concur05", 18);
}
TEST(GameCorpus, Toy11) {
  expect_documented_control_answers("toy11", 2);
}
TEST(GameCorpus, Toy18) {
  expect_documented_control_answers("toy18", 3);
}
TEST(GameCorpus, Rescue01) {
  expect_documented_control_answers("rescue01", 2);
}
TEST(GameCorpus, ProdcellControlDet) {
  expect_documented_control_answers("prodcell-control-det", 4);
}
TEST(GameCorpus, BoxesControlCav07) {
  expect_documented_control_answers("boxescontrol-cav07", 2);
}

// The manual's strategy for concur05 (TIGA manual Fig. 8): wait in L0 while
// x<1, take L0->L1 at x==1; in L1 wait until x>=2, then go to goal.
TEST(GameStrategy, Concur05ReachabilityStrategyMatchesTheManual) {
  auto m = load_file(corpus_path("tiga/concur05.xml"), corpus_path("tiga/concur05.q"));
  ASSERT_FALSE(m->diagnostics.has_errors());
  auto g = solve_game(*m, 0);
  ASSERT_TRUE(g.result.winning);
  auto strategy = solver::game::extract_strategy(*g.graph, g.result);
  const std::string text = report::strategy_text(*g.graph, strategy);
  EXPECT_NE(
      text.find("State: ( Main.L0 )\nWhile you are in (Main.x < 1), wait.\nWhen you are in (Main.x == 1),\n"
                "  take transition Main.L0->Main.L1 { x<=1, tau, 1 }"),
      std::string::npos)
      << text;
  EXPECT_NE(
      text.find("State: ( Main.L1 )\nWhile you are in (Main.x < 2), wait.\nWhen you are in (2 <= Main.x),\n"
                "  take transition Main.L1->Main.goal { x>=2, tau, 1 }"),
      std::string::npos)
      << text;
}

TEST(GameStrategy, LostGameGivesTheEnvironmentsCounterStrategy) {
  auto m = load_file(corpus_path("tiga/concur05.xml"), corpus_path("tiga/concur05.q"));
  ASSERT_FALSE(m->diagnostics.has_errors());
  auto g = solve_game(*m, 11);  // control: A<> Main.L4 is NOT satisfied
  ASSERT_FALSE(g.result.winning);
  auto strategy = solver::game::extract_strategy(*g.graph, g.result);
  EXPECT_EQ(strategy.player, solver::game::Strategy::Player::environment);
  const std::string text = report::strategy_text(*g.graph, strategy);
  EXPECT_NE(text.find("Counter-strategy of the environment"), std::string::npos) << text;
  EXPECT_NE(text.find("take transition Main.L0->Main.L2 { x<1, tau, x=0 }"), std::string::npos) << text;
}

TEST(GameStrategy, DotStrategyDrawsStatesAndMoves) {
  auto m = load_file(corpus_path("tiga/concur05.xml"), corpus_path("tiga/concur05.q"));
  ASSERT_FALSE(m->diagnostics.has_errors());
  auto g = solve_game(*m, 0);
  auto strategy = solver::game::extract_strategy(*g.graph, g.result);
  const std::string dot = report::strategy_dot(*g.graph, strategy);
  EXPECT_EQ(dot.rfind("digraph strategy {", 0), 0u) << dot;
  EXPECT_NE(dot.find("wait while (Main.x < 1)"), std::string::npos) << dot;
  EXPECT_NE(dot.find("(Main.x == 1)\\nMain.L0->Main.L1 { x<=1, tau, 1 }"), std::string::npos) << dot;
  EXPECT_EQ(dot.back(), '\n');
}
