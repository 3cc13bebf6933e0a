#include <gtest/gtest.h>

#include "gotiga/importers/uppaal_xml.hpp"
#include "language_test_support.hpp"

using namespace gotiga::models;
using namespace gotiga::models::language;
using namespace gotiga::models::test;

namespace {

struct Fixture {
  Network network;
  CheckedSystem system;
  Diagnostics diagnostics;
  std::vector<std::int32_t> state;
  std::vector<std::int32_t> locations;

  explicit Fixture(const std::string& globals) {
    network = globals_only(globals);
    system = check_network(network, diagnostics);
    state = system.initial_state();
    locations = system.initial_locations();
  }
  EvaluationContext context() {
    EvaluationContext c;
    c.state = state.data();
    c.locations = locations.data();
    c.location_count = static_cast<std::int32_t>(locations.size());
    return c;
  }
  std::int64_t eval(const std::string& expression) {
    Expression e = compile_expression(system, text(expression, "/test"), diagnostics);
    EXPECT_TRUE(e.valid()) << errors_of(diagnostics);
    Evaluator ev(system.program);
    return ev.evaluate(e, context());
  }
  std::int64_t exec(const std::string& expression) {
    Expression e = compile_expression(system, text(expression, "/test"), diagnostics, true);
    EXPECT_TRUE(e.valid()) << errors_of(diagnostics);
    Evaluator ev(system.program);
    return ev.execute(e, state.data(), context());
  }
  std::int32_t slot(const std::string& name) const {
    for (std::size_t i = 0; i < system.variables.size(); ++i)
      if (system.variables[i].name == name) return static_cast<std::int32_t>(i);
    ADD_FAILURE() << "no variable " << name;
    return 0;
  }
};

}  // namespace

TEST(Evaluation, OperatorsAndConstants) {
  Fixture f("const int N = 6; int a = 7; bool t = true; const int k = N > 2 ? 2 : 1;");
  ASSERT_FALSE(f.diagnostics.has_errors()) << errors_of(f.diagnostics);
  EXPECT_EQ(f.eval("a * 2 + 1"), 15);
  EXPECT_EQ(f.eval("a / 2"), 3);
  EXPECT_EQ(f.eval("-a % 4"), -3);
  EXPECT_EQ(f.eval("a <? 3"), 3);
  EXPECT_EQ(f.eval("a >? 30"), 30);
  EXPECT_EQ(f.eval("a > 3 ? a : 0"), 7);
  EXPECT_EQ(f.eval("a == 7 imply t"), 1);
  EXPECT_EQ(f.eval("a == 7 imply !t"), 0);
  EXPECT_EQ(f.eval("not t or a != 7"), 0);
  EXPECT_EQ(f.eval("(a & 3) | 8"), 11);
  EXPECT_EQ(f.eval("a << 2 >> 1"), 14);
  EXPECT_EQ(f.eval("k"), 2);
  EXPECT_EQ(f.eval("INT16_MAX + INT8_MIN"), 32767 - 128);
}

TEST(Evaluation, QuantifiersOverTypedefRange) {
  Fixture f("typedef int[0,3] id_t; int v[id_t] = {1,2,3,4};");
  ASSERT_FALSE(f.diagnostics.has_errors()) << errors_of(f.diagnostics);
  EXPECT_EQ(f.eval("forall (i : id_t) v[i] > 0"), 1);
  EXPECT_EQ(f.eval("forall (i : id_t) v[i] > 1"), 0);
  EXPECT_EQ(f.eval("exists (i : id_t) v[i] == 3"), 1);
  EXPECT_EQ(f.eval("exists (i : id_t) v[i] == 9"), 0);
  EXPECT_EQ(f.eval("sum (i : id_t) v[i]"), 10);
  EXPECT_EQ(f.eval("sum (i : id_t) sum (j : int[0,1]) v[i] * j"), 10);
}

