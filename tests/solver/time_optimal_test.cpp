// Time-optimal queries (control_t*(u, g): A<> q, A[ p U q ]) on small games
// whose optimal times are derived by hand: attained and not attained values,
// strict and non-strict guards, ties between controller and environment, an
// environment that delays as long as it can, a bound u that is too small, an
// unreachable goal. Then the strategy kept: every run played against a
// random environment reaches q no later than the optimal time.

#include "gotiga/solver/game/time_optimal.hpp"

#include <gtest/gtest.h>

#include <random>

#include "game_support.hpp"
#include "gotiga/report/run.hpp"
#include "gotiga/solver/game/strategy_player.hpp"

using namespace gotiga;
using namespace gotiga::testing;
namespace game = solver::game;

namespace {

struct Optimum {
  bool winning = false;
  std::int64_t value = 0;
  bool attained = false;
};

Optimum optimum(const LoadedModel& m, std::size_t k) {
  auto solved = game::solve_time_optimal(m.system, m.queries.at(k));
  EXPECT_FALSE(solved->limit);
  return {solved->winning, solved->value, solved->attained};
}

void expect_optimum(const LoadedModel& m, std::size_t k, std::int64_t value, bool attained) {
  const Optimum o = optimum(m, k);
  EXPECT_TRUE(o.winning) << m.queries.at(k).formula;
  EXPECT_EQ(o.value, value) << m.queries.at(k).formula;
  EXPECT_EQ(o.attained, attained) << m.queries.at(k).formula;
}

void expect_lost(const LoadedModel& m, std::size_t k) {
  EXPECT_FALSE(optimum(m, k).winning) << m.queries.at(k).formula;
}

}  // namespace

TEST(TimeOptimal, ParsesEveryForm) {
  auto m =
      one_clock_game({{"A", ""}, {"Goal", ""}}, {{"A", "Goal", "x>=3", "", "", "", true}},
                     {"control_t*(10, 2): A<> P.Goal", "control_t*(10): A<> P.Goal", "control_t*: A<> P.Goal",
                      "control_t*(5+5, 2*3): A[ P.A U P.Goal ]", "control_t*: A[ not P.Goal U P.Goal ]"});
  ASSERT_EQ(m->queries.size(), 5u);
  for (const auto& q : m->queries) EXPECT_EQ(q.kind, lang::QueryKind::control_time_optimal) << q.formula;
  EXPECT_EQ(m->queries[0].time_bound.constant, 10);
  EXPECT_TRUE(m->queries[0].time_heuristic.valid());
  EXPECT_FALSE(m->queries[2].time_bound.valid());
  EXPECT_TRUE(m->queries[0].p.is_true());
  EXPECT_FALSE(m->queries[3].p.is_true());
  EXPECT_EQ(m->queries[3].time_bound.constant, 10);
}

TEST(TimeOptimal, RefusesOtherObjectivesAndVariableBounds) {
  for (const std::string query :
       {"control_t*: A[] P.A", "control_t*: A[ P.A W P.Goal ]", "control_t*(P.x): A<> P.Goal",
        "control_t*(-1): A<> P.Goal", "control_t* A<> P.Goal", "control_t*(3: A<> P.Goal"}) {
    Tmpl t{"P", "clock x;", {{"A", ""}, {"Goal", ""}}, {{"A", "Goal", "x>=3", "", "", "", true}}, ""};
    auto m = load_text(make_xml("", {t}, "system P;"), {query});
    EXPECT_TRUE(m->diagnostics.has_errors()) << query;
  }
}

// A -(controller, x >= 3)-> Goal: at 3 exactly; x > 3: any time after 3, never at 3.
TEST(TimeOptimal, NonStrictGuardIsAttainedStrictIsAnInfimum) {
  auto closed =
      one_clock_game({{"A", ""}, {"Goal", ""}}, {{"A", "Goal", "x>=3", "", "", "", true}},
                     {"control_t*: A<> P.Goal", "control_t*(3): A<> P.Goal", "control_t*(2): A<> P.Goal"});
  expect_optimum(*closed, 0, 3, true);
  expect_optimum(*closed, 1, 3, true);
  expect_lost(*closed, 2);  // u too small
  auto open =
      one_clock_game({{"A", ""}, {"Goal", ""}}, {{"A", "Goal", "x>3", "", "", "", true}},
                     {"control_t*: A<> P.Goal", "control_t*(4): A<> P.Goal", "control_t*(3): A<> P.Goal"});
  expect_optimum(*open, 0, 3, false);
  expect_optimum(*open, 1, 3, false);
  expect_lost(*open, 2);  // within 3 means at 3 at the latest: impossible
}

