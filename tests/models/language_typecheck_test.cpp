#include <gtest/gtest.h>

#include "language_test_support.hpp"

using namespace gotiga::models;
using namespace gotiga::models::language;
using namespace gotiga::models::test;

namespace {
Diagnostics check_globals(const std::string& globals) {
  Diagnostics d;
  Network n = globals_only(globals);
  check_network(n, d);
  return d;
}
const Diagnostic* first_error(const Diagnostics& d) {
  for (const auto& x : d.all())
    if (x.severity == Severity::error) return &x;
  return nullptr;
}
}  // namespace

TEST(TypeCheck, UnknownIdentifierWithPosition) {
  Diagnostics d = check_globals("int a;\nint f() {\n  return a + bogus;\n}");
  const Diagnostic* e = first_error(d);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->message, "unknown identifier 'bogus'");
  EXPECT_EQ(e->where.line, 3);
  EXPECT_EQ(e->where.column, 14);
  EXPECT_EQ(e->where.element, "/nta/declaration");
}

TEST(TypeCheck, AssignmentToConst) {
  Diagnostics d = check_globals("const int k = 2;\nvoid f() { k = 3; }");
  ASSERT_TRUE(d.has_errors());
  EXPECT_TRUE(has_error_containing(d, "cannot assign to 'k': it is constant")) << errors_of(d);
  EXPECT_TRUE(has_error_containing(d, "test.xml:2:12"));
}

TEST(TypeCheck, ClockInIntegerContext) {
  Diagnostics d = check_globals("clock x;\nint y = 0;\nvoid f() { y = x + 1; }");
  EXPECT_TRUE(has_error_containing(d, "clock 'x' cannot be used as an integer")) << errors_of(d);
}

TEST(TypeCheck, SeveralErrorsAtOnce) {
  Diagnostics d = check_globals("int a = b;\nbool c = d;\nint e[2] = {1,2,3};");
  EXPECT_EQ(d.error_count(), 3u) << errors_of(d);
}

TEST(TypeCheck, OutOfRangeInitialiserAndArraySize) {
  EXPECT_TRUE(has_error_containing(check_globals("int[0,3] a = 5;"), "out of the range"));
  EXPECT_TRUE(has_error_containing(check_globals("int n = 2; int a[n];"), "constant expression"));
  EXPECT_TRUE(has_error_containing(check_globals("int[1,3] a;"), "out of its range"));
  EXPECT_TRUE(
      has_error_containing(check_globals("const int a[2] = {1,2}; int b = a[2];"), "out of range [0,1]"));
}

TEST(TypeCheck, WrongArgumentCountAndReference) {
  EXPECT_TRUE(has_error_containing(check_globals("int f(int a) { return a; } int g() { return f(1, 2); }"),
                                   "takes 1 argument(s), found 2"));
  EXPECT_TRUE(has_error_containing(check_globals("void f(int &a) { a = 1; } void g() { f(3); }"),
                                   "must be a variable (reference parameter)"));
}

TEST(TypeCheck, GuardMustBeSideEffectFree) {
  Diagnostics d;
  Network n = make_network("int a; int bump() { a++; return a; }",
                           {TemplateSpec{"P",
                                         "",
                                         "",
                                         {{"A", ""}, {"B", ""}},
                                         {EdgeSpec{"A", "B", "", "a++ > 0", "", ""},
                                          EdgeSpec{"A", "B", "", "bump() > 0", "", ""}}}},
                           "system P;");
  check_network(n, d);
  EXPECT_TRUE(has_error_containing(d, "a guard must be side-effect free: '++' on 'a'")) << errors_of(d);
  EXPECT_TRUE(has_error_containing(d, "function 'bump' assigns variables")) << errors_of(d);
  EXPECT_TRUE(has_error_containing(d, "/nta/template[1]/transition[1]/label[guard]"));
}

