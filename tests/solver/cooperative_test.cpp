// Cooperative queries (E<> control:): small games whose answers are derived
// by hand, and random one-clock games against a brute-force search written
// here: with one clock and integer constants, the plays whose delays are
// multiples of 1/2 meet every region, so a search over (location, 2x) with
// x capped past the largest constant decides exactly which points can reach
// the goal with both players helping.

#include "gotiga/solver/game/cooperative.hpp"

#include <gtest/gtest.h>

#include <map>
#include <queue>
#include <random>
#include <set>

#include "game_support.hpp"

using namespace gotiga;
using namespace gotiga::testing;
namespace game = solver::game;

namespace {

game::SolvedCooperative cooperative(const LoadedModel& m, std::size_t k) {
  return game::solve_cooperative(m.system, m.queries.at(k));
}

// The sets of location `name` (of process 0).
const game::CooperativeState* state_of(const LoadedModel& m, const game::SolvedCooperative& s,
                                       const std::string& name) {
  for (const auto& state : s.states_by_discrete) {
    const auto location = s.graph->store().locations(state.discrete)[0];
    if (m.system.processes[0].locations[static_cast<std::size_t>(location)].name == name) return &state;
  }
  return nullptr;
}

// x = twice_x / 2 in `f` (dimension 2: the reference clock and x).
bool holds_at(const zones::Federation& f, std::int64_t twice_x) {
  return f.contains(std::vector<std::int64_t>{0, twice_x}, 2);
}

}  // namespace

TEST(CooperativeQuery, ParsesAsItsOwnKind) {
  auto m = one_clock_game({{"A", ""}, {"Goal", ""}}, {{"A", "Goal", "", "", "", "", false}},
                          {"E<> control: A<> P.Goal", "E<> control: A[ not P.A U P.Goal ]"});
  ASSERT_EQ(m->queries.size(), 2u);
  EXPECT_EQ(m->queries[0].kind, lang::QueryKind::cooperative_reach);
  EXPECT_EQ(m->queries[1].kind, lang::QueryKind::cooperative_until);
  EXPECT_TRUE(lang::is_control_query(m->queries[0].kind));
}

// TIGA manual Fig. 3: the environment is never forced to take its edge into
// the goal, so the plain game is lost; with its help the goal is reached.
TEST(CooperativeQuery, EnvironmentEdgeIntoGoalIsOnlyPossible) {
  auto m = one_clock_game({{"A", ""}, {"Goal", ""}}, {{"A", "Goal", "", "", "", "", false}},
                          {"E<> control: A<> P.Goal"});
  const auto s = cooperative(*m, 0);
  EXPECT_TRUE(s.possible);
  EXPECT_FALSE(s.guaranteed);
}

TEST(CooperativeQuery, ControllerEdgeIntoGoalIsGuaranteed) {
  auto m = one_clock_game({{"A", ""}, {"Goal", ""}}, {{"A", "Goal", "x>=1", "", "", "", true}},
                          {"E<> control: A<> P.Goal"});
  const auto s = cooperative(*m, 0);
  EXPECT_TRUE(s.possible);
  EXPECT_TRUE(s.guaranteed);
}

// An invariant forces the environment's edge at its bound (Fig. 4): guaranteed.
// With a second environment edge to Bad at the same bound it may choose Bad:
// only possible.
TEST(CooperativeQuery, ForcedEdgeGuaranteesAndTiesLeaveItPossible) {
  auto forced = one_clock_game({{"A", "x<=2"}, {"Goal", ""}}, {{"A", "Goal", "x>=2", "", "", "", false}},
                               {"E<> control: A<> P.Goal"});
  EXPECT_TRUE(cooperative(*forced, 0).guaranteed);
  auto tie =
      one_clock_game({{"A", "x<=2"}, {"Goal", ""}, {"Bad", ""}},
                     {{"A", "Goal", "x>=2", "", "", "", false}, {"A", "Bad", "x>=2", "", "", "", false}},
                     {"E<> control: A<> P.Goal"});
  const auto s = cooperative(*tie, 0);
  EXPECT_TRUE(s.possible);
  EXPECT_FALSE(s.guaranteed);
}

// Unreachable goal: the environment's edge needs x > 3 and the invariant stops x at 2.
TEST(CooperativeQuery, GoalBeyondTheInvariantIsNotPossible) {
  auto m = one_clock_game({{"A", "x<=2"}, {"Goal", ""}}, {{"A", "Goal", "x>3", "", "", "", false}},
                          {"E<> control: A<> P.Goal"});
  const auto s = cooperative(*m, 0);
  EXPECT_FALSE(s.possible);
  EXPECT_FALSE(s.guaranteed);
}