// Goal initial: 0. No way to Goal: lost with and without u.
TEST(TimeOptimal, ZeroAndUnreachable) {
  auto m = one_clock_game({{"Goal", ""}, {"A", ""}}, {{"Goal", "A", "", "", "", "", true}},
                          {"control_t*: A<> P.Goal", "control_t*(0): A<> P.Goal", "control_t*: A<> P.A",
                           "control_t*(5): A<> P.x > 7 && P.Goal", "control_t*: A<> P.x > 7 && P.Goal"});
  expect_optimum(*m, 0, 0, true);
  expect_optimum(*m, 1, 0, true);
  expect_optimum(*m, 2, 0, true);  // Goal -> A at once
  expect_lost(*m, 3);              // waiting in Goal until x > 7 is beyond u = 5
  expect_optimum(*m, 4, 7, false);
  auto dead = one_clock_game({{"A", ""}, {"Goal", ""}, {"B", ""}}, {{"A", "B", "x>=1", "", "", "", true}},
                             {"control_t*: A<> P.Goal", "control_t*(100): A<> P.Goal"});
  expect_lost(*dead, 0);
  expect_lost(*dead, 1);
}

// The environment alone moves A -> Goal, at any x in [2, 5], and A's
// invariant x <= 5 forces it by 5: it delays to 5 (attained).
TEST(TimeOptimal, EnvironmentDelaysAsLongAsItCan) {
  auto m = one_clock_game({{"A", "x<=5"}, {"Goal", ""}}, {{"A", "Goal", "x>=2", "", "", "", false}},
                          {"control_t*: A<> P.Goal", "control_t*(4): A<> P.Goal"});
  expect_optimum(*m, 0, 5, true);
  expect_lost(*m, 1);
}

// Ties go to the environment: the controller may leave A for Goal from
// x = 2, but at x == 2 the environment may divert to C (x reset), from where
// the controller needs one more time unit; waiting past 2 does not help, the
// environment's instant 2 is passed on the way. So 3, attained (with ties to
// the controller it would be 2). With an environment edge to Bad while x < 2
// instead the controller loses.
TEST(TimeOptimal, TieWithTheEnvironmentAtTheInstant) {
  auto tie = one_clock_game({{"A", "x<=4"}, {"Goal", ""}, {"C", ""}},
                            {{"A", "Goal", "x>=2", "", "", "", true},
                             {"A", "C", "x==2", "", "x=0", "", false},
                             {"C", "Goal", "x>=1", "", "", "", true}},
                            {"control_t*: A<> P.Goal", "control_t*(2): A<> P.Goal"});
  expect_optimum(*tie, 0, 3, true);
  expect_lost(*tie, 1);
  auto before =
      one_clock_game({{"A", "x<=4"}, {"Goal", ""}, {"Bad", ""}},
                     {{"A", "Goal", "x>=2", "", "", "", true}, {"A", "Bad", "x<2", "", "", "", false}},
                     {"control_t*: A<> P.Goal"});
  expect_lost(*before, 0);  // the environment goes to Bad before 2
}

// The controller can go to Goal from x = 1 (x >= 1); the environment can
// divert to C while x <= 1, also at the instant 1 (a tie), and from C the
// controller needs two more time units (x reset, x >= 2). The environment's
// best is to divert at 1: 3, attained.
TEST(TimeOptimal, EnvironmentDivertsAtTheLastInstant) {
  auto m = one_clock_game({{"A", ""}, {"Goal", ""}, {"C", ""}},
                          {{"A", "Goal", "x>=1", "", "", "", true},
                           {"A", "C", "x<=1", "", "x=0", "", false},
                           {"C", "Goal", "x>=2", "", "", "", true}},
                          {"control_t*: A<> P.Goal", "control_t*(2): A<> P.Goal"});
  expect_optimum(*m, 0, 3, true);
  expect_lost(*m, 1);
}

// Two legs with a reset: 2 + 3. With A[ p U q ] the fast way through B is
// forbidden and the slow one takes 4.
TEST(TimeOptimal, ResetsAndUntil) {
  auto legs =
      one_clock_game({{"A", ""}, {"B", ""}, {"Goal", ""}},
                     {{"A", "B", "x>=2", "", "x=0", "", true}, {"B", "Goal", "x>=3", "", "", "", true}},
                     {"control_t*: A<> P.Goal"});
  expect_optimum(*legs, 0, 5, true);
  auto until = one_clock_game({{"A", ""}, {"B", ""}, {"Goal", ""}},
                              {{"A", "B", "", "", "", "", true},
                               {"B", "Goal", "x>=1", "", "", "", true},
                               {"A", "Goal", "x>=4", "", "", "", true}},
                              {"control_t*: A<> P.Goal", "control_t*: A[ not P.B U P.Goal ]"});
  expect_optimum(*until, 0, 1, true);
  expect_optimum(*until, 1, 4, true);
}

