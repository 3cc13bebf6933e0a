// verify_controller (solver/game/verified_controller.hpp) on small games,
// one per status it decides, and report::controller_report's text for each:
// a lost game has no controller; a strategy that must act inside an open
// time interval passes only with strict invariants, so a file for UPPAAL is
// refused; a plain won game passes and can be written.

#include "gotiga/solver/game/verified_controller.hpp"

#include <gtest/gtest.h>

#include "game_support.hpp"
#include "gotiga/report/controller.hpp"
#include "gotiga/solver/game/strategy.hpp"

using namespace gotiga;
using namespace gotiga::testing;
namespace game = solver::game;
using Status = game::VerifiedController::Status;

namespace {

struct Verified {
  bool won = false;
  game::VerifiedController controller;
};

Verified verify(const Tmpl& t, const std::string& query) {
  auto m = load_text(make_xml("", {t}, "system P;"), {query});
  EXPECT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
  SolvedGame g = solve_game(*m, 0);
  const game::Strategy strategy = game::extract_strategy(*g.graph, g.result);
  return {g.result.winning,
          game::verify_controller(*g.graph, g.result, strategy, game::objective_of(m->queries[0]), {})};
}

// A -(c, x>=1)-> Goal: the controller waits until 1 and moves.
Tmpl closed_interval_game() {
  Tmpl t{"P", "clock x;", {{"A", ""}, {"Goal", ""}}, {}, ""};
  t.edges.push_back({"A", "Goal", "x>=1", "", "", "", true});
  return t;
}

// A -(c, 1<x<2)-> Goal, A -(u, x>=2)-> Sink: the controller must move
// strictly between 1 and 2; only a strict invariant x < 2 forces that.
Tmpl open_interval_game() {
  Tmpl t{"P", "clock x;", {{"A", ""}, {"Goal", ""}, {"Sink", ""}}, {}, ""};
  t.edges.push_back({"A", "Goal", "x>1 && x<2", "", "", "", true});
  t.edges.push_back({"A", "Sink", "x>=2", "", "", "", false});
  return t;
}

// A -(c, x>=2)-> Goal, A -(u, x<2)-> Sink: the environment moves first.
Tmpl lost_game() {
  Tmpl t{"P", "clock x;", {{"A", ""}, {"Goal", ""}, {"Sink", ""}}, {}, ""};
  t.edges.push_back({"A", "Goal", "x>=2", "", "", "", true});
  t.edges.push_back({"A", "Sink", "x<2", "", "", "", false});
  return t;
}

}  // namespace

TEST(VerifiedController, ALostGameHasNoController) {
  const Verified v = verify(lost_game(), "control: A<> P.Goal");
  ASSERT_FALSE(v.won);
  EXPECT_EQ(v.controller.status, Status::none);
  EXPECT_FALSE(v.controller.writable());
  EXPECT_TRUE(v.controller.rebuilds.empty());
  const report::ControllerReport r = report::controller_report(v.controller, "out.xml");
  EXPECT_EQ(r.status, "none");
  EXPECT_EQ(r.text, "no controller: the controller cannot win this game");
  EXPECT_EQ(r.json, "");
}

TEST(VerifiedController, AClosedIntervalPassesAndIsWritable) {
  const Verified v = verify(closed_interval_game(), "control: A<> P.Goal");
  ASSERT_TRUE(v.won);
  EXPECT_EQ(v.controller.status, Status::passed) << v.controller.last().reason;
  EXPECT_TRUE(v.controller.loop.strict_invariants.empty());
  EXPECT_TRUE(v.controller.writable());
  EXPECT_FALSE(v.controller.independent);
  const report::ControllerReport r = report::controller_report(v.controller, "out.xml");
  EXPECT_EQ(r.status, "passed");
  EXPECT_EQ(r.text.rfind("Re-verification: passed (closed loop plant || ", 0), 0u) << r.text;
  EXPECT_NE(r.text.find("\nController written to out.xml ("), std::string::npos) << r.text;
  EXPECT_EQ(r.json.rfind("{\"status\": \"passed\"", 0), 0u) << r.json;
  EXPECT_NE(r.json.find("\"file\": \"out.xml\""), std::string::npos) << r.json;
  EXPECT_EQ(r.json.find("strict_invariants"), std::string::npos) << r.json;
}

