// The strategy player: every run of the controller's strategy of a won game,
// played against a random environment on exact rational clocks, satisfies
// the objective; a broken strategy is caught; runs are reproducible.

#include "gotiga/solver/game/strategy_player.hpp"

#include <gtest/gtest.h>

#include <random>

#include "game_support.hpp"
#include "gotiga/report/run.hpp"
#include "random_game_support.hpp"

using namespace gotiga;
using namespace gotiga::testing;
namespace game = solver::game;

namespace {

struct Played {
  std::size_t runs = 0, failures = 0, steps = 0, environment_moves = 0, preemptions = 0, fractional = 0;
  std::size_t goals = 0;
  std::string first_failure;
};

// Solves query k, plays `runs` runs of its strategy (which `mutate` may break first).
Played play_query(const LoadedModel& m, std::size_t k, std::size_t runs, std::uint64_t seed,
                  const std::function<void(game::Strategy&)>& mutate = {}) {
  SolvedGame g = solve_game(m, k);
  EXPECT_TRUE(g.result.winning) << m.queries[k].formula;
  game::Strategy strategy = game::extract_strategy(*g.graph, g.result);
  if (mutate) mutate(strategy);
  const game::Objective objective = game::objective_of(m.queries[k]);
  game::StrategyPlayer player(*g.graph, objective, strategy);
  std::mt19937_64 random(seed);
  Played p;
  game::PlayOptions options;
  options.max_steps = 200;
  for (std::size_t r = 0; r < runs; ++r) {
    const game::PlayedRun run = player.play(random, options);
    ++p.runs;
    p.steps += run.steps.size();
    p.goals += run.outcome == game::RunOutcome::goal_reached;
    for (const auto& s : run.steps) {
      p.environment_moves += !s.by_controller;
      p.preemptions += s.preempted;
      p.fractional += s.time.den != 1;
    }
    if (run.failed()) {
      if (p.failures == 0) p.first_failure = report::describe_run(*g.graph, run);
      ++p.failures;
    }
  }
  return p;
}

std::unique_ptr<LoadedModel> concur05() {
  auto m = load_file(corpus_path("tiga/concur05.xml"), corpus_path("tiga/concur05.q"));
  EXPECT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
  return m;
}

}  // namespace

TEST(StrategyPlayer, RationalsAndMembershipAreExact) {
  EXPECT_EQ(game::Rational::of(6, 4).to_string(), "3/2");
  EXPECT_EQ(game::Rational::of(-4, -2).to_string(), "2");
  // 1 < x <= 2 && x - y < 1 (clocks x = 1, y = 2).
  std::vector<zones::ClockConstraint> cs = {
      {0, 1, zones::Bound::strict(-1)}, {1, 0, zones::Bound::weak(2)}, {1, 2, zones::Bound::strict(1)}};
  const zones::DBM z = zones::DBM::from_constraints(3, cs);
  EXPECT_TRUE(game::contains(z, game::ClockValuation{2, {0, 3, 2}}));   // x = 3/2, y = 1
  EXPECT_FALSE(game::contains(z, game::ClockValuation{2, {0, 2, 0}}));  // x = 1: not > 1
  EXPECT_TRUE(game::contains(z, game::ClockValuation{1, {0, 2, 2}}));   // x = 2
  EXPECT_FALSE(game::contains(z, game::ClockValuation{4, {0, 8, 4}}));  // x - y = 1: not < 1
  EXPECT_TRUE(game::contains(z, game::ClockValuation{4, {0, 7, 4}}));   // x = 7/4, y = 1
  EXPECT_FALSE(game::contains(z, game::ClockValuation{4, {0, 9, 8}}));  // x = 9/4
}