// g only prunes in TIGA; here it is type-checked and ignored: a wrong
// "lower bound" (larger than the optimum) does not change the answer.
TEST(TimeOptimal, HeuristicDoesNotChangeTheAnswer) {
  auto m = one_clock_game({{"A", ""}, {"Goal", ""}}, {{"A", "Goal", "x>3", "", "", "", true}},
                          {"control_t*(10, 100): A<> P.Goal", "control_t*(10, 0): A<> P.Goal"});
  expect_optimum(*m, 0, 3, false);
  expect_optimum(*m, 1, 3, false);
}

// Every run of the kept strategy against a random environment (ties and
// boundary instants included) reaches q no later than the optimal time
// (attained), or before value + 1 (not attained).
TEST(TimeOptimal, StrategyRunsReachTheGoalByTheOptimalTime) {
  struct Case {
    std::vector<Loc> locations;
    std::vector<Edge> edges;
  };
  const std::vector<Case> cases = {
      {{{"A", ""}, {"Goal", ""}, {"C", ""}},
       {{"A", "Goal", "x>=1", "", "", "", true},
        {"A", "C", "x<=1", "", "x=0", "", false},
        {"C", "Goal", "x>=2", "", "", "", true}}},
      {{{"A", "x<=4"}, {"Goal", ""}, {"C", ""}},
       {{"A", "Goal", "x>=2", "", "", "", true},
        {"A", "C", "x==2", "", "x=0", "", false},
        {"C", "Goal", "x>=1", "", "", "", true}}},
      {{{"A", ""}, {"Goal", ""}}, {{"A", "Goal", "x>3", "", "", "", true}}},
      {{{"A", "x<=5"}, {"Goal", ""}}, {{"A", "Goal", "x>=2", "", "", "", false}}},
      {{{"A", ""}, {"B", "x<=3"}, {"Goal", ""}},
       {{"A", "B", "x>=1", "", "x=0", "", true},
        {"A", "Goal", "x>=6", "", "", "", true},
        {"B", "Goal", "x>=1", "", "", "", false},
        {"B", "A", "x<1", "", "", "", false}}},
  };
  for (const auto& c : cases) {
    auto m = one_clock_game(c.locations, c.edges, {"control_t*: A<> P.Goal"});
    auto solved = game::solve_time_optimal(m->system, m->queries.at(0));
    ASSERT_TRUE(solved->winning);
    const game::Strategy strategy = game::extract_strategy(*solved->solved.graph, solved->solved.result);
    game::StrategyPlayer player(*solved->solved.graph, solved->solved.objective, strategy);
    std::mt19937_64 random(7);
    game::PlayOptions options;
    options.max_steps = 100;
    std::size_t at_the_bound = 0;
    for (int r = 0; r < 300; ++r) {
      const game::PlayedRun run = player.play(random, options);
      ASSERT_EQ(run.outcome, game::RunOutcome::goal_reached)
          << report::describe_run(*solved->solved.graph, run);
      const game::Rational end = run.steps.empty() ? game::Rational{} : run.steps.back().time;
      // end <= value (attained) or end < value + 1
      const std::int64_t limit = solved->value * end.den;
      if (solved->attained) {
        EXPECT_LE(end.num, limit) << end.to_string() << " > " << solved->value;
        at_the_bound += end.num == limit;
      } else {
        EXPECT_LT(end.num, limit + end.den) << end.to_string();
      }
    }
    if (solved->attained && solved->value > 0) {
      EXPECT_GT(at_the_bound, 0u);  // the bound is reached in some run
    }
  }
}

// Two steps of 1,000,000 each: the value 2,000,000 is beyond the largest
// clock constant the zones compare with. A limit, with or without a bound
// above it (before: the doubling built a goal constant 2^20 and the game
// failed to type-check, an input error pointing into the generated goal).
TEST(TimeOptimal, AValueBeyondTheLargestClockConstantIsALimit) {
  auto m = one_clock_game(
      {{"A", ""}, {"B", ""}, {"Goal", ""}},
      {{"A", "B", "x>=1000000", "", "x=0", "", true}, {"B", "Goal", "x>=1000000", "", "", "", true}},
      {"control_t*: A<> P.Goal", "control_t*(3000000): A<> P.Goal", "control_t*(1500000): A<> P.A"});
  for (std::size_t k = 0; k < 2; ++k) {
    const auto solved = game::solve_time_optimal(m->system, m->queries.at(k));
    ASSERT_TRUE(solved->limit) << m->queries.at(k).formula;
    EXPECT_NE(solved->limit->message.find("1048575"), std::string::npos) << solved->limit->message;
    EXPECT_FALSE(solved->winning);
  }
  expect_optimum(*m, 2, 0, true);  // a bound above the largest constant is fine when the value is below it
}