TEST(TypeCheck, ClockGuardsMustBeConjunctive) {
  Diagnostics d;
  Network n = make_network("clock x; int i;",
                           {TemplateSpec{"P",
                                         "",
                                         "",
                                         {{"A", ""}, {"B", ""}},
                                         {EdgeSpec{"A", "B", "", "x < 1 || x > 2", "", ""},
                                          EdgeSpec{"A", "B", "", "i == 0 || x > 2", "", ""},
                                          EdgeSpec{"A", "B", "", "!(x <= 3 && x >= 1)", "", ""}}}},
                           "system P;");
  CheckedSystem s = check_network(n, d);
  EXPECT_EQ(d.error_count(), 2u) << errors_of(d);
  EXPECT_TRUE(has_error_containing(d, "must be conjunctive"));
  EXPECT_TRUE(has_error_containing(d, "transition[1]"));
  EXPECT_TRUE(has_error_containing(d, "transition[3]"));
  // i == 0 || x > 2 is conjunctive in every discrete state.
  ASSERT_EQ(s.processes[0].edges.size(), 3u);
  EXPECT_TRUE(s.processes[0].edges[1].guard.state_conjunctive);
  EXPECT_FALSE(s.processes[0].edges[1].guard.simple);
}

TEST(TypeCheck, InvariantLowerBoundAndClockUses) {
  Diagnostics d;
  Network n = make_network(
      "clock x, y; chan c; int i;",
      {TemplateSpec{"P",
                    "",
                    "",
                    {{"A", "x >= 2"}, {"B", ""}},
                    {EdgeSpec{"A", "B", "", "", "i!", ""}, EdgeSpec{"A", "B", "", "", "", "x += 1"},
                     EdgeSpec{"A", "B", "", "2 * x < 3", "", ""}}}},
      "system P;");
  check_network(n, d);
  EXPECT_TRUE(has_error_containing(d, "bound clocks from above")) << errors_of(d);
  EXPECT_TRUE(has_error_containing(d, "expected a channel")) << errors_of(d);
  EXPECT_TRUE(has_error_containing(d, "clocks can only be reset with '='")) << errors_of(d);
  EXPECT_TRUE(has_error_containing(d, "clocks may only be added or subtracted")) << errors_of(d);
}

TEST(TypeCheck, MissingSystemLineAndUnknownTemplate) {
  Diagnostics d1;
  Network n1 = make_network("", {TemplateSpec{"P", "", "", {{"A", ""}}, {}}}, "Q = R();");
  check_network(n1, d1);
  EXPECT_TRUE(has_error_containing(d1, "expected a system line"));
  Diagnostics d2;
  Network n2 = make_network("", {TemplateSpec{"P", "", "", {{"A", ""}}, {}}}, "system Q;");
  check_network(n2, d2);
  EXPECT_TRUE(has_error_containing(d2, "'Q' is neither a template nor an instantiated process"));
}

// UPPAAL (libutap: $Duplicate_definition) refuses both; before, gotiga took
// the global or the first template silently.
TEST(TypeCheck, TemplateNamesMustNotReuseAGlobalOrAnotherTemplate) {
  Diagnostics d1;
  Network n1 = make_network("int P = 0;", {TemplateSpec{"P", "", "", {{"A", ""}}, {}}}, "system P;");
  check_network(n1, d1);
  EXPECT_TRUE(has_error_containing(d1, "template name 'P' is already declared in the global declarations"))
      << errors_of(d1);
  EXPECT_TRUE(has_error_containing(d1, "test.xml:1:1")) << errors_of(d1);
  Diagnostics d2;
  Network n2 = make_network(
      "", {TemplateSpec{"P", "", "", {{"A", ""}}, {}}, TemplateSpec{"P", "", "", {{"B", ""}}, {}}}, "system P;");
  check_network(n2, d2);
  EXPECT_TRUE(has_error_containing(d2, "template 'P' is defined twice")) << errors_of(d2);
  Diagnostics d3;
  Network n3 = make_network("int Q = 0;", {TemplateSpec{"P", "", "", {{"A", ""}}, {}}}, "system P;");
  check_network(n3, d3);
  EXPECT_FALSE(d3.has_errors()) << errors_of(d3);
}

