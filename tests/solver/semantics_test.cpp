// One small hand-made model per semantic rule, with answers known by hand.

#include <gtest/gtest.h>

#include "gotiga/report/verification.hpp"
#include "gotiga/solver/semantics/zone_graph.hpp"
#include "solver_test_support.hpp"

// The models below are aggregates with most fields left empty on purpose.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

using namespace gotiga;
using namespace gotiga::testing;

TEST(Semantics, CommittedBeatsUrgentBeatsDelay) {
  // P starts committed, Q urgent, R waits for x >= 1.
  Tmpl p{"P", "", {{"C0", "", false, true}, {"C1"}}, {{"C0", "C1"}}};
  Tmpl q{"Q", "", {{"U0", "", true}, {"U1"}}, {{"U0", "U1"}}};
  Tmpl r{"R", "clock x;", {{"A"}, {"B"}}, {{"A", "B", "x >= 1"}}};
  auto m = load_model("", {p, q, r}, "system P, Q, R;",
                      {"E<> Q.U1 and P.C0",          // Q cannot move while P is committed
                       "E<> P.C1 and Q.U1",          // both moves happen
                       "E<> R.B and Q.U0",           // no delay while Q is urgent
                       "E<> R.B and P.C0",           // no delay while P is committed
                       "E<> R.B",                    // after both left, time passes
                       "A[] (Q.U0 imply R.x == 0)",  // time is frozen while Q is urgent
                       "E<> P.C1 and Q.U0"});        // P may leave first
  EXPECT_EQ(verdicts(*m), "NSNNSSS");
}

TEST(Semantics, UrgentChannelForbidsDelayWhileTheSyncIsEnabled) {
  Tmpl p{"P", "", {{"A"}, {"B"}}, {{"A", "B", "", "c!"}}};
  Tmpl q{"Q", "", {{"A"}, {"B"}}, {{"A", "B", "", "c?"}}};
  Tmpl r{"R", "clock x;", {{"A"}, {"B"}}, {{"A", "B", "x >= 1"}}};
  auto m = load_model("urgent chan c;", {p, q, r}, "system P, Q, R;", {"E<> R.B and P.A", "E<> R.B and P.B"});
  EXPECT_EQ(verdicts(*m), "NS");
  // Without the receiver the urgent sync is not enabled: time passes.
  auto alone = load_model("urgent chan c;", {p, r}, "system P, R;", {"E<> R.B and P.A"});
  EXPECT_EQ(verdicts(*alone), "S");
}

TEST(Semantics, BroadcastReceiversWithFalseGuardsStayBehindAndUpdatesRunSenderFirst) {
  Tmpl s{"S", "", {{"s0"}, {"s1"}}, {{"s0", "s1", "", "b!", "v = 1"}}};
  Tmpl r1{
      "R1", "", {{"r0"}, {"r1"}}, {{"r0", "r1", "v == 1", "b?"}}};  // guard read before the sender's update
  Tmpl r2{"R2", "", {{"r0"}, {"r1"}}, {{"r0", "r1", "", "b?", "w = v"}}};
  auto m = load_model(
      "broadcast chan b; int v = 0; int w = 0;", {s, r1, r2}, "system S, R1, R2;",
      {"E<> S.s1 and R2.r1 and R1.r0", "E<> R1.r1", "E<> S.s1 and R2.r0", "A[] S.s1 imply w == 1"});
  EXPECT_EQ(verdicts(*m), "SNNS");
}

