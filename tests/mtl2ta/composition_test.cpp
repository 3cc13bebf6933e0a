// Composing observers with a plant: the instrumentation of plain and
// synchronising edges, location atoms, and that the composed network passes
// the UPPAAL type checker of models/language.
#include "gotiga/mtl2ta/composition.hpp"

#include <gtest/gtest.h>

#include "gotiga/models/language/checked_system.hpp"
#include "gotiga/solver/checker/model_checker.hpp"
#include "test_support.hpp"

namespace gotiga::mtl2ta::testing {
namespace {

models::Location loc(const std::string& id, const std::string& name) {
  models::Location l;
  l.id = id;
  l.name = models::Text{name, {}, {}, false};
  l.internal_name = name;
  return l;
}
models::Edge edge(const std::string& id, const std::string& s, const std::string& t, const std::string& sync,
                  const std::string& update, bool controllable = true) {
  models::Edge e;
  e.id = id;
  e.source = s;
  e.target = t;
  e.synchronisation.text = sync;
  e.assignment.text = update;
  e.controllable = controllable;
  return e;
}

// An arm that calibrates (syncing with a lamp) and a trivial program.
models::Network plant() {
  models::Network n;
  n.format = models::FormatVersion::flat_1_6;
  n.declarations.text = "bool Calibrated = false; bool Calibrating = false; chan lamp; bool p = false;\n";
  models::Template arm;
  arm.name.text = "Arm";
  arm.declarations.text = "clock c;";
  arm.locations = {loc("a0", "uncalibrated"), loc("a1", "calibrating"), loc("a2", "calibrated")};
  arm.initial = "a0";
  arm.edges = {edge("ae0", "a0", "a1", "lamp!", "Calibrating = true, c = 0"),
               edge("ae1", "a1", "a2", "", "Calibrating = false, Calibrated = true", false)};
  arm.edges[1].guard.text = "c >= 1";
  models::Template lamp;
  lamp.name.text = "Lamp";
  lamp.locations = {loc("l0", "off"), loc("l1", "on")};
  lamp.initial = "l0";
  lamp.edges = {edge("le0", "l0", "l1", "lamp?", "")};
  models::Template prog;
  prog.name.text = "Program";
  prog.locations = {loc("p0", "L0"), loc("p1", "L1")};
  prog.initial = "p0";
  prog.edges = {edge("pe0", "p0", "p1", "", "p = true")};
  n.templates = {arm, lamp, prog};
  n.system.text = "system Arm, Lamp, Program;\n";
  return n;
}

ObserverSet observers(const std::vector<std::string>& formulas) {
  std::vector<Constraint> cs;
  for (std::size_t i = 0; i < formulas.size(); ++i)
    cs.push_back(ground_constraint(formulas[i], {}, "k" + std::to_string(i + 1)));
  models::Diagnostics d;
  ObserverSet set = compile_observers(cs, d);
  d.throw_if_errors();
  return set;
}

const models::Edge& find_edge(const models::Template& t, const std::string& id) {
  for (const auto& e : t.edges)
    if (e.id == id) return e;
  throw std::runtime_error("no edge " + id);
}

TEST(Composition, InstrumentsEveryPlantEdgeAndTypeChecks) {
  models::Network n = plant();
  ObserverSet set = observers({"G ({Arm.calibrating} -> Calibrating)", "G (p -> F[0,5] Calibrated)"});
  models::Diagnostics d;
  CompositionReport r = compose_observers(n, set, d);
  ASSERT_FALSE(d.has_errors()) << d.all().front().format();
  EXPECT_EQ(r.edges_instrumented, 4);
  EXPECT_EQ(r.edges_split, 1);
  ASSERT_EQ(r.location_trackers, std::vector<std::string>{"obs_at_Arm_calibrating"});

  const models::Template& arm = *n.find_template("Arm");
  // The synchronising sender is split: first half keeps the sync, goes to a committed location.
  const models::Edge& first = find_edge(arm, "ae0");
  EXPECT_EQ(first.guard.text, "obs_turn == 0");
  EXPECT_EQ(first.synchronisation.text, "lamp!");
  EXPECT_EQ(first.assignment.text, "Calibrating = true, c = 0, obs_at_Arm_calibrating = true, obs_turn = 1");
  const models::Location* mid = nullptr;
  for (const auto& l : arm.locations)
    if (l.id == first.target) mid = &l;
  ASSERT_TRUE(mid);
  EXPECT_TRUE(mid->committed);
  const models::Edge& second = find_edge(arm, mid->id + "_e");
  EXPECT_EQ(second.synchronisation.text, "obs_step!");
  EXPECT_EQ(second.target, "a1");
  // The second half is the environment's, in a committed location: forced,
  // so neither player can stall the observation (docs/observers.md).
  EXPECT_FALSE(second.controllable);
  // A plain edge sends obs_step itself and keeps its controllability.
  const models::Edge& plain = find_edge(arm, "ae1");
  EXPECT_EQ(plain.guard.text, "obs_turn == 0 && (c >= 1)");
  EXPECT_EQ(plain.synchronisation.text, "obs_step!");
  EXPECT_FALSE(plain.controllable);
  // A receiver only gets the guard.
  const models::Edge& recv = find_edge(*n.find_template("Lamp"), "le0");
  EXPECT_EQ(recv.guard.text, "obs_turn == 0");
  EXPECT_EQ(recv.synchronisation.text, "lamp?");
  EXPECT_EQ(recv.assignment.text, "");
  // Observers read the tracker, not the location.
  std::string obs_text;
  for (const auto& e : n.find_template("Obs_k1")->edges) obs_text += e.assignment.text;
  EXPECT_NE(obs_text.find("(obs_at_Arm_calibrating)"), std::string::npos) << obs_text;
  EXPECT_EQ(n.system.text, "system Arm, Lamp, Program, Obs_k1, Obs_k2;\n");
  EXPECT_EQ(synthesis_query(set),
            "control: A[ !(obs_k1_violated || obs_k2_violated) U (program_final && obs_turn == 0 && "
            "!obs_k2_pending && !(obs_k1_violated || obs_k2_violated)) ]");

  models::Diagnostics check;
  models::language::check_network(n, check);
  for (const auto& diag : check.all()) ADD_FAILURE() << diag.format();
}

TEST(Composition, ObserverFragmentAloneTypeChecksWithThePlantGlobals) {
  // Every construct the observers use, in one network.
  ObserverSet set = observers({"G (p -> O[0,3] q & (q S[2,inf) r) & Y(0,1] p & H<2 r)", "F[2,4] p",
                               "G (p -> (q U[0,2) r))", "G (p -> !F<=3 r)"});
  models::Network n = set.network();
  n.declarations.text = "bool p, q, r;\n" + n.declarations.text;
  models::Diagnostics check;
  models::language::check_network(n, check);
  for (const auto& diag : check.all()) ADD_FAILURE() << diag.format();
  // Control: the checker does look at observer labels.
  n.templates.back().edges.back().guard.text = "undeclared_variable";
  models::Diagnostics bad;
  models::language::check_network(n, bad);
  EXPECT_TRUE(bad.has_errors());
}

TEST(Composition, BadLocationAtomsAreReported) {
  models::Network n = plant();
  models::Diagnostics d;
  compose_observers(n, observers({"G ({Arm.dancing} -> p)"}), d);
  ASSERT_TRUE(d.has_errors());
  EXPECT_NE(d.all().front().message.find("template Arm has no location named 'dancing'"), std::string::npos);
}

}  // namespace
}  // namespace gotiga::mtl2ta::testing

