// The limit policy and the progress report the model checker and the game
// solver share (solver/search.hpp): a search stopped by a limit returns
// undecided with a SearchLimit saying which; progress arrives as a Progress.

#include <gtest/gtest.h>

#include "game_support.hpp"
#include "gotiga/solver/game/solve_query.hpp"

using namespace gotiga;
using namespace gotiga::testing;

namespace {

// A counter with 3001 values: 3001 discrete states, each one symbolic state.
std::unique_ptr<LoadedModel> counter() {
  Tmpl p{"P", "", {{"A", ""}}, {{"A", "A", "v < 3000", "", "v++", ""}}, ""};
  return load_model("int[0,3000] v = 0;", {p}, "system P;", {"control: A[] v <= 3000", "A[] v <= 3000"});
}

}  // namespace

TEST(SearchLimits, AGameBeyondItsStateLimitIsReturnedUndecided) {
  auto m = counter();
  for (const auto algorithm : {solver::game::Algorithm::on_the_fly, solver::game::Algorithm::backward}) {
    solver::game::QueryOptions options;
    options.solver.algorithm = algorithm;
    options.solver.max_states = 50;
    const auto solved = solver::game::solve_query(m->system, m->queries.at(0), options);
    ASSERT_TRUE(solved.result.limit);
    EXPECT_EQ(solved.result.limit->kind, models::LimitKind::stored_states);
    EXPECT_NE(solved.result.limit->message.find("more than 50 symbolic states"), std::string::npos)
        << solved.result.limit->message;
    EXPECT_FALSE(solved.result.winning);
    EXPECT_EQ(solved.result.states, 50u);
    EXPECT_EQ(solved.result.arena, nullptr);
    options.solver.max_states = 0;
    const auto decided = solver::game::solve_query(m->system, m->queries.at(0), options);
    EXPECT_FALSE(decided.result.limit);
    EXPECT_TRUE(decided.result.winning);
  }
}

TEST(SearchLimits, AGameBeyondItsSuccessorLimitIsReturnedUndecided) {
  Tmpl p{
      "P", "", {{"A", ""}, {"B", ""}}, {{"A", "B", "", "", "v = a + b", "a : int[0,99], b : int[0,99]"}}, ""};
  auto m = load_model("int v;", {p}, "system P;", {"control: A<> P.B"});
  solver::game::QueryOptions options;
  options.max_successors = 9999;
  const auto solved = solver::game::solve_query(m->system, m->queries.at(0), options);
  ASSERT_TRUE(solved.result.limit);
  EXPECT_EQ(solved.result.limit->kind, models::LimitKind::successors);
  EXPECT_FALSE(solved.result.winning);
  options.max_successors = 10000;
  EXPECT_TRUE(solver::game::solve_query(m->system, m->queries.at(0), options).result.winning);
}

TEST(SearchLimits, TheCheckerAndTheGameReportTheSameLimitShape) {
  auto m = counter();
  solver::CheckOptions check_options;
  check_options.max_states = 50;
  const solver::CheckResult checked = check(*m, 1, check_options);
  ASSERT_TRUE(checked.limit);
  EXPECT_EQ(checked.verdict, solver::Verdict::limit_reached);
  EXPECT_EQ(checked.limit->kind, models::LimitKind::stored_states);
  EXPECT_FALSE(check(*m, 1).limit);
}

TEST(SearchLimits, TheGameReportsProgressAsTheCheckerDoes) {
  auto m = counter();
  for (const auto algorithm : {solver::game::Algorithm::on_the_fly, solver::game::Algorithm::backward}) {
    std::vector<solver::Progress> reports;
    solver::game::QueryOptions options;
    options.solver.algorithm = algorithm;
    options.solver.progress = [&](const solver::Progress& p) { reports.push_back(p); };
    ASSERT_TRUE(solver::game::solve_query(m->system, m->queries.at(0), options).result.winning);
    ASSERT_GE(reports.size(), 2u);
    for (std::size_t i = 0; i < reports.size(); ++i) {
      EXPECT_GT(reports[i].explored, 0u);
      EXPECT_LE(reports[i].explored, 3001u);
      EXPECT_GE(reports[i].seconds, 0.0);
      if (i > 0) {
        EXPECT_GE(reports[i].explored, reports[i - 1].explored);
      }
    }
  }
}