TEST(Semantics, BroadcastReceiverWithClockGuardSplitsTheZone) {
  // Sender fires at x <= 3; the receiver takes part exactly when y >= 2 (x == y).
  Tmpl s{"S", "clock x;", {{"s0", "x <= 3"}, {"s1"}}, {{"s0", "s1", "x <= 3", "b!"}}};
  Tmpl r{"R", "clock y;", {{"r0"}, {"r1"}}, {{"r0", "r1", "y >= 2", "b?"}}};
  auto m = load_model("broadcast chan b;", {s, r}, "system S, R;",
                      {"E<> S.s1 and R.r1", "E<> S.s1 and R.r0", "A[] (S.s1 and R.r1) imply S.x >= 2",
                       "A[] (S.s1 and R.r0) imply S.x < 2 or S.x > 3"});
  EXPECT_EQ(verdicts(*m).substr(0, 3), "SSS");
  // After the step both clocks keep running, so "x < 2 at the sync" is not a
  // state property; check the split at the sync instead with a fast sender:
  Tmpl fast{"S", "clock x;", {{"s0"}, {"s1"}}, {{"s0", "s1", "x < 1", "b!"}}};
  auto m2 =
      load_model("broadcast chan b;", {fast, r}, "system S, R;", {"E<> S.s1 and R.r1", "E<> S.s1 and R.r0"});
  EXPECT_EQ(verdicts(*m2), "NS");
}

TEST(Semantics, SelectBindsEveryValue) {
  Tmpl p{"P", "", {{"A"}, {"B"}}, {{"A", "B", "i != 2", "", "v = i", "i : int[0,3]"}}};
  auto m =
      load_model("int[0,5] v = 5;", {p}, "system P;",
                 {"E<> P.B and v == 3", "E<> P.B and v == 0", "E<> P.B and v == 2", "A[] P.B imply v <= 3"});
  EXPECT_EQ(verdicts(*m), "SSNS");
}

TEST(Semantics, ChannelArraysIndexedByExpressions) {
  Tmpl p{"P", "", {{"A"}, {"B"}}, {{"A", "B", "", "c[k + 1]!"}}};
  Tmpl q{"Q", "", {{"A"}, {"B0"}, {"B1"}}, {{"A", "B0", "", "c[0]?"}, {"A", "B1", "", "c[1]?"}}};
  auto m = load_model("chan c[2]; int k = 0;", {p, q}, "system P, Q;", {"E<> Q.B0", "E<> Q.B1"});
  EXPECT_EQ(verdicts(*m), "NS");
}

TEST(Semantics, TargetInvariantDisablesAnEdge) {
  Tmpl no_reset{"P", "clock x;", {{"A"}, {"B", "x <= 1"}}, {{"A", "B", "x >= 2"}}};
  Tmpl reset{"P", "clock x;", {{"A"}, {"B", "x <= 1"}}, {{"A", "B", "x >= 2", "", "x = 0"}}};
  Tmpl discrete{"P", "", {{"A"}, {"B", "v > 0"}}, {{"A", "B"}}};
  EXPECT_EQ(verdicts(*load_model("", {no_reset}, "system P;", {"E<> P.B"})), "N");
  EXPECT_EQ(verdicts(*load_model("", {reset}, "system P;", {"E<> P.B"})), "S");
  EXPECT_EQ(verdicts(*load_model("int v = 0;", {discrete}, "system P;", {"E<> P.B"})), "N");
}

TEST(Semantics, StrictAndNonStrictBoundaries) {
  auto reach = [](const std::string& invariant, const std::string& guard) {
    Tmpl p{"P", "clock x;", {{"A", invariant}, {"B"}}, {{"A", "B", guard}}};
    return verdicts(*load_model("", {p}, "system P;", {"E<> P.B"}));
  };
  EXPECT_EQ(reach("x <= 1", "x > 1"), "N");
  EXPECT_EQ(reach("x <= 1", "x >= 1"), "S");
  EXPECT_EQ(reach("x < 1", "x >= 1"), "N");
  EXPECT_EQ(reach("x < 1", "x > 0"), "S");
  EXPECT_EQ(reach("", "x > 1 && x < 2"), "S");
  EXPECT_EQ(reach("", "x > 1 && x < 1"), "N");
  EXPECT_EQ(reach("", "x >= 1 && x <= 1"), "S");
}