// A[ p U q ]: the only way to the goal passes through Bad, which violates p.
TEST(CooperativeQuery, UntilForbidsThePathThroughViolatingStates) {
  auto m = one_clock_game({{"A", ""}, {"Bad", ""}, {"Goal", ""}},
                          {{"A", "Bad", "", "", "", "", false}, {"Bad", "Goal", "", "", "", "", false}},
                          {"E<> control: A[ not P.Bad U P.Goal ]", "E<> control: A<> P.Goal"});
  EXPECT_FALSE(cooperative(*m, 0).possible);
  EXPECT_TRUE(cooperative(*m, 1).possible);
  // And a clock bound in p: the goal is taken at x >= 2, p needs x < 2 until then.
  auto timed = one_clock_game({{"A", ""}, {"Goal", ""}}, {{"A", "Goal", "x>=2", "", "", "", false}},
                              {"E<> control: A[ P.x < 2 U P.Goal ]", "E<> control: A[ P.x <= 2 U P.Goal ]"});
  EXPECT_FALSE(cooperative(*timed, 0).possible);
  EXPECT_TRUE(cooperative(*timed, 1).possible);
}

// Per state: the controller's edge wins alone while x <= 1; afterwards only
// the environment's edge (x > 1) leads to the goal.
TEST(CooperativeQuery, PerStateGuaranteedAndPossiblePoints) {
  auto m = one_clock_game({{"A", ""}, {"Goal", ""}},
                          {{"A", "Goal", "x<=1", "", "", "", true}, {"A", "Goal", "x>1", "", "", "", false}},
                          {"E<> control: A<> P.Goal"});
  const auto s = cooperative(*m, 0);
  EXPECT_TRUE(s.guaranteed);
  const auto* a = state_of(*m, s, "A");
  ASSERT_NE(a, nullptr);
  EXPECT_TRUE(holds_at(a->guaranteed, 2));  // x = 1
  EXPECT_FALSE(holds_at(a->possible, 2));
  EXPECT_FALSE(holds_at(a->guaranteed, 3));  // x = 1.5
  EXPECT_TRUE(holds_at(a->possible, 3));
  // The possible points' rule hopes for the environment's edge.
  bool hopes = false;
  for (const auto& state : s.cooperative_strategy)
    for (const auto& rule : state.rules) hopes |= rule.transition.has_value() && !rule.controllable;
  EXPECT_TRUE(hopes);
}

namespace {

std::string location_name(int l) {
  std::string name = "L";
  name += std::to_string(l);
  return name;
}

// Brute force: which grid points (location, 2x) can reach the goal location
// while staying out of `avoid` (-1: none), moving by half-unit delays and edges.
enum class Comparison { less, at_most, equal, at_least, greater };

struct GridGame {
  struct GridEdge {
    int source, target;
    std::vector<std::pair<Comparison, int>> guard;  // x (comparison) constant
    bool reset;
  };
  int locations = 0;
  std::vector<int> invariant;  // upper bound on x, -1: none
  std::vector<GridEdge> edges;
  int max_constant = 0;

  static bool compare(Comparison op, int twice_x, int c) {
    const int v = twice_x, w = 2 * c;
    switch (op) {
      case Comparison::less:
        return v < w;
      case Comparison::at_most:
        return v <= w;
      case Comparison::equal:
        return v == w;
      case Comparison::at_least:
        return v >= w;
      case Comparison::greater:
        break;
    }
    return v > w;
  }
  int cap() const { return 2 * max_constant + 1; }  // "x > max_constant"
  bool invariant_holds(int l, int twice_x) const { return invariant[l] < 0 || twice_x <= 2 * invariant[l]; }
  std::vector<std::pair<int, int>> successors(int l, int twice_x) const {
    std::vector<std::pair<int, int>> out;
    const int later = std::min(twice_x + 1, cap());
    if (invariant_holds(l, later)) out.push_back({l, later});
    for (const auto& e : edges) {
      if (e.source != l) continue;
      bool enabled = true;
      for (const auto& [op, c] : e.guard) enabled = enabled && compare(op, twice_x, c);
      const int target_x = e.reset ? 0 : twice_x;
      if (enabled && invariant_holds(e.target, target_x)) out.push_back({e.target, target_x});
    }
    return out;
  }
  // Reachable grid points, and those among them from which `goal` is reachable avoiding `avoid`.
  std::map<std::pair<int, int>, bool> solve(int goal, int avoid) const {
    std::set<std::pair<int, int>> seen{{0, 0}};
    std::queue<std::pair<int, int>> work;
    work.push({0, 0});
    while (!work.empty()) {
      auto [l, v] = work.front();
      work.pop();
      for (auto s : successors(l, v))
        if (seen.insert(s).second) work.push(s);
    }
    std::map<std::pair<int, int>, bool> can;
    for (auto s : seen) can[s] = s.first == goal;
    for (bool changed = true; changed;) {
      changed = false;
      for (auto s : seen) {
        if (can[s] || s.first == avoid) continue;
        for (auto t : successors(s.first, s.second))
          if (can.count(t) && can[t]) {
            can[s] = changed = true;
            break;
          }
      }
    }
    return can;
  }
};

}  // namespace