TEST(Evaluation, FunctionsWithLoopsAndReferences) {
  Fixture f(
      "int arr[5] = {1,2,3,4,5};\n"
      "int[0,100] total;\n"
      "void add_to(int &acc, int v) { acc += v; }\n"
      "int sum_array(int &a[5]) { int s = 0; for (i : int[0,4]) s += a[i]; return s; }\n"
      "int with_continue() { int i; int s = 0; for (i = 0; i < 5; i++) { if (i == 3) continue; s += i; } "
      "return s; }\n"
      "int with_break() { int i = 0; while (true) { i++; if (i >= 4) break; } return i; }\n"
      "int with_do() { int i = 10; do { i--; } while (i > 7); return i; }\n"
      "void bump_all() { for (i : int[0,4]) add_to(arr[i], 1); }\n"
      "int local_array() { int b[3] = {4,5,6}; b[1] = b[0] + b[2]; return b[1]; }\n"
      "int fact(int n) { int r = 1; while (n > 1) { r *= n; n--; } return r; }\n");
  ASSERT_FALSE(f.diagnostics.has_errors()) << errors_of(f.diagnostics);
  EXPECT_EQ(f.eval("sum_array(arr)"), 15);
  EXPECT_EQ(f.eval("with_continue()"), 7);
  EXPECT_EQ(f.eval("with_break()"), 4);
  EXPECT_EQ(f.eval("with_do()"), 7);
  EXPECT_EQ(f.eval("local_array()"), 10);
  EXPECT_EQ(f.eval("fact(5)"), 120);
  f.exec("add_to(total, 40)");
  EXPECT_EQ(f.state[f.slot("total")], 40);
  f.exec("bump_all()");
  EXPECT_EQ(f.state[f.slot("arr[0]")], 2);
  EXPECT_EQ(f.state[f.slot("arr[4]")], 6);
  EXPECT_EQ(f.eval("sum_array(arr)"), 20);
}

TEST(Evaluation, StructsAndOffsetArrays) {
  Fixture f(
      "typedef struct { int[0,9] a; bool b; int c[2]; } S;\n"
      "S s = { 1, true, {3, 4} };\n"
      "S t = { c: {5, 6}, b: false, a: 2 };\n"
      "typedef int[999,1005] pid_t; int values[pid_t];\n"
      "const S k = { 7, false, {8, 9} };\n");
  ASSERT_FALSE(f.diagnostics.has_errors()) << errors_of(f.diagnostics);
  EXPECT_EQ(f.eval("s.a + s.c[1]"), 5);
  EXPECT_EQ(f.eval("t.a * 10 + t.c[0]"), 25);
  EXPECT_EQ(f.eval("k.c[1]"), 9);
  f.exec("values[1000] = 7");
  EXPECT_EQ(f.state[f.slot("values[1000]")], 7);
  EXPECT_EQ(f.slot("values[1000]") - f.slot("values[999]"), 1);
  f.exec("s = t");
  EXPECT_EQ(f.state[f.slot("s.c[1]")], 6);
}

TEST(Evaluation, IndexOutOfBoundsIsAnErrorWithPosition) {
  Fixture f("int a[3]; int idx = 5;");
  ASSERT_FALSE(f.diagnostics.has_errors());
  try {
    f.eval("1 + a[idx]");
    FAIL() << "expected an evaluation error";
  } catch (const EvaluationError& e) {
    EXPECT_NE(e.message().find("index 5 is out of bounds [0,2]"), std::string::npos) << e.message();
    EXPECT_EQ(e.where().element, "/test");
    EXPECT_EQ(e.where().column, 7);
  }
}

TEST(Evaluation, RangeViolationIsAnError) {
  Fixture f("int[0,3] r = 2; void inc(int[0,3] &x) { x++; }");
  ASSERT_FALSE(f.diagnostics.has_errors());
  EXPECT_EQ(f.exec("r = r + 1"), 3);
  EXPECT_THROW(f.exec("r = r + 1"), EvaluationError);
  EXPECT_EQ(f.state[f.slot("r")], 3);  // unchanged by the failed assignment
  try {
    f.exec("inc(r)");
    FAIL();
  } catch (const EvaluationError& e) {
    EXPECT_NE(e.message().find("value 4 is out of the range [0,3]"), std::string::npos) << e.message();
  }
  EXPECT_THROW(f.eval("r / (r - 3)"), EvaluationError);
}