TEST(Semantics, ClocksInQueries) {
  Tmpl p{"P", "clock x; clock y;", {{"A", "x <= 1"}, {"B"}}, {{"A", "B", "x >= 1", "", "y = 0"}}};
  auto m = load_model("", {p}, "system P;",
                      {"E<> P.A and P.x == 1", "E<> P.A and P.x > 1", "A[] P.A imply P.x <= 1",
                       "E<> P.B and P.x > 3", "A[] P.B imply P.x - P.y == 1", "E<> P.B and P.x - P.y > 1",
                       "E<> P.B and (P.y < 1 or P.y > 5)", "A[] P.x >= P.y"});
  EXPECT_EQ(verdicts(*m), "SNSSSNSS");
}

TEST(Semantics, RangeErrorNamesTheEdgeAndTheState) {
  Tmpl p{"P", "", {{"A"}}, {{"A", "A", "", "", "v++"}}};
  auto m = load_model("int[0,2] v = 0;", {p}, "system P;", {"E<> v == 5"});
  try {
    check(*m, 0);
    FAIL() << "the assignment out of range must be reported";
  } catch (const solver::ModelError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("P.A -> P.A"), std::string::npos) << what;
    EXPECT_NE(what.find("v++"), std::string::npos) << what;
    EXPECT_NE(what.find("v=2"), std::string::npos) << what;
  }
}

TEST(Semantics, DeadlockIsExact) {
  // B has no outgoing edge: deadlocked. A must be left before x > 2.
  Tmpl p{"P", "clock x;", {{"A", "x <= 2"}, {"B"}}, {{"A", "B", "x >= 1"}}};
  auto m = load_model("", {p}, "system P;",
                      {"A[] not deadlock", "E<> deadlock", "E<> P.A and deadlock", "A[] deadlock imply P.B"});
  EXPECT_EQ(verdicts(*m), "NSNS");
  // A guard that closes before the invariant does: a time-lock at A once x > 1.
  Tmpl lock{"P", "clock x;", {{"A", "x <= 2"}, {"B"}}, {{"A", "B", "x <= 1"}, {"B", "B"}}};
  auto l = load_model("", {lock}, "system P;", {"E<> P.A and deadlock", "E<> P.A and deadlock and P.x < 1"});
  EXPECT_EQ(verdicts(*l), "SN");
  Tmpl loop{"P", "clock x;", {{"A", "x <= 2"}}, {{"A", "A", "x >= 1", "", "x = 0"}}};
  EXPECT_EQ(verdicts(*load_model("", {loop}, "system P;", {"A[] not deadlock"})), "S");
}

TEST(Semantics, LivenessFollowsMaximalPaths) {
  Tmpl forced{"P", "clock x;", {{"A", "x <= 5"}, {"B"}}, {{"A", "B", "x >= 3"}}};
  Tmpl lazy{"P", "clock x;", {{"A"}, {"B"}}, {{"A", "B", "x >= 3"}}};
  const std::vector<std::string> qs{"A<> P.B", "E[] P.A", "P.A --> P.B", "E[] P.A or P.B", "A<> P.x >= 3"};
  EXPECT_EQ(verdicts(*load_model("", {forced}, "system P;", qs)), "SNSSS");
  EXPECT_EQ(verdicts(*load_model("", {lazy}, "system P;", qs)), "NSNSS");
  // A deadlock ends a maximal path: E[] holds, A<> fails.
  Tmpl stuck{"P", "clock x;", {{"A", "x <= 5"}, {"B"}}, {{"A", "B", "x >= 7"}}};
  EXPECT_EQ(verdicts(*load_model("", {stuck}, "system P;", {"E[] P.A", "A<> P.B"})), "SN");
  // An infinite discrete loop avoiding B.
  Tmpl loop{"P", "clock x;", {{"A", "x <= 1"}, {"B"}}, {{"A", "A", "x == 1", "", "x = 0"}, {"A", "B"}}};
  EXPECT_EQ(verdicts(*load_model("", {loop}, "system P;", {"A<> P.B", "E[] P.A", "P.A --> P.B"})), "NSN");
}

