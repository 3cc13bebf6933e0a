// Hostile MTL input: deep nesting is an error at its position (never a stack
// overflow), long chains of & | <-> are grouped into balanced trees (their
// depth is logarithmic, observers are built in near-linear time), and the
// observer runner checks its integer arithmetic.

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "test_support.hpp"

namespace gotiga::mtl2ta {
namespace {

using testing::ground_constraint;
using testing::observer_of;

std::string repeat(const std::string& s, int n) {
  std::string r;
  for (int i = 0; i < n; ++i) r += s;
  return r;
}

std::string joined(const std::string& item, const std::string& separator, int n) {
  std::string s = item;
  for (int i = 1; i < n; ++i) s += separator + item;
  return s;
}

int depth(const Formula& f) {
  int d = 0;
  for (const auto& o : f.operands) d = std::max(d, depth(*o));
  return d + 1;
}

std::string first_error(const std::string& text) {
  models::Diagnostics d;
  (void)parse_constraints(text, "c.mtl", d);
  for (const auto& x : d.all())
    if (x.severity == models::Severity::error) return x.format();
  return "";
}

TEST(MtlHostile, DeepNestingIsAnErrorAtItsPosition) {
  const std::string too_deep = "nesting is too deep (more than 256 levels";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"parentheses", "G " + repeat("(", 5000) + "p" + repeat(")", 5000)},
      {"negations", "G " + repeat("!", 100'000) + "p"},
      {"prefix operators", repeat("G F[0,2] ", 5000) + "p"},
      {"implications", "G " + joined("p", " -> ", 5000)},
      {"untils", "G " + joined("p", " U ", 5000)},
      {"quantifiers", "G " + repeat("exists (D x) ", 5000) + "p"},
      {"terms", "G P" + repeat("(f", 5000) + repeat(")", 5000)},
  };
  for (const auto& [what, text] : cases) {
    SCOPED_TRACE(what);
    std::string e = first_error(text + "\n");
    EXPECT_NE(e.find(too_deep), std::string::npos) << e.substr(0, 300);
    EXPECT_EQ(e.rfind("c.mtl:1:", 0), 0U) << e.substr(0, 300);
  }
  EXPECT_EQ(first_error("G " + repeat("(", 200) + "p" + repeat(")", 200) + "\n"), "");
}

TEST(MtlHostile, LongChainsAreBalancedTrees) {
  // 4000 conjuncts took 17 s (quadratic keys and printing on a 4000-deep tree).
  for (const std::string op : {" & ", " | ", " <-> "}) {
    SCOPED_TRACE(op);
    FormulaPtr f = parse_formula("G (" + joined("p", op, 100'000) + ")");
    EXPECT_LE(depth(*f), 20);
  }
  // Short chains stay as written (left-associative).
  EXPECT_EQ(to_string(parse_formula("a & b & c & d")), "(((a & b) & c) & d)");
  FormulaPtr big = parse_formula(joined("a", " & ", 100));
  EXPECT_EQ(to_string(parse_formula(to_string(big))), to_string(big));
}

TEST(MtlHostile, ALongConjunctionCompilesToAnObserver) {
  std::string conjuncts = "{x > 0}";
  for (int i = 1; i < 4000; ++i) conjuncts += " & {x > " + std::to_string(i) + "}";
  Observer o = observer_of(ground_constraint("G (" + conjuncts + ")"));
  ASSERT_FALSE(o.automaton.locations.empty());
  // G does not constrain position 0 (docs/observers.md): the value at position 1 decides.
  ObserverRunner above(o, 1);
  above.step(0, {{"x", 0}});
  above.step(1, {{"x", 4000}});
  EXPECT_FALSE(above.violated());
  ObserverRunner below(o, 1);
  below.step(0, {{"x", 0}});
  below.step(1, {{"x", 3999}});
  EXPECT_TRUE(below.violated());
}

TEST(MtlHostile, QuantifiersOverALargeDomainAreBalanced) {
  Vocabulary v;
  Domain d;
  d.name = "D";
  for (int i = 0; i < 2000; ++i) d.objects.push_back(std::string(1, 'o') + std::to_string(i));
  v.domains.push_back(d);
  v.fluents.push_back({"P", {"D"}});
  models::Diagnostics diags;
  FormulaPtr f = ground(parse_formula("G forall (D x) P(x)"), v, diags);
  ASSERT_FALSE(diags.has_errors());
  EXPECT_LE(depth(*f), 20);
}

TEST(MtlHostile, TheObserverRunnerChecksItsArithmetic) {
  auto run = [](const std::string& expression, std::int64_t x) {
    Observer o = observer_of(ground_constraint("G {" + expression + "}"));
    ObserverRunner r(o, 1);
    r.step(0, {{"x", 0}});  // G does not constrain position 0
    r.step(1, {{"x", x}});
    return r.violated();
  };
  EXPECT_THROW(run("x * x * x > 0", std::int64_t{1} << 30), std::overflow_error);
  EXPECT_THROW(run("x < 99999999999999999999", 1), std::logic_error);
  EXPECT_FALSE(run("x * 0 == 0", 3));  // was "division by zero"
  EXPECT_TRUE(run("x * 0 == 1", 3));
}

// The seed paper's (and many textbooks') arrows `=>` and `<=>`: an error at
// the arrow saying to write `->` or `<->`.
TEST(MtlPaperSyntax, DoubleArrowImplicationSaysToWriteASingleArrow) {
  EXPECT_EQ(first_error("c: G (p\n  => F[0,3] q)\n"),
            "c.mtl:2:3: error: `=>` is not an operator here: write `->` for implication");
}

TEST(MtlPaperSyntax, DoubleArrowEquivalenceSaysToWriteLeftRightArrow) {
  EXPECT_EQ(first_error("c: G (p <=> q)\n"),
            "c.mtl:1:9: error: `<=>` is not an operator here: write `<->` for equivalence");
}

TEST(MtlPaperSyntax, TheArrowsOfThisSyntaxStillParse) {
  EXPECT_EQ(first_error("c: G (p -> F[0,3] q)\nd: G (p <-> q)\n"), "");
}

}  // namespace
}  // namespace gotiga::mtl2ta