TEST(StrategyPlayer, EveryWonQueryOfConcur05) {
  auto m = concur05();
  std::size_t won_queries = 0;
  for (std::size_t k = 0; k < m->queries.size(); ++k) {
    if (!is_control_query(m->queries[k]) || !won(*m, k)) continue;
    ++won_queries;
    const Played p = play_query(*m, k, 100, 7 + k);
    EXPECT_EQ(p.failures, 0u) << m->queries[k].formula << "\n" << p.first_failure;
    if (game::objective_of(m->queries[k]).kind == game::ObjectiveKind::reachability) {
      EXPECT_EQ(p.goals, p.runs) << m->queries[k].formula;
    }
  }
  EXPECT_GE(won_queries, 8u);
}

TEST(StrategyPlayer, EveryWonQueryOfTheTigaDemos) {
  // Forced synchronisations (prodcell), parameterised processes (boxes).
  std::size_t won_queries = 0;
  for (const std::string name : {"toy11", "toy18", "prodcell-control-det", "boxescontrol-cav07"}) {
    auto m = load_file(corpus_path("tiga/" + name + ".xml"), corpus_path("tiga/" + name + ".q"));
    ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
    for (std::size_t k = 0; k < m->queries.size(); ++k) {
      if (!is_control_query(m->queries[k]) || !won(*m, k)) continue;
      ++won_queries;
      const Played p = play_query(*m, k, 30, 100 + k);
      EXPECT_EQ(p.failures, 0u) << name << ": " << m->queries[k].formula << "\n" << p.first_failure;
    }
  }
  EXPECT_GE(won_queries, 4u);
}

TEST(StrategyPlayer, RobotDoorPassesUnharmed) {
  auto m = load_file(std::string(GOTIGA_SOURCE_DIR) + "/examples/uppaal/robot-door.xml");
  ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
  const Played p = play_query(*m, 0, 300, 42);  // A[ not Robot.Crushed U Robot.Through ]
  EXPECT_EQ(p.failures, 0u) << p.first_failure;
  EXPECT_EQ(p.goals, p.runs);
  // The door (the environment) moves in every run, and not always at integer instants.
  EXPECT_GE(p.environment_moves, p.runs);
  EXPECT_GT(p.fractional, 0u);
  const Played safe = play_query(*m, 1, 100, 43);  // A[] not Robot.Crushed
  EXPECT_EQ(safe.failures, 0u) << safe.first_failure;
}

namespace {

// Query 0 is won, and every run of its strategy reaches the goal in one step at `time`, taken by
// the controller or by the environment.
void expect_one_step_to_the_goal(const LoadedModel& m, std::uint64_t seed, int runs, const std::string& time,
                                 bool by_controller) {
  SolvedGame g = solve_game(m, 0);
  ASSERT_TRUE(g.result.winning);
  game::Strategy strategy = game::extract_strategy(*g.graph, g.result);
  const game::Objective objective = game::objective_of(m.queries[0]);
  game::StrategyPlayer player(*g.graph, objective, strategy);
  std::mt19937_64 random(seed);
  for (int r = 0; r < runs; ++r) {
    const auto run = player.play(random);
    ASSERT_EQ(run.outcome, game::RunOutcome::goal_reached) << report::describe_run(*g.graph, run);
    ASSERT_EQ(run.steps.size(), 1u);
    EXPECT_EQ(run.steps[0].time.to_string(), time);
    EXPECT_EQ(run.steps[0].by_controller, by_controller);
  }
}

}  // namespace

TEST(StrategyPlayer, TiesAtTheBoundaryAreExact) {
  // The controller must move exactly at x == 1; the environment may move at
  // any x > 1, so it never gets the chance.
  Tmpl t{"P", "clock x;", {{"A", "x<=1"}, {"Goal", ""}, {"Bad", ""}}, {}, ""};
  t.edges.push_back({"A", "Goal", "x==1", "", "", "", true});
  t.edges.push_back({"A", "Bad", "x>1", "", "", "", false});
  auto m = load_text(make_xml("", {t}, "system P;"), {"control: A<> P.Goal"});
  ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
  expect_one_step_to_the_goal(*m, 1, 50, "1", true);
}

