// The printer and the expression builder: parse(print(e)) is e for every
// pair of operators, so the precedence table and the parser agree.
#include <gtest/gtest.h>

#include "gotiga/models/language/expression_builder.hpp"
#include "gotiga/models/language/parser.hpp"
#include "gotiga/models/language/printer.hpp"
#include "language_test_support.hpp"

using namespace gotiga::models;
using namespace gotiga::models::language;
using gotiga::models::test::text;

namespace {

bool same_tree(const Expr& a, const Expr& b) {
  if (a.kind != b.kind || a.op != b.op || a.name != b.name || a.value != b.value || a.postfix != b.postfix ||
      a.operands.size() != b.operands.size())
    return false;
  for (std::size_t k = 0; k < a.operands.size(); ++k)
    if (!same_tree(*a.operands[k], *b.operands[k])) return false;
  return true;
}

// print(e) parses back to e, without errors.
void expect_round_trip(const Expr& e) {
  const std::string printed = print(e);
  Diagnostics d;
  const ExprShared parsed = parse_expression(text(printed, "/nta/template/transition/label"), {}, d);
  ASSERT_FALSE(d.has_errors()) << printed << ": " << d.all().front().format();
  ASSERT_TRUE(parsed) << printed;
  EXPECT_TRUE(same_tree(e, *parsed)) << printed;
}

ExprPtr operation(Operator op, ExprPtr a, ExprPtr b) {
  if (precedence(op) == Precedence::assignment) {
    auto e = assignment(std::move(a), std::move(b));
    e->op = op;
    return e;
  }
  return binary(op, std::move(a), std::move(b));
}

std::vector<Operator> two_operand_operators() {
  std::vector<Operator> out;
  for (auto k = static_cast<int>(Operator::imply); k <= static_cast<int>(Operator::shift_right_assign); ++k)
    out.push_back(static_cast<Operator>(k));
  return out;  // not the comma: it separates the expressions of an update, it nests in nothing
}

}  // namespace

TEST(Printer, EveryPairOfOperatorsRoundTrips) {
  const auto ops = two_operand_operators();
  for (Operator outer : ops)
    for (Operator inner : ops) {
      expect_round_trip(
          *operation(outer, operation(inner, identifier("a"), identifier("b")), identifier("c")));
      expect_round_trip(
          *operation(outer, identifier("a"), operation(inner, identifier("b"), identifier("c"))));
    }
}

TEST(Printer, UnaryTernaryPostfixAndQuantifiersRoundTrip) {
  const auto ops = two_operand_operators();
  for (Operator op : ops) {
    expect_round_trip(*negation(operation(op, identifier("a"), identifier("b"))));
    auto minus = std::make_unique<Expr>();
    minus->kind = ExprKind::unary;
    minus->op = Operator::negate;
    minus->operands.push_back(identifier("a"));
    expect_round_trip(*operation(op, std::move(minus), integer(3)));
    auto choice = std::make_unique<Expr>();
    choice->kind = ExprKind::ternary;
    choice->operands.push_back(operation(op, identifier("c"), identifier("d")));
    choice->operands.push_back(operation(op, identifier("t"), identifier("u")));
    choice->operands.push_back(operation(op, identifier("e"), identifier("f")));
    expect_round_trip(*choice);
    expect_round_trip(*operation(op, std::move(choice), identifier("g")));
  }
  Diagnostics d;
  for (const char* source :
       {"forall (i : int[0, 3]) a[i] > 0 && b", "(exists (i : int[0, 2]) f(i)) || x'  == 0",
        "a[i + 1].f(2, -x)--", "- -x + !!b - - -3", "++a[0] * (sum (i : int[0, 2]) i)"}) {
    const ExprShared e = parse_expression(text(source), {}, d);
    ASSERT_TRUE(e) << source;
    expect_round_trip(*e);
  }
  EXPECT_FALSE(d.has_errors());
}

TEST(Printer, ParenthesesOnlyWhereNeeded) {
  EXPECT_EQ(print(*binary(Operator::subtract, identifier("a"),
                          binary(Operator::subtract, identifier("b"), identifier("c")))),
            "a - (b - c)");
  EXPECT_EQ(print(*binary(Operator::subtract, binary(Operator::subtract, identifier("a"), identifier("b")),
                          identifier("c"))),
            "a - b - c");
  EXPECT_EQ(
      print(*binary(Operator::multiply, binary(Operator::add, identifier("a"), integer(1)), integer(2))),
      "(a + 1) * 2");
  EXPECT_EQ(print(*negation(negation(identifier("b")))), "! !b");
  EXPECT_EQ(print(*binary(Operator::imply, binary(Operator::imply, identifier("p"), identifier("q")),
                          identifier("r"))),
            "(p imply q) imply r");
}

TEST(ExpressionBuilder, GuardsAndUpdates) {
  std::vector<ExprPtr> parts;
  parts.push_back(location_test("Arm", "calibrating"));
  parts.push_back(negation(comparison(Operator::less, identifier("x"), integer(3))));
  parts.push_back(comparison(Operator::equal, identifier("obs_turn"), integer(0)));
  EXPECT_EQ(print(*conjunction(std::move(parts))), "Arm.calibrating && !(x < 3) && obs_turn == 0");
  EXPECT_EQ(print(*conjunction({})), "true");
  EXPECT_EQ(print(*disjunction({})), "false");
  EXPECT_EQ(print(*assignment(identifier("obs_at_Arm_up"), boolean(false))), "obs_at_Arm_up = false");
  EXPECT_THROW(comparison(Operator::add, identifier("a"), identifier("b")), std::logic_error);
}

TEST(ExpressionBuilder, LongConjunctionsPrintAndParse) {
  std::vector<ExprPtr> parts;
  const std::vector<std::string> names = {"p0", "p1", "p2", "p3", "p4", "p5", "p6"};
  for (std::size_t k = 0; k < 20000; ++k) parts.push_back(identifier(names[k % names.size()]));
  const ExprPtr all = conjunction(std::move(parts));
  const std::string printed = print(*all);
  EXPECT_EQ(printed.substr(0, 14), "p0 && p1 && p2");
  expect_round_trip(*all);
}
