// Differential test of the time-optimal solver against an independent brute
// force written for this test: on small random one-clock games with integer
// constants, the minimax value of the discretised game in which both players
// act only at multiples of 1/k (ties to the environment, forced moves, a
// target's invariant must hold), computed by value iteration on (location,
// x·k) with x capped above the largest constant. The discretised value is
// the dense one when that is attained, one step 1/k later when it is an
// infimum (k = 2 and 3), with and without strict guards.

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "game_support.hpp"
#include "gotiga/solver/game/time_optimal.hpp"

using namespace gotiga;
using namespace gotiga::testing;
namespace game = solver::game;

namespace {

constexpr int max_constant = 3;
constexpr std::int64_t infinity = std::numeric_limits<std::int64_t>::max() / 4;

struct Bound {
  int op = 0;  // 0 <, 1 <=, 2 ==, 3 >=, 4 >
  int constant = 0;
};
const char* op_text[] = {"<", "<=", "==", ">=", ">"};

struct RandomEdge {
  int source = 0, target = 0;
  std::vector<Bound> guard;
  bool reset = false;
  bool controllable = true;
};

struct RandomGame {
  int locations = 0;
  std::vector<int> invariant;  // x <= c, -1: none
  std::vector<RandomEdge> edges;
};

bool holds(const std::vector<Bound>& guard, std::int64_t i, int k) {
  for (const Bound& b : guard) {
    const std::int64_t c = std::int64_t{b.constant} * k;
    const bool ok = b.op == 0 ? i < c : b.op == 1 ? i <= c : b.op == 2 ? i == c : b.op == 3 ? i >= c : i > c;
    if (!ok) return false;
  }
  return true;
}

RandomGame random_game(std::mt19937& rng, bool strict) {
  RandomGame g;
  g.locations = 3 + static_cast<int>(rng() % 3);
  for (int l = 0; l < g.locations; ++l)
    g.invariant.push_back(rng() % 3 == 0 ? 1 + static_cast<int>(rng() % 3) : -1);
  const int edges = g.locations + static_cast<int>(rng() % (2 * g.locations));
  for (int e = 0; e < edges; ++e) {
    RandomEdge edge;
    edge.source = static_cast<int>(rng() % (g.locations - 1));  // nothing leaves the goal
    edge.target = static_cast<int>(rng() % g.locations);
    const int bounds = static_cast<int>(rng() % 3);
    for (int b = 0; b < bounds; ++b) {
      int op = static_cast<int>(rng() % 5);
      if (!strict && (op == 0 || op == 4)) op = op == 0 ? 1 : 3;
      edge.guard.push_back({op, static_cast<int>(rng() % (max_constant + 1))});
    }
    edge.reset = rng() % 3 == 0;
    edge.controllable = rng() % 2 == 0;
    g.edges.push_back(edge);
  }
  return g;
}

std::unique_ptr<LoadedModel> load(const RandomGame& g, std::string& xml) {
  Tmpl t;
  t.name = "P";
  t.declarations = "clock x;";
  for (int l = 0; l < g.locations; ++l)
    t.locations.push_back(
        {"L" + std::to_string(l), g.invariant[l] < 0 ? "" : "x<=" + std::to_string(g.invariant[l])});
  for (const auto& e : g.edges) {
    Edge edge;
    edge.source = "L" + std::to_string(e.source);
    edge.target = "L" + std::to_string(e.target);
    for (const Bound& b : e.guard)
      edge.guard +=
          (edge.guard.empty() ? "" : " && ") + std::string("x") + op_text[b.op] + std::to_string(b.constant);
    if (e.reset) edge.assign = "x=0";
    edge.controllable = e.controllable;
    t.edges.push_back(edge);
  }
  xml = make_xml("", {t}, "system P;");
  return load_text(xml, {"control_t*: A<> P.L" + std::to_string(g.locations - 1)});
}

// The discretised game's value from (L0, x = 0), in steps of 1/k (infinity: lost).
std::int64_t discretised_value(const RandomGame& g, int k) {
  const std::int64_t cap = std::int64_t{max_constant + 1} * k;  // every x > max_constant is alike
  const int goal = g.locations - 1;
  auto index = [&](int l, std::int64_t i) { return static_cast<std::size_t>(l * (cap + 1) + i); };
  auto invariant_holds = [&](int l, std::int64_t i) {
    return g.invariant[l] < 0 || i <= std::int64_t{g.invariant[l]} * k;
  };
  std::vector<std::int64_t> value(static_cast<std::size_t>(g.locations * (cap + 1)), infinity);
  for (std::int64_t i = 0; i <= cap; ++i) value[index(goal, i)] = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (int l = 0; l < goal; ++l)
      for (std::int64_t i = 0; i <= cap; ++i) {
        if (!invariant_holds(l, i)) continue;
        std::int64_t environment = -1;  // the environment's best move now (-1: none)
        std::vector<std::int64_t> controller;
        for (const auto& e : g.edges) {
          if (e.source != l || !holds(e.guard, i, k)) continue;
          const std::int64_t j = e.reset ? 0 : i;
          if (!invariant_holds(e.target, j)) continue;
          const std::int64_t v = value[index(e.target, j)];
          if (e.controllable)
            controller.push_back(v);
          else
            environment = std::max(environment, v);
        }
        std::int64_t best = infinity;
        for (std::int64_t v : controller) best = std::min(best, std::max(v, environment));
        const std::int64_t later = std::min(i + 1, cap);
        const bool can_wait = invariant_holds(l, later);  // convex: all the way from i
        if (can_wait)
          best = std::min(best, std::max(std::min(infinity, 1 + value[index(l, later)]), environment));
        if (controller.empty() && !can_wait && environment >= 0) best = environment;  // forced
        best = std::min(best, infinity);
        if (best < value[index(l, i)]) {
          value[index(l, i)] = best;
          changed = true;
        }
      }
  }
  return value[index(0, 0)];
}

void compare(bool strict, int games, std::uint32_t seed) {
  std::mt19937 rng(seed);
  int won = 0, infima = 0;
  for (int n = 0; n < games; ++n) {
    const RandomGame g = random_game(rng, strict);
    std::string xml;
    auto m = load(g, xml);
    ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics) << xml;
    auto solved = game::solve_time_optimal(m->system, m->queries.at(0));
    ASSERT_FALSE(solved->limit);
    for (int k : {2, 3}) {
      const std::int64_t brute = discretised_value(g, k);
      if (!solved->winning) {
        EXPECT_EQ(brute, infinity) << "k=" << k << " game " << n << "\n" << xml;
        continue;
      }
      const std::int64_t expected = solved->value * k + (solved->attained ? 0 : 1);
      EXPECT_EQ(brute, expected) << "k=" << k << " dense value " << solved->value
                                 << (solved->attained ? " attained" : " not attained") << ", game " << n
                                 << "\n"
                                 << xml;
    }
    won += solved->winning;
    infima += solved->winning && !solved->attained;
  }
  EXPECT_GT(won, games / 10);
  if (strict) {
    EXPECT_GT(infima, 0);
  }
}

}  // namespace

TEST(TimeOptimalDifferential, NonStrictGuardsMatchTheDiscretisedGame) {
  compare(false, 300, 11);
}

TEST(TimeOptimalDifferential, StrictGuardsMatchTheDiscretisedGame) {
  compare(true, 300, 23);
}