TEST(Evaluation, GuardsWithClocksAndSelectBindings) {
  Diagnostics d;
  Network n =
      make_network("clock x, y; int[0,10] n;",
                   {TemplateSpec{"P",
                                 "",
                                 "",
                                 {{"A", "x <= n + 4"}, {"B", ""}},
                                 {EdgeSpec{"A", "B", "i : int[0,3]", "x - y < i + 2 && i > 0 && n < 5", "",
                                           "x = 0, n = n + i, y = n"}}}},
                   "system P;");
  CheckedSystem s = check_network(n, d);
  ASSERT_FALSE(d.has_errors()) << errors_of(d);
  const CheckedEdge& e = s.processes[0].edges[0];
  ASSERT_EQ(e.selections.size(), 1u);
  ASSERT_TRUE(e.guard.simple);
  ASSERT_EQ(e.guard.clocks.size(), 1u);
  Evaluator ev(s.program);
  std::vector<std::int32_t> state = s.initial_state();
  std::int32_t binding = 2;
  EvaluationContext c;
  c.state = state.data();
  c.bindings = &binding;
  std::vector<ClockBound> bounds;
  ASSERT_TRUE(ev.collect(e.guard, c, bounds));
  ASSERT_EQ(bounds.size(), 1u);
  EXPECT_EQ(bounds[0], (ClockBound{1, 2, 4, true}));
  binding = 0;
  bounds.clear();
  EXPECT_FALSE(ev.collect(e.guard, c, bounds));
  // Update: clock resets in order, the reset value of y sees the new n.
  binding = 3;
  std::vector<ClockReset> resets;
  ev.apply(e.update, state, c, resets);
  EXPECT_EQ(state[0], 3);
  ASSERT_EQ(resets.size(), 2u);
  EXPECT_EQ(resets[0], (ClockReset{1, 0}));
  EXPECT_EQ(resets[1], (ClockReset{2, 3}));
  // Invariant bound depends on the variable.
  bounds.clear();
  c.state = state.data();
  ASSERT_TRUE(ev.collect(s.processes[0].locations[0].invariant, c, bounds));
  EXPECT_EQ(bounds[0], (ClockBound{1, 0, 7, false}));
}

TEST(Evaluation, QueryPredicatesSplitClockConstraints) {
  Diagnostics d;
  Network n = make_network("", {TemplateSpec{"Main", "", "clock x;", {{"L0", ""}, {"goal", ""}}, {}}},
                           "system Main;");
  CheckedSystem s = check_network(n, d);
  Constraint p = compile_predicate(s, text("(Main.L0 and Main.x == 0) or Main.x > 2"), d);
  ASSERT_FALSE(d.has_errors()) << errors_of(d);
  EXPECT_FALSE(p.state_conjunctive);
  Evaluator ev(s.program);
  std::vector<std::int32_t> state = s.initial_state();
  std::vector<std::int32_t> locs = {0};
  EvaluationContext c;
  c.state = state.data();
  c.locations = locs.data();
  c.location_count = 1;
  auto dnf = ev.collect_disjunctive(p, c);
  ASSERT_EQ(dnf.size(), 2u);
  EXPECT_EQ(dnf[0].size(), 2u);  // x <= 0 and 0 - x <= 0
  EXPECT_EQ(dnf[1], (std::vector<ClockBound>{{0, 1, -2, true}}));
  locs[0] = 1;
  dnf = ev.collect_disjunctive(p, c);
  ASSERT_EQ(dnf.size(), 1u);
}

TEST(Evaluation, PredicateTextKeepsItsParentheses) {
  // The recorded text of a compiled predicate is its source, parentheses included (it lost the
  // leading "(" of `(a || b) && c` when a parenthesised operand came first).
  Diagnostics d;
  Network n = make_network("int v;", {TemplateSpec{"Main", "", "clock x;", {{"L0", ""}, {"goal", ""}}, {}}},
                           "system Main;");
  CheckedSystem s = check_network(n, d);
  for (const std::string source : {"(Main.L0 and Main.x == 0) or Main.x > 2", "(v > 1 || v < 0) && Main.goal",
                                   "((v == 1)) && (v != 2)", "v == (1 + 2) * 3", "(v == 1)"}) {
    Constraint p = compile_predicate(s, text(source), d);
    ASSERT_FALSE(d.has_errors()) << errors_of(d);
    EXPECT_EQ(p.text, source);
  }
}