namespace gotiga::mtl2ta::testing {
namespace {

TEST(Composition, ObserverNamesAreReserved) {
  models::Network n = plant();
  n.declarations.text += "int obs_count;\n";
  models::Diagnostics d;
  compose_observers(n, observers({"G p"}), d);
  ASSERT_TRUE(d.has_errors());
  EXPECT_NE(d.all().front().message.find("'obs_count': names beginning with obs_ are reserved"),
            std::string::npos);
}

// Comments of the plant are not model text: a reserved name, a system line
// or an instantiation inside one changes nothing.
TEST(Composition, CommentsOfThePlantAreNotRead) {
  models::Network n = plant();
  n.declarations.text += "// obs_count is the observers' (a reserved name in a comment only)\n";
  n.system.text = "/* Arm = Lamp(); */\nsystem Arm, // the robot\n  Lamp, Program;\n// system Spare;\n";
  models::Diagnostics d;
  CompositionReport r = compose_observers(n, observers({"G ({Arm.calibrating} -> Calibrating)"}), d);
  ASSERT_FALSE(d.has_errors()) << d.all().front().format();
  ASSERT_EQ(r.location_trackers, std::vector<std::string>{"obs_at_Arm_calibrating"});
  EXPECT_EQ(n.system.text,
            "/* Arm = Lamp(); */\nsystem Arm, // the robot\n  Lamp, Program, Obs_k1;\n// system Spare;\n");
  models::Diagnostics check;
  models::language::check_network(n, check);
  for (const auto& diag : check.all()) ADD_FAILURE() << diag.format();
}

TEST(Composition, ObserversJoinTheLastPriorityClass) {
  models::Network n = plant();
  n.system.text = "system Arm < Lamp, Program;";
  models::Diagnostics d;
  compose_observers(n, observers({"G p"}), d);
  ASSERT_FALSE(d.has_errors());
  EXPECT_EQ(n.system.text, "system Arm < Lamp, Program, Obs_k1;");
  ASSERT_EQ(d.all().size(), 1u);
  EXPECT_NE(d.all().front().message.find("the observers join its last priority class"), std::string::npos);
}

TEST(Composition, LocationAtomsThroughInstantiations) {
  models::Network n = plant();
  n.system.text = "Robot = Arm(); system Robot, Lamp, Program;";
  models::Diagnostics d;
  CompositionReport r = compose_observers(n, observers({"G ({Robot.calibrating} -> Calibrating)"}), d);
  ASSERT_FALSE(d.has_errors()) << d.all().front().format();
  EXPECT_EQ(r.location_trackers, std::vector<std::string>{"obs_at_Robot_calibrating"});
  EXPECT_EQ(n.system.text, "Robot = Arm(); system Robot, Lamp, Program, Obs_k1;");
  // A template with two instances has no one location to track.
  models::Network twice = plant();
  twice.system.text = "R1 = Arm(); R2 = Arm(); system R1, R2, Lamp, Program;";
  models::Diagnostics refused;
  compose_observers(twice, observers({"G ({R1.calibrating} -> Calibrating)"}), refused);
  ASSERT_TRUE(refused.has_errors());
  EXPECT_NE(refused.all().front().message.find("template Arm has several instances"), std::string::npos);
}

TEST(Composition, AtomsNamedLikeObserverStateReadThePlant) {
  // A plant global called like an observer's state bit must not be shadowed by it.
  Observer o = observer_of(ground_constraint("G (s1 -> O[0,2] x2)"));
  ObserverRunner run(o, 1);
  run.step(0, {{"s1", 0}, {"x2", 1}});
  run.step(1, {{"s1", 1}, {"x2", 0}});
  EXPECT_FALSE(run.violated());
  run.step(4, {{"s1", 1}, {"x2", 0}});  // x2 last 4 ago
  EXPECT_TRUE(run.violated());
}

TEST(Composition, ASplitSenderIsEnabledOnlyWhereTheOriginalEdgeWas) {
  // Arm: a0 -(c > 2, lamp!)-> a1 with invariant c <= 2 on a1: the original
  // edge is never enabled (its target's invariant fails after it). Its
  // first half must not be either: the split location carries the target's
  // invariant; without it the synchronisation would happen (the lamp goes
  // on) and the step would end in a committed location with no way out.
  models::Network n = plant();
  models::Template& arm = n.templates[0];
  arm.edges[0].guard.text = "c > 2";
  arm.edges[0].assignment.text = "Calibrating = true";
  arm.locations[1].invariant.text = "c <= 2";
  auto reachable = [](const models::Network& net, const std::string& query) {
    models::Diagnostics d;
    auto system = models::language::check_network(net, d);
    EXPECT_FALSE(d.has_errors()) << (d.has_errors() ? d.all().front().format() : "");
    models::Query q;
    q.formula.text = query;
    auto checked = models::language::check_queries(system, {q}, d);
    EXPECT_FALSE(d.has_errors()) << (d.has_errors() ? d.all().front().format() : "");
    solver::CheckOptions options;
    options.want_trace = false;
    return solver::check_query(system, checked.at(0), options).verdict == solver::Verdict::satisfied;
  };
  EXPECT_FALSE(reachable(n, "E<> Lamp.on"));
  models::Diagnostics d;
  compose_observers(n, observers({"G p"}), d);
  ASSERT_FALSE(d.has_errors());
  const models::Template& composed = *n.find_template("Arm");
  const models::Location* mid = nullptr;
  for (const auto& l : composed.locations)
    if (l.committed) mid = &l;
  ASSERT_NE(mid, nullptr);
  EXPECT_EQ(mid->invariant.text, "c <= 2");
  EXPECT_FALSE(reachable(n, "E<> Lamp.on"));
}

}  // namespace
}  // namespace gotiga::mtl2ta::testing