TEST(VerifiedController, AnOpenIntervalPassesOnlyWithStrictInvariants) {
  const Verified v = verify(open_interval_game(), "control: A<> P.Goal");
  ASSERT_TRUE(v.won);
  EXPECT_EQ(v.controller.status, Status::passed) << v.controller.last().reason;
  ASSERT_FALSE(v.controller.loop.strict_invariants.empty());
  EXPECT_FALSE(v.controller.writable());
  ASSERT_FALSE(v.controller.rebuilds.empty());
  EXPECT_NE(v.controller.rebuilds.back().find("rebuilt with strict invariants"), std::string::npos)
      << v.controller.rebuilds.back();
  // Without a file: passed, and the strict invariants are said.
  const report::ControllerReport kept = report::controller_report(v.controller, "");
  EXPECT_EQ(kept.status, "passed");
  EXPECT_NE(kept.text.find("its closed loop needs strict invariants (" +
                           v.controller.loop.strict_invariants.front()),
            std::string::npos)
      << kept.text;
  EXPECT_NE(kept.json.find("\"strict_invariants\": "), std::string::npos) << kept.json;
  // With a file: refused, naming the bound; nothing says it was written.
  const report::ControllerReport refused = report::controller_report(v.controller, "out.xml");
  EXPECT_EQ(refused.status, "refused");
  EXPECT_EQ(refused.text.rfind("cannot write the controller as a UPPAAL automaton: the strategy must act "
                               "inside an open time interval",
                               0),
            0u)
      << refused.text;
  EXPECT_NE(refused.text.find("(" + v.controller.loop.strict_invariants.front() + ")"), std::string::npos)
      << refused.text;
  EXPECT_EQ(refused.text.find("written to"), std::string::npos) << refused.text;
  // The JSON still reports the re-verification of the strict-invariant closed
  // loop, under the status "refused" with the reason, and names no file.
  EXPECT_EQ(refused.json.rfind("{\"status\": \"refused\", \"export_seconds\": ", 0), 0u) << refused.json;
  EXPECT_NE(refused.json.find("\"reason\": \"cannot write the controller"), std::string::npos)
      << refused.json;
  EXPECT_NE(refused.json.find("\"strict_invariants\": 1"), std::string::npos) << refused.json;
  EXPECT_EQ(refused.json.find("out.xml"), std::string::npos) << refused.json;
}

TEST(VerifiedController, AnIndependentCheckDecidesTheStatus) {
  const Verified plain = verify(closed_interval_game(), "control: A<> P.Goal");
  ASSERT_EQ(plain.controller.status, Status::passed);
  auto m = load_text(make_xml("", {closed_interval_game()}, "system P;"), {"control: A<> P.Goal"});
  SolvedGame g = solve_game(*m, 0);
  const game::Strategy strategy = game::extract_strategy(*g.graph, g.result);
  const auto failing = [](const game::ClosedLoop&) {
    game::RecheckResult r;
    r.status = game::RecheckResult::Status::failed;
    r.reason = "deliberately failed";
    return r;
  };
  const game::VerifiedController v =
      game::verify_controller(*g.graph, g.result, strategy, game::objective_of(m->queries[0]), {}, failing);
  EXPECT_EQ(v.status, Status::failed);
  ASSERT_TRUE(v.independent);
  EXPECT_TRUE(v.recheck.passed());
  const report::ControllerReport r = report::controller_report(v, "");
  EXPECT_EQ(r.status, "failed");
  EXPECT_EQ(r.text, "Re-verification: FAILED: constraints (fresh observers): deliberately failed");
}

// verify_controller re-checks the closed loop with the system that building
// it type-checked: a strategy whose take rule is removed (the controller
// waits at x == 1 with nothing to do) still fails, with the recheck's reason.
TEST(VerifiedController, ARemovedTakeRuleFails) {
  auto m = load_text(make_xml("", {closed_interval_game()}, "system P;"), {"control: A<> P.Goal"});
  ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
  SolvedGame g = solve_game(*m, 0);
  ASSERT_TRUE(g.result.winning);
  game::Strategy strategy = game::extract_strategy(*g.graph, g.result);
  for (auto& state : strategy.states)
    std::erase_if(state.rules, [](const game::StrategyRule& rule) { return rule.transition.has_value(); });
  const game::VerifiedController v =
      game::verify_controller(*g.graph, g.result, strategy, game::objective_of(m->queries[0]), {});
  EXPECT_EQ(v.status, Status::failed);
  EXPECT_FALSE(v.recheck.reason.empty());
  EXPECT_FALSE(v.recheck.checks.empty());
}