// A cycle of another process must not count as a loop that avoids B: the
// door has to open by x == 4 whatever the blinker does. With extrapolation the
// blinker's cycle returns to a zone *included* in one on the DFS stack, which
// is not a cycle of the run (a regression: A<> was NOT satisfied here).
TEST(Semantics, LivenessIsNotFooledByZonesIncludedInTheStack) {
  Tmpl door{"Door", "clock x;", {{"Closed", "x <= 4"}, {"Open"}}, {{"Closed", "Open", "x >= 1"}}};
  Tmpl blinker{"Blink",
               "clock y;",
               {{"Off", "y <= 4"}, {"On", "y <= 3"}},
               {{"Off", "On", "y >= 1", "", "y = 0"}, {"On", "Off", "y >= 2", "", "y = 0"}}};
  auto m = load_model("", {door, blinker}, "system Door, Blink;",
                      {"A<> Door.Open", "E[] Door.Closed", "A<> Blink.On"});
  EXPECT_EQ(verdicts(*m), "SNS");
  // Without the door's invariant, staying closed forever is a real maximal path.
  Tmpl lazy{"Door", "clock x;", {{"Closed"}, {"Open"}}, {{"Closed", "Open", "x >= 1"}}};
  EXPECT_EQ(
      verdicts(*load_model("", {lazy, blinker}, "system Door, Blink;", {"A<> Door.Open", "E[] Door.Closed"})),
      "NS");
}

TEST(Semantics, TracesHaveConcreteDelays) {
  Tmpl p{"P", "clock x;", {{"A"}, {"B"}, {"C", "x <= 3"}}, {{"A", "B", "x > 1"}, {"B", "C", "x < 2"}}};
  auto m = load_model("", {p}, "system P;", {"E<> P.C and P.x >= 2", "A[] not P.C"});
  for (std::size_t k = 0; k < 2; ++k) {
    const auto r = check(*m, k);
    ASSERT_TRUE(r.trace);
    EXPECT_EQ(r.trace->symbolic.size(), 3u);
    ASSERT_EQ(r.trace->concrete.size(), 3u) << "concrete run: " << static_cast<int>(r.trace->concrete_run);
    EXPECT_EQ(r.trace->concrete_run, solver::ConcreteRun::given);
    // The run's transitions are edges of P: A -> B (edge 0), then B -> C (edge 1).
    ASSERT_EQ(r.trace->concrete[0].transition.size(), 1u);
    EXPECT_EQ(r.trace->concrete[0].transition[0].edge, 0);
    ASSERT_EQ(r.trace->concrete[1].transition.size(), 1u);
    EXPECT_EQ(r.trace->concrete[1].transition[0].edge, 1);
    EXPECT_TRUE(r.trace->concrete[2].transition.empty());  // the final delay
    // Strictly after 1, before 2 (needed by the next guard).
    EXPECT_EQ(r.trace->concrete[0].delay.numerator, 3);
    EXPECT_EQ(r.trace->concrete[0].delay.denominator, 2);
    EXPECT_EQ(r.trace->symbolic[2].state.locations, std::vector<std::int32_t>{2});  // P.C
  }
  const auto last_clock = check(*m, 0).trace->concrete.back().clocks.front();
  EXPECT_EQ(last_clock.numerator, 2);
  EXPECT_EQ(last_clock.denominator, 1);
}