TEST(StrategyPlayer, TheEnvironmentMovesAtTheControllersInstant) {
  // A -(c, x==1)-> Goal and A -(u, x>=1)-> B -(c)-> Goal: at x == 1 the
  // environment may take its edge at the very instant the controller moves.
  Tmpl t{"P", "clock x;", {{"A", "x<=1"}, {"B", ""}, {"Goal", ""}}, {}, ""};
  t.edges.push_back({"A", "Goal", "x==1", "", "", "", true});
  t.edges.push_back({"A", "B", "x>=1", "", "", "", false});
  t.edges.push_back({"B", "Goal", "", "", "", "", true});
  auto m = load_text(make_xml("", {t}, "system P;"), {"control: A<> P.Goal"});
  ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
  const Played p = play_query(*m, 0, 100, 8);
  EXPECT_EQ(p.failures, 0u) << p.first_failure;
  EXPECT_EQ(p.goals, p.runs);
  EXPECT_GT(p.preemptions, 10u);
  EXPECT_LT(p.preemptions, 60u);
}

TEST(StrategyPlayer, StrictLowerBoundsAreTakenRightAfter) {
  // "take as soon as x > 1": the player picks a point inside (1, 2).
  Tmpl t{"P", "clock x;", {{"A", "x<=2"}, {"Goal", ""}, {"Bad", ""}}, {}, ""};
  t.edges.push_back({"A", "Goal", "x>1", "", "", "", true});
  t.edges.push_back({"A", "Bad", "x<=1", "", "", "", false});
  auto m = load_text(make_xml("", {t}, "system P;"), {"control: A[ not P.Bad U P.Goal ]"});
  ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
  // Lost (the environment can go to Bad at once): nothing to play.
  ASSERT_FALSE(won(*m, 0));
  Tmpl u = t;
  u.edges[1].guard = "x>=2";
  u.locations[0].invariant = "x<=3";
  auto m2 = load_text(make_xml("", {u}, "system P;"), {"control: A[ not P.Bad U P.Goal ]"});
  const Played p = play_query(*m2, 0, 100, 5);
  EXPECT_EQ(p.failures, 0u) << p.first_failure;
  EXPECT_EQ(p.goals, p.runs);
}

TEST(StrategyPlayer, ForcedTransitionsMoveTheEnvironment) {
  // TIGA manual Fig. 4: A [x<=2] -(u, x==2)-> Goal is won because the
  // environment is forced at the bound.
  Tmpl t{"P", "clock x;", {{"A", "x<=2"}, {"Goal", ""}}, {}, ""};
  t.edges.push_back({"A", "Goal", "x==2", "", "", "", false});
  auto m = load_text(make_xml("", {t}, "system P;"), {"control: A<> P.Goal"});
  ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
  expect_one_step_to_the_goal(*m, 3, 30, "2", false);
}

