// Formulas outside the observable fragment are rejected with a message that
// names the subformula and the reason; parse and grounding errors point at
// line and column.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace gotiga::mtl2ta::testing {
namespace {

using ::testing::HasSubstr;

TEST(Fragment, WindowsWithPositiveLowerBoundUnderGUseObligationSlots) {
  // Not determinisable with one clock: compiled with K slots and an overflow location.
  for (const char* f :
       {"G (p -> F[2,5] q)", "G (p -> G[2,5] q)", "G (p -> !F[1,3] q)", "G (p -> (q U(1,3] r))",
        "G (p -> O[2,5] q)", "G H(1,3] q", "G (p S[1,2] q)", "G (p -> F[1,3] (q S r))"}) {
    std::string error;
    Observer o = observer_of(ground_constraint(f), &error);
    ASSERT_TRUE(error.empty()) << f << ": " << error;
    EXPECT_EQ(o.obligation_slots, ObserverOptions::default_obligations) << f;
    EXPECT_EQ(o.overflow_variable, "obs_c_overflow") << f;
    EXPECT_THAT(o.global_declarations, HasSubstr("bool obs_c_overflow = false;")) << f;
    EXPECT_THAT(o.fragment_rows.back(), HasSubstr("bounded obligations (2 slots")) << f;
  }
}

TEST(Fragment, DelayedResponseWithoutUpperBoundNeedsOneClock) {
  // [a,inf) under G: the youngest request implies the older ones; exact, no overflow.
  for (const char* f : {"G (p -> F[2,inf) q)", "G (p -> (q U>1 r))"}) {
    std::string error;
    Observer o = observer_of(ground_constraint(f), &error);
    ASSERT_TRUE(error.empty()) << f << ": " << error;
    EXPECT_TRUE(o.overflow_variable.empty()) << f;
    EXPECT_EQ(o.clocks, 1) << f;
  }
}

TEST(Fragment, NestedFutureInsideEventually) {
  std::string e = rejection_of("G (p -> F[0,3] G[0,2] q)");
  EXPECT_THAT(e, HasSubstr("G[0,2] q"));
  EXPECT_THAT(e, HasSubstr("nested future operators"));
}

// Windows inside windows: the argument of a window operator may be any past
// or state formula, windowed past operators included, and windowed G
// pastifies over windowed responses; a future formula inside F or U is refused
// naming it.
TEST(Fragment, WindowsNestPastFormulasAndPastifiedWindows) {
  for (const char* f :
       {"G (p -> F[1,3] (q S r))", "G (p -> F[1,2] (q && O[1,2] r))", "G (p -> F[1,3] H[1,2] q)",
        "G (p -> (O[1,2] q U[1,3] r))", "G (p -> G[1,3] O[1,2] q)", "G (O[1,2] p -> F[1,2] q)",
        "G (p -> O[1,2] (q S[1,2] r))", "G H[1,3] O[1,2] q", "G (p -> G[1,3] F[1,2] q)",
        "G (p -> F[1,3] Y[1,2] q)", "G (p -> G[1,3] (q -> (r U[2,3] O(0,1] p)))"}) {
    std::string error;
    Observer o = observer_of(ground_constraint(f), &error);
    ASSERT_TRUE(error.empty()) << f << ": " << error;
    EXPECT_FALSE(o.overflow_variable.empty()) << f;
  }
  // At the top level one request, one clock: no slots.
  std::string error;
  EXPECT_TRUE(observer_of(ground_constraint("F[1,3] O[0,2] q"), &error).overflow_variable.empty()) << error;
  EXPECT_TRUE(error.empty()) << error;
  for (const auto& [f, sub] : std::vector<std::pair<const char*, const char*>>{
           {"G (p -> F[1,3] (q U r))", "the future formula '(q U r)' inside F"},
           {"F[1,3] (q U[1,2] r)", "the future formula '(q U[1,2] r)' inside F"},
           {"G (p -> F[1,3] F[1,2] q)", "the future formula 'F[1,2] q' inside F"},
           {"G (p -> (F[1,2] q U[1,3] r))", "the future formula 'F[1,2] q' inside U"},
           {"G (p -> O[1,2] F[1,3] q)", "future operator (U, F, G) inside a past operator"}}) {
    EXPECT_THAT(rejection_of(f), HasSubstr(sub)) << f;
  }
}

TEST(Fragment, DisjunctionOfTwoFutureObligations) {
  EXPECT_THAT(rejection_of("G (F[0,2] p | F[0,3] q)"), HasSubstr("disjunction of two future obligations"));
}

TEST(Fragment, NegatedUntilAndFutureInsidePast) {
  EXPECT_THAT(rejection_of("G !(p U[0,3] q)"), HasSubstr("negated until"));
  EXPECT_THAT(rejection_of("G O F p"), HasSubstr("future operator (U, F, G) inside a past operator"));
}

TEST(Fragment, TopLevelTimedOperatorsAcceptAnyInterval) {
  // A single request (position 0) needs only a clock since the start.
  for (const char* f : {"F[2,5] p", "G(1,3] p", "p U[2,4) q", "G[2,5] (p -> F[0,1] q)"}) {
    std::string error;
    Observer o = observer_of(ground_constraint(f), &error);
    EXPECT_TRUE(error.empty()) << f << ": " << error;
  }
}

TEST(Fragment, RowsAndSizes) {
  Observer inv = observer_of(ground_constraint("G (p -> q)"));
  EXPECT_EQ(inv.fragment_rows, std::vector<std::string>{"invariant G of a state formula"});
  EXPECT_EQ(inv.clocks, 0);
  Observer past = observer_of(ground_constraint("G (p -> O[0,4] q)"));
  EXPECT_EQ(past.fragment_rows, std::vector<std::string>{"past formula under G"});
  EXPECT_EQ(past.clocks, 1);
  EXPECT_EQ(past.max_constant, 4);
  Observer pf = observer_of(ground_constraint("G (p -> G[0,3] q)"));
  EXPECT_EQ(pf.fragment_rows, std::vector<std::string>{"bounded future under G, pastified"});
  EXPECT_EQ(pf.clocks, 1);
  Observer resp = observer_of(ground_constraint("G (p -> F[0,7] q)"));
  EXPECT_EQ(resp.fragment_rows, std::vector<std::string>{"bounded response (one clock per response)"});
  EXPECT_EQ(resp.clocks, 1);
  EXPECT_FALSE(resp.pending_variable.empty());
  EXPECT_EQ(resp.max_constant, 7);
}

TEST(Fragment, BoundedResponseIsPendingUntilAnswered) {
  Observer o = observer_of(ground_constraint("G (p -> F[0,3] q)"));
  ObserverRunner run(o, 1);
  run.step(0, {{"p", 0}, {"q", 0}});
  run.step(1, {{"p", 1}, {"q", 0}});
  EXPECT_TRUE(run.pending());
  EXPECT_FALSE(run.violated());
  run.step(4, {{"p", 0}, {"q", 1}});  // exactly 3 later: answered
  EXPECT_FALSE(run.pending());
  EXPECT_FALSE(run.violated());
  run.step(5, {{"p", 1}, {"q", 0}});
  run.step(Time(17, 2), {{"p", 0}, {"q", 1}});  // 3.5 later: too late
  EXPECT_TRUE(run.violated());
  EXPECT_EQ(run.location(), "bad");
}

// ---------------------------------------------------------------- parse errors

std::string first_error(const std::string& text) {
  models::Diagnostics d;
  auto cs = parse_constraints(text, "c.mtl", d);
  if (!d.has_errors()) {
    Vocabulary v;
    v.domains = {{"Location", {"m1", "m2"}}, {"Object", {"o1"}}};
    v.fluents = {{"RAt", {"Location"}}};
    v.durative_actions = {{"pick", {"Object"}}};
    ground_all(cs, v, d);
  }
  return d.all().empty() ? "" : d.all().front().format();
}

TEST(Parser, RationalBoundIsRefusedWithTheReason) {
  EXPECT_THAT(first_error("G (p -> F[0,2.5] q)"),
              HasSubstr("c.mtl:1:13: error: the time bound 2.5 is not an integer"));
  EXPECT_THAT(first_error("F<=1/2 p"), HasSubstr("1/2 is not an integer"));
}

TEST(Parser, ErrorsSayWhatWasExpected) {
  EXPECT_THAT(first_error("G (p -> q"),
              HasSubstr("c.mtl:1:10: error: expected ')' to close '(' opened at 1:3"));
  EXPECT_THAT(first_error("a: G p\nb: p &"), HasSubstr("c.mtl:2:7: error: expected an atom"));
  EXPECT_THAT(first_error("F[3,1] p"), HasSubstr("the interval [3,1] is empty"));
  EXPECT_THAT(first_error("F[0,3 p"), HasSubstr("expected ']' or ')' to close the interval"));
  EXPECT_THAT(first_error("G {p"), HasSubstr("expected '}'"));
  EXPECT_THAT(first_error("x: p\nx: q"), HasSubstr("c.mtl:2:1: error: constraint name 'x' is used twice"));
}

TEST(Parser, GroundingErrors) {
  EXPECT_THAT(first_error("G RAt(o1)"),
              HasSubstr("'o1' is an object of domain Object, but fluent RAt expects Location"));
  EXPECT_THAT(first_error("G At(o1, m1)"),
              HasSubstr("c.mtl:1:3: error: 'At' is not a fluent of the program"));
  EXPECT_THAT(first_error("G exists (Robot r) p"), HasSubstr("unknown domain 'Robot'"));
  EXPECT_THAT(first_error("G Perf(goto(m1))"), HasSubstr("'goto' is not a durative action"));
  EXPECT_THAT(first_error("G occ(s_pick(o1, o1))"), HasSubstr("takes 1 argument(s), 2 given"));
}

TEST(Parser, SyntaxForms) {
  models::Diagnostics d;
  auto cs = parse_constraints(
      "// comment\n"
      "a: G (p -> !F[0,10] q); b: G[2,inf) p\n"
      "c: G (p\n"
      "   -> q)   // continues inside parentheses\n"
      "G p\n"
      "  & q\n"  // a binary operator on the next line continues the formula
      "d: (p U(1,2] q) & (r S>3 p) & Y=1 p & O<2 p & H>=1 p & {x == 1} & F(0,4) p <-> true\n",
      "t.mtl", d);
  ASSERT_FALSE(d.has_errors()) << d.all().front().format();
  ASSERT_EQ(cs.size(), 5u);
  EXPECT_EQ(cs[0].name, "a");
  EXPECT_EQ(to_string(cs[0].formula), "G (p -> !F[0,10] q)");
  EXPECT_EQ(to_string(cs[1].formula), "G[2,inf) p");
  EXPECT_EQ(cs[3].name, "constraint_4");
  EXPECT_EQ(to_string(cs[3].formula), "(G p & q)");
  EXPECT_EQ(
      to_string(cs[4].formula),
      "((((((((p U(1,2] q) & (r S(3,inf) p)) & Y[1,1] p) & O[0,2) p) & H[1,inf) p) & {x == 1}) & F(0,4) p) "
      "<-> true)");
  // Printing is parseable again with the same meaning.
  for (const auto& c : cs) EXPECT_EQ(to_string(parse_formula(to_string(c.formula))), to_string(c.formula));
}

TEST(Parser, QuantifiersExpandOverTheDomain) {
  Vocabulary v;
  v.domains = {{"Location", {"m1", "m2"}}};
  v.fluents = {{"RAt", {"Location"}}, {"Spacious", {"Location"}}};
  models::Diagnostics d;
  FormulaPtr f = ground(parse_formula("exists (Location l) RAt(l) & Spacious(l)"), v, d);
  ASSERT_TRUE(f);
  EXPECT_EQ(to_string(f), "((RAt(m1) & Spacious(m1)) | (RAt(m2) & Spacious(m2)))");
  FormulaPtr g = ground(parse_formula("forall (Location l) RAt(l)"), v, d);
  EXPECT_EQ(to_string(g), "(RAt(m1) & RAt(m2))");
}

}  // namespace
}  // namespace gotiga::mtl2ta::testing