TEST(Evaluation, TrainGateQueueFunctions) {
  Diagnostics d;
  Network net = gotiga::importers::read_uppaal_xml_file(
      std::string(GOTIGA_SHARED_DIR) + "/uppaal-corpus/ta/train-gate.xml", d);
  CheckedSystem s = check_network(net, d);
  ASSERT_FALSE(d.has_errors()) << errors_of(d);
  const Process* gate = s.find_process("Gate");
  ASSERT_NE(gate, nullptr);
  const CheckedEdge* enqueue = nullptr;
  const CheckedEdge* dequeue = nullptr;
  const CheckedEdge* front_guard = nullptr;
  for (const auto& e : gate->edges) {
    if (e.document->assignment.text.find("enqueue") != std::string::npos) enqueue = &e;
    if (e.document->assignment.text.find("dequeue") != std::string::npos) dequeue = &e;
    if (e.document->guard.text.find("front") != std::string::npos) front_guard = &e;
  }
  ASSERT_TRUE(enqueue && dequeue && front_guard);
  Evaluator ev(s.program);
  std::vector<std::int32_t> state = s.initial_state();
  std::vector<ClockReset> resets;
  EvaluationContext c;
  for (std::int32_t train : {4, 1, 5}) {
    c.bindings = &train;
    ev.apply(enqueue->update, state, c, resets);
  }
  auto value = [&](const std::string& name) {
    for (std::size_t i = 0; i < s.variables.size(); ++i)
      if (s.variables[i].name == name) return state[i];
    ADD_FAILURE() << name;
    return -1;
  };
  EXPECT_EQ(value("Gate.len"), 3);
  EXPECT_EQ(value("Gate.list[0]"), 4);
  EXPECT_EQ(value("Gate.list[2]"), 5);
  c.state = state.data();
  std::int32_t e = 4;
  c.bindings = &e;
  EXPECT_TRUE(ev.holds(front_guard->guard.discrete, c));
  e = 1;
  EXPECT_FALSE(ev.holds(front_guard->guard.discrete, c));
  // stop[tail()]! : the channel index is computed by a function.
  const CheckedEdge* stop = nullptr;
  for (const auto& x : gate->edges)
    if (x.document->synchronisation.text.find("tail") != std::string::npos) stop = &x;
  ASSERT_NE(stop, nullptr);
  EXPECT_EQ(s.channels[static_cast<std::size_t>(ev.evaluate(stop->sync.channel, c))].name, "stop[5]");
  ev.apply(dequeue->update, state, c, resets);
  EXPECT_EQ(value("Gate.len"), 2);
  EXPECT_EQ(value("Gate.list[0]"), 1);
  EXPECT_EQ(value("Gate.list[2]"), 0);
  EXPECT_TRUE(resets.empty());
  // Queue overflow: 7 enqueues exceed len's range int[0,N].
  std::int32_t t = 0;
  c.bindings = &t;
  for (int i = 0; i < 4; ++i) ev.apply(enqueue->update, state, c, resets);
  EXPECT_EQ(value("Gate.len"), 6);
  EXPECT_THROW(ev.apply(enqueue->update, state, c, resets), EvaluationError);
}

TEST(Evaluation, DiagonalClockConstraintWithComputedClockIndices) {
  Diagnostics d;
  Network n = make_network(
      "clock time[3]; const int deadline[3] = {5, 7, 9}; int[0,2] a = 2; int[0,2] b = 0;",
      {TemplateSpec{
          "P",
          "",
          "",
          {{"A", ""}, {"B", ""}},
          {EdgeSpec{"A", "B", "", "a == 2 || time[a] - deadline[a] <= time[b] - deadline[b]", "", ""}}}},
      "system P;");
  CheckedSystem s = check_network(n, d);
  ASSERT_FALSE(d.has_errors()) << errors_of(d);
  const Constraint& g = s.processes[0].edges[0].guard;
  EXPECT_TRUE(g.state_conjunctive);
  const ClockConstraint* diagonal = nullptr;
  for (const auto& node : g.nodes)
    if (node.kind == ConstraintNode::Kind::clock) diagonal = &node.clock;
  ASSERT_NE(diagonal, nullptr);
  EXPECT_FALSE(diagonal->left.constant);
  EXPECT_FALSE(diagonal->right.constant);
  Evaluator ev(s.program);
  auto state = s.initial_state();
  EvaluationContext c;
  c.state = state.data();
  std::vector<ClockBound> bounds;
  ASSERT_TRUE(ev.collect(g, c, bounds));
  EXPECT_TRUE(bounds.empty());  // a == 2 holds
  state[0] = 1;                 // a = 1: time[1] - time[0] <= 7 - 5
  ASSERT_TRUE(ev.collect(g, c, bounds));
  ASSERT_EQ(bounds.size(), 1u);
  EXPECT_EQ(bounds[0], (ClockBound{2, 1, 2, false}));
}

TEST(Evaluation, ReturnValuesAreRangeChecked) {
  Fixture f("typedef int[0,5] id_t; id_t pick(int v) { return v; } bool truth(int v) { return v; }");
  ASSERT_FALSE(f.diagnostics.has_errors()) << errors_of(f.diagnostics);
  EXPECT_EQ(f.eval("pick(4)"), 4);
  EXPECT_EQ(f.eval("truth(7)"), 1);
  try {
    f.eval("pick(6)");
    FAIL();
  } catch (const EvaluationError& e) {
    EXPECT_NE(e.message().find("return value (int[0,5])"), std::string::npos) << e.message();
  }
}
