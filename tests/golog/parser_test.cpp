// Parser: accepted syntax, errors at line:column saying what was expected,
// golog++ constructs outside the subset refused by name, notes given once.

#include "gotiga/golog/parser.hpp"

#include <gtest/gtest.h>

#include "support.hpp"

namespace gotiga::golog {
namespace {

std::string first_error(const std::string& text) {
  models::Diagnostics d;
  parse(text, "p.golog", d);
  for (const auto& x : d.all())
    if (x.severity == models::Severity::error) return x.format();
  return "";
}

TEST(GologParser, ParsesEveryItemKind) {
  models::Diagnostics d;
  syntax::File f = parse(R"(
    symbol domain D = { a, b }
    bool fluent F(D x) { initially: (a) = true; (b) = false; }
    rigid bool fluent R(D x);
    bool function g(D x) = F(x) & !R(x)
    action act(D x) { precondition: g(x) start_effect: F(x) = false; effect: forall (D y) if (F(y)) F(y) = false; duration: [1, 3] }
    instant action flip() { effect: F(a) = true; }
    procedure main() { choose { act(a); flip(); } concurrent { star flip(); test(true); } }
  )",
                         "p.golog", d);
  EXPECT_FALSE(d.has_errors()) << (d.all().empty() ? "" : d.all()[0].format());
  ASSERT_EQ(f.domains.size(), 1U);
  EXPECT_EQ(f.domains[0].objects.size(), 2U);
  ASSERT_EQ(f.fluents.size(), 2U);
  EXPECT_TRUE(f.fluents[1].rigid);
  EXPECT_EQ(f.fluents[0].initially.size(), 2U);
  ASSERT_EQ(f.actions.size(), 2U);
  EXPECT_TRUE(f.actions[1].instant);
  ASSERT_TRUE(f.actions[0].duration.has_value());
  EXPECT_EQ(f.actions[0].duration->second, 3);
  EXPECT_EQ(f.actions[0].effects[0].forall.size(), 1U);
  EXPECT_TRUE(f.actions[0].effects[0].condition != nullptr);
  ASSERT_EQ(f.procedures.size(), 1U);
}

TEST(GologParser, PrecedenceFollowsGologPlusPlus) {
  models::Diagnostics d;
  // `x != y & P(x)` compares terms first; `->` binds weakest; a quantifier's body extends right.
  auto f =
      parse("symbol domain D = {a}\nbool function g(D x, D y) = x != y & P(x) -> exists (D z) P(z) | P(y)\n",
            "p.golog", d);
  ASSERT_FALSE(d.has_errors());
  const syntax::Expr& e = *f.functions[0].body;
  ASSERT_EQ(e.kind, syntax::ExprKind::implication);
  ASSERT_EQ(e.children[0]->kind, syntax::ExprKind::conjunction);
  EXPECT_EQ(e.children[0]->children[0]->kind, syntax::ExprKind::term_neq);
  ASSERT_EQ(e.children[1]->kind, syntax::ExprKind::exists);
  EXPECT_EQ(e.children[1]->children[0]->kind, syntax::ExprKind::disjunction);
}

TEST(GologParser, ErrorsSayWhereAndWhatWasExpected) {
  EXPECT_EQ(first_error("symbol domain D = { a, }"),
            "p.golog:1:24: error: expected an object name, found `}`");
  EXPECT_EQ(first_error("symbol domain D = {a}\nprocedure main() {\n  test(true)\n}"),
            "p.golog:4:1: error: expected `;` after `test(...)`, found `}`");
  EXPECT_EQ(first_error("bool fluent F(D) ;"),
            "p.golog:1:16: error: expected a parameter name after its type `D`, found `)`");
  EXPECT_EQ(first_error("action a() { duration: [1 2] }"),
            "p.golog:1:27: error: expected `,` between the duration bounds, found the number `2`");
  EXPECT_EQ(first_error("procedure main() { a(); "),
            "p.golog:1:25: error: expected `}` to close the block, found the end of the file");
  EXPECT_EQ(first_error("/* open"),
            "p.golog:1:1: error: unterminated comment: expected `*/` before the end of the file");
  EXPECT_EQ(first_error("procedure main() { a() ; } $"),
            "p.golog:1:28: error: unexpected character `$`: expected a name, a number or an operator");
}

TEST(GologParser, RefusesGologPlusPlusConstructsByName) {
  EXPECT_NE(first_error("procedure main() { solve(3, r()) a(); }").find("`solve` is not supported"),
            std::string::npos);
  EXPECT_NE(first_error("procedure main() { search a(); }").find("`search` is not supported"),
            std::string::npos);
  EXPECT_NE(first_error("procedure main() { f(a) = true; }").find("assignments"), std::string::npos);
  EXPECT_NE(first_error("number domain N = {1, 2}").find("`number domain` is not supported"),
            std::string::npos);
  EXPECT_NE(first_error("symbol domain L = B | {t}").find("domain expressions"), std::string::npos);
  EXPECT_NE(first_error("symbol domain L = {t} | {u}").find("set operators"), std::string::npos);
  EXPECT_NE(first_error("location fluent loc(B x);").find("`location fluent` is not supported"),
            std::string::npos);
  EXPECT_NE(first_error("number function r() = 1").find("`number function` is not supported"),
            std::string::npos);
  EXPECT_NE(first_error("exog_action e() { }").find("`exog_action` is not supported"), std::string::npos);
  EXPECT_NE(first_error("action a() { senses: f() = g(); }").find("`senses:` is not supported"),
            std::string::npos);
  EXPECT_NE(first_error("component arm { }").find("`component` sections are not supported"),
            std::string::npos);
  EXPECT_NE(first_error("#include \"x\"").find("`#include` is not supported"), std::string::npos);
  EXPECT_NE(first_error("bool function f() = g() < 3").find("numeric comparisons"), std::string::npos);
  EXPECT_NE(first_error("procedure main() { during(a()) b(); }").find("`during` is not supported"),
            std::string::npos);
}

TEST(GologParser, PickAsStatementVersusActionName) {
  // golog++ would fail obscurely; we say how to call an action named `pick`.
  std::string e = first_error("procedure main() { pick(o1); }");
  EXPECT_NE(e.find("start(pick(..))"), std::string::npos) << e;
  models::Diagnostics d;
  parse("action pick(O o) { }\nprocedure main() { start(pick(o1)); end(pick(o1)); }", "p.golog", d);
  EXPECT_FALSE(d.has_errors());
}

TEST(GologParser, NotesSemanticDifferencesOnce) {
  models::Diagnostics d;
  parse("procedure main() { concurrent { a(); b(); } concurrent { a(); } pick (D x) a(x); pick (D y) a(y); }",
        "p.golog", d);
  int concurrent = 0, pick = 0;
  for (const auto& x : d.all()) {
    ASSERT_EQ(x.severity, models::Severity::note);
    if (x.message.find("interleaving") != std::string::npos) ++concurrent;
    if (x.message.find("pickBest") != std::string::npos) ++pick;
  }
  EXPECT_EQ(concurrent, 1);
  EXPECT_EQ(pick, 1);
}

TEST(GologParser, DeepNestingIsAnErrorNotACrash) {
  std::string text = "procedure main() ";
  for (int i = 0; i < 2000; ++i) text += "{";
  EXPECT_NE(first_error(text).find("nesting is too deep"), std::string::npos);
  std::string formula = "bool function f() = ";
  for (int i = 0; i < 2000; ++i) formula += "!(";
  EXPECT_NE(first_error(formula).find("nesting is too deep"), std::string::npos);
}

// The seed paper writes a nondeterministic branch `a | b` and interleaving
// `a || b` between statements; the error at the operator says how this
// dialect writes them.
const std::string header = "action a() { }\naction b() { }\n";

TEST(GologPaperSyntax, BranchingWithABarSaysToWriteChoose) {
  for (const char* body : {"  start(a()) | start(b());", "  a() | b();", "  { a(); } | { b(); }",
                           "  a(); | b();", "  test(true) | b();"}) {
    SCOPED_TRACE(body);
    const std::string e = first_error(header + "procedure main() {\n" + std::string(body) + "\n}\n");
    EXPECT_EQ(e.rfind("p.golog:4:", 0), 0u) << e;
    EXPECT_NE(e.find("`|` between statements is not supported: a nondeterministic branch is written "
                     "`choose { a(..); b(..); }`"),
              std::string::npos)
        << e;
  }
  // The column is the bar's.
  EXPECT_EQ(first_error(header + "procedure main() {\n  a() | b();\n}\n").rfind("p.golog:4:7: error: ", 0),
            0u);
}

TEST(GologPaperSyntax, InterleavingWithTwoBarsSaysToWriteConcurrent) {
  const std::string e = first_error(header + "procedure main() {\n  a() || b();\n}\n");
  EXPECT_EQ(e.rfind("p.golog:4:7: error: `||` between statements is not supported: interleaving is written "
                    "`concurrent { a(..); b(..); }`",
                    0),
            0u)
      << e;
}

TEST(GologPaperSyntax, ABarInAFormulaIsStillOr) {
  models::Diagnostics d;
  parse(header +
            "bool fluent F() { initially: () = true; }\nprocedure main() {\n  test(F() | F());\n  a();\n}\n",
        "p.golog", d);
  EXPECT_FALSE(d.has_errors());
}

}  // namespace
}  // namespace gotiga::golog
