// Printed strategies stay inside the invariants: the zones a strategy is read
// from are extrapolated, so a rule may reach past its location's invariant;
// what is printed (within_invariants, used by strategy_text/json/dot) is every
// rule's zone intersected with the invariant, and never an empty rule.

#include <gtest/gtest.h>

#include "game_support.hpp"
#include "gotiga/report/strategy.hpp"

using namespace gotiga;
using namespace gotiga::testing;
namespace game = solver::game;

namespace {

// B (x <= 2) -> A at x == 2 (environment), A (x <= 3) -> Goal when x > 1. In A
// the lower bound 2 exceeds L(x) = 1, so LU extrapolation drops x <= 3 from
// the explored zone of A, and the strategy's rule there said "2 <= x".
const char* const past_invariant = R"(<nta>
<declaration>clock x;</declaration>
<template><name>P</name>
<location id="b"><name>B</name><label kind="invariant">x &lt;= 2</label></location>
<location id="a"><name>A</name><label kind="invariant">x &lt;= 3</label></location>
<location id="g"><name>Goal</name></location>
<init ref="b"/>
<transition controllable="false"><source ref="b"/><target ref="a"/><label kind="guard">x == 2</label></transition>
<transition><source ref="a"/><target ref="g"/><label kind="guard">x &gt; 1</label></transition>
</template>
<system>system P;</system>
<queries><query><formula>control: A&lt;&gt; P.Goal</formula></query>
<query><formula>control: A[] not P.Goal</formula></query></queries>
</nta>)";

// Checks every control query of `m`; counts in `outside` the rules of the
// unrestricted strategies that had points outside their invariant.
void expect_printed_within_invariants(const LoadedModel& m, const std::string& name, std::size_t& outside) {
  for (std::size_t k = 0; k < m.queries.size(); ++k) {
    if (!is_control_query(m.queries[k])) continue;
    SolvedGame g = solve_game(m, k);
    const game::Strategy strategy = game::extract_strategy(*g.graph, g.result);
    const game::Strategy printed = game::within_invariants(*g.graph, strategy);
    std::size_t next = 0;
    for (const auto& state : strategy.states) {
      const zones::DBM& invariant = g.graph->invariant(state.discrete);
      const game::StateStrategy* shown =
          next < printed.states.size() && printed.states[next].discrete == state.discrete
              ? &printed.states[next++]
              : nullptr;
      std::size_t shown_rule = 0;
      for (const auto& rule : state.rules) {
        zones::Federation inside = rule.zone;
        inside.intersect(invariant);
        if (!rule.zone.is_subset_of(invariant)) ++outside;
        if (inside.is_empty()) continue;  // dropped
        ASSERT_NE(shown, nullptr) << name << " query " << k + 1 << ": a state with a reachable rule is gone";
        ASSERT_LT(shown_rule, shown->rules.size()) << name << " query " << k + 1;
        const auto& p = shown->rules[shown_rule++];
        EXPECT_EQ(p.transition, rule.transition) << name << " query " << k + 1;
        EXPECT_FALSE(p.zone.is_empty()) << name << " query " << k + 1;
        EXPECT_TRUE(p.zone.is_subset_of(invariant))
            << name << " query " << k + 1 << ": " << game::federation_text(*g.graph, p.zone);
        EXPECT_TRUE(p.zone.set_equals(inside)) << name << " query " << k + 1;
      }
      if (shown) {
        EXPECT_EQ(shown_rule, shown->rules.size()) << name << " query " << k + 1;
      }
    }
    EXPECT_EQ(next, printed.states.size()) << name << " query " << k + 1 << ": a printed state has no rule";
  }
}

}  // namespace

TEST(StrategyInvariants, ExtrapolatedRuleIsCutToTheInvariant) {
  auto m = load_text(past_invariant);
  ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
  std::size_t outside = 0;
  expect_printed_within_invariants(*m, "past_invariant", outside);
  EXPECT_GT(outside, 0u) << "the model no longer reaches past its invariant: the test checks nothing";
  SolvedGame g = solve_game(*m, 0);
  ASSERT_TRUE(g.result.winning);
  const std::string text = report::strategy_text(*g.graph, game::extract_strategy(*g.graph, g.result));
  EXPECT_NE(text.find("When you are in (2 <= x && x <= 3),"), std::string::npos) << text;
}

TEST(StrategyInvariants, CorpusGamesAndExamples) {
  std::vector<std::string> models = {std::string(GOTIGA_SOURCE_DIR) + "/examples/uppaal/robot-door.xml"};
  for (const char* name : {"concur05", "toy11", "toy18", "rescue01", "boxescontrol-cav07"})
    models.push_back(corpus_path(std::string("tiga/") + name + ".xml"));
  for (const auto& path : models) {
    auto m = load_file(path);
    ASSERT_FALSE(m->diagnostics.has_errors()) << path << "\n" << diagnostics_text(m->diagnostics);
    std::size_t outside = 0;
    expect_printed_within_invariants(*m, path, outside);
  }
}
