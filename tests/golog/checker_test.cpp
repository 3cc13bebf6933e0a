// Checker: names, types, effects, initial state, macros, procedures.

#include <gtest/gtest.h>

#include "support.hpp"

namespace gotiga::golog {
namespace {

using testing::errors_of;

const std::string header = R"(symbol domain L = { m1, m2 }
symbol domain O = { o1 }
bool fluent At(O o, L l) { initially: (o1, m1) = true; }
rigid bool fluent Big(L l) { initially: (m2) = true; }
action go(L from, L to) { precondition: !Perf(go(from, to)) effect: At(o1, to) = true; }
instant action tick() { }
)";

TEST(GologChecker, AcceptsAWellTypedProgram) {
  EXPECT_EQ(errors_of(header + "procedure main() { pick (L x) { test(Big(x)); go(m1, x); } tick(); }"), "");
}

TEST(GologChecker, UnknownNamesAndTypeErrorsHavePositions) {
  EXPECT_EQ(errors_of(header + "procedure main() { go(m1, o1); }"),
            "t.golog:7:27: error: argument 2 of action `go` must be a L, `o1` is a O\n");
  EXPECT_EQ(errors_of(header + "procedure main() { go(m1); }"),
            "t.golog:7:20: error: action `go` takes 2 argument(s), 1 given\n");
  EXPECT_EQ(errors_of(header + "procedure main() { fly(); }"),
            "t.golog:7:20: error: unknown action or procedure `fly`\n");
  EXPECT_EQ(errors_of(header + "procedure main() { test(At(o1, m3)); }"),
            "t.golog:7:32: error: unknown name `m3`: expected an object or a variable in scope\n");
  EXPECT_EQ(errors_of(header + "procedure main() { test(m1 == o1); }"),
            "t.golog:7:25: error: comparison of `m1` (a L) with `o1` (a O): expected the same domain\n");
  EXPECT_NE(errors_of(header + "procedure main() { test(go(m1, m2)); }").find("is an action, not a formula"),
            std::string::npos);
  EXPECT_NE(errors_of(header + "procedure main() { start(tick()); }").find("instant action"),
            std::string::npos);
  EXPECT_NE(errors_of(header + "bool fluent F(Q q);\nprocedure main() { }").find("unknown type `Q`"),
            std::string::npos);
  EXPECT_NE(
      errors_of(header + "bool fluent F(symbol q);\nprocedure main() { }").find("`symbol` is not supported"),
      std::string::npos);
  EXPECT_NE(errors_of(header + "procedure main() { pick (L o1) tick(); }").find("has the name of an object"),
            std::string::npos);
  EXPECT_NE(errors_of(header + "procedure main() { test(Perf(tick())); }").find("never running"),
            std::string::npos);
}

TEST(GologChecker, NamesAreUniqueAndUppaalSafe) {
  EXPECT_NE(errors_of(header + "bool fluent m1();\nprocedure main() { }").find("already declared as object"),
            std::string::npos);
  EXPECT_NE(errors_of("symbol domain D = { clock }\nprocedure main() { }").find("reserved in UPPAAL"),
            std::string::npos);
  // Math functions are reserved too (UPPAAL's shared list), and so are the words golog adds to it.
  EXPECT_NE(errors_of("symbol domain D = { sqrt }\nprocedure main() { }").find("reserved in UPPAAL"),
            std::string::npos);
  EXPECT_NE(errors_of("symbol domain D = { xor }\nprocedure main() { }").find("reserved in UPPAAL"),
            std::string::npos);
  EXPECT_NE(errors_of("symbol domain D = { c0 }\nprocedure main() { }").find("duration clocks"),
            std::string::npos);
  EXPECT_NE(errors_of("bool fluent program_final();\nprocedure main() { }").find("reserved for the PTA"),
            std::string::npos);
  EXPECT_NE(errors_of("symbol domain D = { }\nprocedure main() { }").find("is empty"), std::string::npos);
}

TEST(GologChecker, EffectsMustNotContradictOrTouchRigidFluents) {
  EXPECT_NE(errors_of(header + "action bad(L l) { effect: At(o1, l) = true; At(o1, l) = false; }\n"
                               "procedure main() { }")
                .find("conflicting effects of `e_bad(m1)`"),
            std::string::npos);
  EXPECT_NE(errors_of(header + "instant action grow() { effect: Big(m1) = true; }\nprocedure main() { }")
                .find("`Big` is rigid"),
            std::string::npos);
  // Only some instances conflict (from == to): an error only if such a step is taken.
  const std::string move = "action move(L from, L to) { effect: At(o1, from) = false; At(o1, to) = true; }\n";
  EXPECT_EQ(errors_of(header + move + "procedure main() { move(m1, m2); }"), "");
  std::string taken = errors_of(header + move + "procedure main() { move(m1, m1); }");
  EXPECT_NE(taken.find("conflicting effects: `e_move(m1,m1)` sets `At(o1,m1)` both true and false"),
            std::string::npos)
      << taken;
}

TEST(GologChecker, InitialStateIsClosedWorldAndDeterminate) {
  EXPECT_NE(
      errors_of(header + "bool fluent F(L l) { initially: (l) = true; (m1) = false; }\nprocedure main() { }")
          .find("non-determinate initial state: `F(m1)` is set to false here and to true at t.golog:7:33"),
      std::string::npos);
  models::Diagnostics d;
  CheckedProgram p = load_program(
      header + "bool fluent F(L l) { initially: (l) = true; }\nprocedure main() { }", "t.golog", d);
  const Theory& t = *p.theory;
  auto f = *t.find_fluent("F");
  EXPECT_TRUE(t.initial().get(t.fluent_atom(f, {0})));
  EXPECT_TRUE(t.initial().get(t.fluent_atom(f, {1})));
  auto at = *t.find_fluent("At");
  EXPECT_TRUE(t.initial().get(t.fluent_atom(at, {0, 0})));
  EXPECT_FALSE(t.initial().get(t.fluent_atom(at, {0, 1})));  // closed world
  EXPECT_TRUE(t.rigid_value(*t.find_fluent("Big"), {1}));
  EXPECT_FALSE(t.rigid_value(*t.find_fluent("Big"), {0}));
}

TEST(GologChecker, MacrosAndProceduresAreInlinedAndMustBeAcyclic) {
  EXPECT_NE(errors_of(header + "bool function f() = g()\nbool function g() = f()\nprocedure main() { }")
                .find("is recursive"),
            std::string::npos);
  EXPECT_NE(errors_of(header + "procedure p() { q(); }\nprocedure q() { p(); }\nprocedure main() { p(); }")
                .find("is recursive"),
            std::string::npos);
  EXPECT_NE(
      errors_of(header + "procedure p(L x) { go(x, x); }\nprocedure main() { p(o1); }").find("must be a L"),
      std::string::npos);
  EXPECT_NE(errors_of(header).find("no `procedure main()`"), std::string::npos);
}

TEST(GologChecker, GroundsQuantifiersAndRigidFluents) {
  models::Diagnostics d;
  CheckedProgram p =
      load_program(header +
                       "bool function here(L l) = exists (O o) At(o, l) & Big(l)\n"
                       "procedure main() { test(here(m1)); test(forall (L l) (Big(l) -> here(l))); }",
                   "t.golog", d);
  // Big(m1) is false, so here(m1) folds to false: the program's only test is the constant false.
  ASSERT_EQ(p.main->kind, ProgramKind::sequence);
  EXPECT_EQ(p.main->children[0]->test, p.theory->formulas().falsity());
  // forall l. Big(l) -> here(l)  =  here(m2)  =  At(o1, m2)
  EXPECT_EQ(p.theory->formula_text(p.main->children[1]->test), "At(o1,m2)");
}

}  // namespace
}  // namespace gotiga::golog