TEST(TypeCheck, SystemDeclarationsInvisibleInTemplates) {
  Diagnostics d;
  Network n = make_network("", {TemplateSpec{"P", "", "int z = hidden;", {{"A", ""}}, {}}},
                           "const int hidden = 1;\nsystem P;");
  check_network(n, d);
  EXPECT_TRUE(has_error_containing(d, "unknown identifier 'hidden'")) << errors_of(d);
}

TEST(TypeCheck, UnanalysedConstructsAreListedNotErrors) {
  Diagnostics d;
  Network n = make_network("clock x; hybrid clock h; double r = 1.5;",
                           {TemplateSpec{"P", "", "", {{"A", "x' == 0 && x <= 4"}}, {}}}, "system P;");
  CheckedSystem s = check_network(n, d);
  EXPECT_FALSE(d.has_errors()) << errors_of(d);
  std::vector<std::string> names;
  for (const auto& u : s.unanalysed) names.push_back(u.construct);
  ASSERT_EQ(names.size(), 3u);
  EXPECT_NE(names[0].find("hybrid clock 'h'"), std::string::npos);
  EXPECT_NE(names[1].find("double variable 'r'"), std::string::npos);
  EXPECT_NE(names[2].find("clock rate"), std::string::npos);
  EXPECT_EQ(s.unanalysed[2].where.element, "/nta/template[1]/location[1]/label[invariant]");
  // The rest of the invariant is kept.
  ASSERT_EQ(s.processes[0].locations[0].invariant.clocks.size(), 1u);
}

TEST(TypeCheck, QueryErrors) {
  Diagnostics d;
  Network n = make_network("", {TemplateSpec{"P", "", "clock x;", {{"A", ""}}, {}}}, "system P;");
  CheckedSystem s = check_network(n, d);
  ASSERT_FALSE(d.has_errors());
  std::vector<Query> qs(4);
  qs[0].formula = text("E<> P.Nowhere", "/nta/queries/query[1]/formula");
  qs[1].formula = text("A<> deadlock", "/nta/queries/query[2]/formula");
  qs[2].formula = text("E<> Q.A", "/nta/queries/query[3]/formula");
  qs[3].formula = text("E<> P.A && P.x > 2", "/nta/queries/query[4]/formula");
  auto checked = check_queries(s, qs, d);
  EXPECT_TRUE(has_error_containing(d, "no location, variable or clock named 'Nowhere'")) << errors_of(d);
  EXPECT_TRUE(has_error_containing(d, "only allowed in E<> and A[]"));
  EXPECT_TRUE(has_error_containing(d, "unknown identifier 'Q'"));
  ASSERT_EQ(checked.size(), 1u);
  EXPECT_TRUE(checked[0].p.has_clocks);
}

TEST(TypeCheck, StrictInvariantsAndUrgentClockGuards) {
  Diagnostics d;
  Network n = make_network(
      "clock x; urgent chan u[2];",
      {TemplateSpec{
           "P", "", "", {{"A", "x < 5"}, {"B", "x <= 3"}}, {EdgeSpec{"A", "B", "", "x > 1", "u[1]!", ""}}},
       TemplateSpec{"Q", "", "", {{"A", ""}}, {EdgeSpec{"A", "A", "", "", "u[1]?", ""}}}},
      "system P, Q;");
  CheckedSystem s = check_network(n, d);
  ASSERT_FALSE(d.has_errors()) << errors_of(d);
  auto strict = strict_invariants(s);
  ASSERT_EQ(strict.size(), 1u);
  EXPECT_EQ(strict[0].element, "/nta/template[1]/location[1]/label[invariant]");
  bool warned = false;
  for (const auto& x : d.all())
    if (x.severity == Severity::warning && x.message.find("urgent channel") != std::string::npos)
      warned = true;
  EXPECT_TRUE(warned);
}