// The checker returns a trace as data; report/ renders it against the system.
TEST(Semantics, TracesRenderedAsText) {
  Tmpl p{"P", "clock x;", {{"A"}, {"B"}, {"C", "x <= 3"}}, {{"A", "B", "x > 1"}, {"B", "C", "x < 2"}}};
  auto m = load_model("", {p}, "system P;", {"E<> P.C and P.x >= 2", "E[] P.A"});
  report::QueryOutcome reached = report::verify_query(m->system, m->queries[0], {});
  const std::string text = report::outcome_text(reached, true);
  EXPECT_NE(text.find("Diagnostic trace (witness), symbolic:\n    State 0: (P.A)\n      zone: "),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("    --> P.A -> P.B { x > 1 }\n    State 1: (P.B)"), std::string::npos) << text;
  EXPECT_NE(text.find("    delay 3/2, then P.A -> P.B { x > 1 }\n      -> (P.B) P.x=3/2"), std::string::npos)
      << text;
  EXPECT_NE(text.find("-> (end) (P.C) P.x=2"), std::string::npos) << text;
  const std::string json = report::outcome_json(reached);
  EXPECT_NE(json.find("{\"delay\": \"3/2\", \"transition\": \"P.A -> P.B { x > 1 }\", \"state\": \"(P.B)\", "
                      "\"clocks\": {\"P.x\": \"3/2\"}}"),
            std::string::npos)
      << json;
  // E[]: a maximal path, with why it ends, and no concrete run.
  const std::string always = report::outcome_text(report::verify_query(m->system, m->queries[1], {}), true);
  EXPECT_NE(always.find("path ends: time diverges while the predicate holds"), std::string::npos) << always;
  EXPECT_NE(always.find("Concrete run: concrete runs are given for E<> and A[] traces only"),
            std::string::npos)
      << always;
}

TEST(Semantics, ControlQueriesAndPrioritiesAreRefusedByName) {
  Tmpl p{"P", "", {{"A"}, {"B"}}, {{"A", "B"}}};
  auto m = load_model("", {p}, "system P;", {"control: A<> P.B"});
  try {
    check(*m, 0);
    FAIL();
  } catch (const solver::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("gotiga solve"), std::string::npos) << e.what();
  }
  Tmpl q{"Q", "", {{"A"}, {"B"}}, {{"A", "B"}}};
  auto prio = load_text(make_xml("", {p, q}, "system P < Q;"), {"E<> P.B"});
  ASSERT_FALSE(prio->diagnostics.has_errors()) << diagnostics_text(prio->diagnostics);
  try {
    check(*prio, 0);
    FAIL();
  } catch (const solver::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("priorit"), std::string::npos) << e.what();
  }
}

TEST(Semantics, ASelectBeyondTheSuccessorLimitIsRefusedBeforeTheSearch) {
  Tmpl p{"P", "", {{"A"}, {"B"}}, {{"A", "B", "", "", "v = a + b", "a : int[0,99], b : int[0,99]"}}};
  auto m = load_model("int v;", {p}, "system P;", {"E<> P.B && v == 198"});
  solver::CheckOptions options;
  options.max_successors = 9999;
  const auto r = check(*m, 0, options);
  EXPECT_EQ(verdict_letter(r), "L");
  ASSERT_TRUE(r.limit);
  EXPECT_EQ(r.limit->kind, models::LimitKind::successors);
  EXPECT_NE(r.limit->message.find("more than 9999 bindings"), std::string::npos) << r.limit->message;
  EXPECT_EQ(r.statistics.explored, 0u);
  options.max_successors = 10000;
  EXPECT_EQ(verdict_letter(check(*m, 0, options)), "S");
}

TEST(Semantics, LimitsEndTheSearch) {
  Tmpl p{"P", "", {{"A"}}, {{"A", "A", "v < 1000", "", "v++"}}};
  auto m = load_model("int[0,1000] v = 0;", {p}, "system P;", {"A[] v <= 1000"});
  solver::CheckOptions options;
  options.max_states = 50;
  const auto r = check(*m, 0, options);
  EXPECT_EQ(verdict_letter(r), "L");
  ASSERT_TRUE(r.limit);
  EXPECT_NE(r.limit->message.find("more than 50 symbolic states stored"), std::string::npos)
      << r.limit->message;
  EXPECT_EQ(r.limit->kind, models::LimitKind::stored_states);
  EXPECT_EQ(r.limit->message.find("--"), std::string::npos)
      << "library messages name no option: " << r.limit->message;
  EXPECT_EQ(verdict_letter(check(*m, 0)), "S");
}