TEST(StrategyPlayer, BrokenStrategiesAreDetected) {
  auto m = concur05();
  // control: A<> Main.goal; remove every rule that moves in the initial state:
  // the controller then waits where it must act.
  std::size_t k = 0;
  while (m->queries[k].formula.find("A<> Main.goal") == std::string::npos) ++k;
  const Played p = play_query(*m, k, 20, 11, [](game::Strategy& s) {
    for (auto& state : s.states)
      if (state.discrete == s.states.front().discrete)
        std::erase_if(state.rules, [](const game::StrategyRule& r) { return r.transition.has_value(); });
  });
  // Waiting instead of moving: the environment's own moves still win some
  // runs, the others end without a rule or in a deadlock.
  EXPECT_GT(p.failures, 0u);
  EXPECT_LT(p.goals, p.runs);

  // The robot at the door: drop the rule that enters the doorway.
  auto door = load_file(std::string(GOTIGA_SOURCE_DIR) + "/examples/uppaal/robot-door.xml");
  SolvedGame g = solve_game(*door, 0);
  game::Strategy strategy = game::extract_strategy(*g.graph, g.result);
  std::size_t removed = 0;
  for (auto& state : strategy.states)
    for (auto it = state.rules.begin(); it != state.rules.end();) {
      if (it->transition &&
          game::transition_text(*g.graph, g.graph->transitions(state.discrete)[*it->transition])
                  .find("Robot.AtDoor->Robot.Passing") != std::string::npos) {
        it = state.rules.erase(it);
        ++removed;
      } else {
        ++it;
      }
    }
  ASSERT_GT(removed, 0u);
  const game::Objective objective = game::objective_of(door->queries[0]);
  game::StrategyPlayer player(*g.graph, objective, strategy);
  std::mt19937_64 random(2);
  std::size_t left = 0;
  for (int r = 0; r < 20; ++r) left += player.play(random).outcome == game::RunOutcome::left_strategy;
  EXPECT_EQ(left, 20u);
}

TEST(StrategyPlayer, SameSeedSameRuns) {
  auto m = load_file(std::string(GOTIGA_SOURCE_DIR) + "/examples/uppaal/robot-door.xml");
  SolvedGame g = solve_game(*m, 0);
  game::Strategy strategy = game::extract_strategy(*g.graph, g.result);
  const game::Objective objective = game::objective_of(m->queries[0]);
  game::StrategyPlayer player(*g.graph, objective, strategy);
  auto runs = [&](std::uint64_t seed) {
    std::mt19937_64 random(seed);
    std::string s;
    for (int r = 0; r < 10; ++r) s += report::describe_run(*g.graph, player.play(random));
    return s;
  };
  EXPECT_EQ(runs(9), runs(9));
  EXPECT_NE(runs(9), runs(10));
}

TEST(StrategyPlayer, RandomWonGamesAreWonOnEveryRun) {
  std::mt19937 rng(20261213);
  std::size_t played = 0, reach_played = 0, env = 0, fractional = 0, preempted = 0, detected = 0, broken = 0;
  for (int g = 0; g < 150; ++g) {
    std::string xml;
    auto m = random_game(rng, xml);
    ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
    for (std::size_t k = 0; k < m->queries.size(); ++k) {
      if (!won(*m, k)) continue;
      const Played p = play_query(*m, k, 20, 1000 * g + k);
      ASSERT_EQ(p.failures, 0u) << "game " << g << ", " << m->queries[k].formula << "\n"
                                << xml << "\n"
                                << p.first_failure;
      ++played;
      env += p.environment_moves;
      fractional += p.fractional;
      preempted += p.preemptions;
      if (game::objective_of(m->queries[k]).kind != game::ObjectiveKind::reachability) continue;
      ASSERT_EQ(p.goals, p.runs) << m->queries[k].formula << "\n" << xml;
      ++reach_played;
      // Breaking it: the rule for the initial point removed.
      bool removed = false;
      const Played q = play_query(*m, k, 3, 7, [&](game::Strategy& s) {
        for (auto& state : s.states)
          for (auto it = state.rules.begin(); it != state.rules.end() && !removed; ++it)
            if (state.discrete == 0 &&
                game::contains(it->zone,
                               game::ClockValuation{1, std::vector<std::int64_t>(it->zone.dimension(), 0)})) {
              state.rules.erase(it);
              removed = true;
              break;
            }
      });
      if (removed) {
        ++broken;
        detected += q.failures == q.runs;
      }
    }
  }
  EXPECT_GT(played, 150u);
  EXPECT_GT(reach_played, 60u);
  EXPECT_GT(env, 100u);
  EXPECT_GT(fractional, 10u);
  EXPECT_GT(preempted, 10u);
  EXPECT_GT(broken, 30u);
  EXPECT_EQ(detected, broken);
}