TEST(CooperativeQuery, AgreesWithBruteForceOnRandomOneClockGames) {
  static const char* spellings[] = {"<", "<=", "==", ">=", ">"};  // in the order of Comparison
  std::mt19937 rng(18);
  int possible_games = 0, impossible_games = 0;
  for (int round = 0; round < 150; ++round) {
    GridGame grid;
    grid.locations = 3 + static_cast<int>(rng() % 3);
    Tmpl t{"P", "clock x;", {}, {}, ""};
    for (int l = 0; l < grid.locations; ++l) {
      const int bound = rng() % 3 == 0 ? 1 + static_cast<int>(rng() % 3) : -1;
      grid.invariant.push_back(bound);
      grid.max_constant = std::max(grid.max_constant, bound);
      t.locations.push_back({location_name(l), bound < 0 ? "" : "x<=" + std::to_string(bound)});
    }
    const int edge_count = grid.locations + static_cast<int>(rng() % grid.locations);
    for (int k = 0; k < edge_count; ++k) {
      GridGame::GridEdge e{static_cast<int>(rng() % grid.locations),
                           static_cast<int>(rng() % grid.locations),
                           {},
                           rng() % 3 == 0};
      std::string guard;
      for (int g = static_cast<int>(rng() % 3); g > 0; --g) {
        const auto op = static_cast<Comparison>(rng() % 5);
        const int c = static_cast<int>(rng() % 4);
        grid.max_constant = std::max(grid.max_constant, c);
        e.guard.push_back({op, c});
        if (!guard.empty()) guard += " && ";
        guard += "x" + std::string(spellings[static_cast<int>(op)]) + std::to_string(c);
      }
      grid.edges.push_back(e);
      t.edges.push_back({location_name(e.source), location_name(e.target), guard, "", e.reset ? "x=0" : "",
                         "", rng() % 2 == 0});
    }
    const int goal = grid.locations - 1, avoid = grid.locations - 2;
    const std::string goal_name = "P." + location_name(goal), avoid_name = "P." + location_name(avoid);
    auto m = load_text(
        make_xml("", {t}, "system P;"),
        {"E<> control: A<> " + goal_name, "E<> control: A[ not " + avoid_name + " U " + goal_name + " ]"});
    ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
    for (std::size_t k = 0; k < 2; ++k) {
      const auto brute = grid.solve(goal, k == 0 ? -1 : avoid);
      const auto s = cooperative(*m, k);
      EXPECT_EQ(s.possible, brute.at({0, 0})) << "round " << round << " query " << k;
      (s.possible ? possible_games : impossible_games)++;
      // Every reachable grid point: in the solver's sets iff the search says so.
      for (const auto& [point, can] : brute) {
        bool in_sets = false;
        for (const auto& state : s.states_by_discrete) {
          if (s.graph->store().locations(state.discrete)[0] != point.first) continue;
          in_sets |= holds_at(state.guaranteed | state.possible, point.second);
        }
        EXPECT_EQ(in_sets, can) << "round " << round << " query " << k << " at L" << point.first
                                << ", x = " << point.second / 2.0;
      }
      // The controller alone wins from the initial state iff the plain game says so.
      EXPECT_EQ(s.guaranteed, won(*m, k)) << "round " << round << " query " << k;
    }
  }
  // The random games exercise both answers.
  EXPECT_GT(possible_games, 20);
  EXPECT_GT(impossible_games, 20);
}
