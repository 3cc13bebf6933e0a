#include "gotiga/models/language/ast.hpp"

#include <array>

#include "gotiga/models/nesting.hpp"

namespace gotiga::models::language {

Expr::~Expr() {
  dismantle(operands, &Expr::operands);
}

namespace {

constexpr std::size_t operator_count = static_cast<std::size_t>(Operator::sum) + 1;

// Indexed by Operator; the order must match the enum.
constexpr std::array<OperatorSyntax, operator_count> operator_table = {{
    {"", Precedence::primary},         {"-", Precedence::unary},          {"+", Precedence::unary},
    {"!", Precedence::unary},          {"~", Precedence::unary},          {",", Precedence::comma},
    {"imply", Precedence::imply},      {"||", Precedence::logical_or},    {"&&", Precedence::logical_and},
    {"|", Precedence::bit_or},         {"^", Precedence::bit_xor},        {"&", Precedence::bit_and},
    {"==", Precedence::equality},      {"!=", Precedence::equality},      {"<", Precedence::relation},
    {"<=", Precedence::relation},      {">=", Precedence::relation},      {">", Precedence::relation},
    {"<?", Precedence::min_max},       {">?", Precedence::min_max},       {"<<", Precedence::shift},
    {">>", Precedence::shift},         {"+", Precedence::additive},       {"-", Precedence::additive},
    {"*", Precedence::multiplicative}, {"/", Precedence::multiplicative}, {"%", Precedence::multiplicative},
    {"=", Precedence::assignment},     {"+=", Precedence::assignment},    {"-=", Precedence::assignment},
    {"*=", Precedence::assignment},    {"/=", Precedence::assignment},    {"%=", Precedence::assignment},
    {"&=", Precedence::assignment},    {"|=", Precedence::assignment},    {"^=", Precedence::assignment},
    {"<<=", Precedence::assignment},   {">>=", Precedence::assignment},   {"++", Precedence::unary},
    {"--", Precedence::unary},         {"forall", Precedence::primary},   {"exists", Precedence::primary},
    {"sum", Precedence::primary},
}};

static_assert(operator_table[static_cast<std::size_t>(Operator::comma)].spelling == ",");
static_assert(operator_table[static_cast<std::size_t>(Operator::modulo)].spelling == "%");
static_assert(operator_table[static_cast<std::size_t>(Operator::assign)].spelling == "=");
static_assert(operator_table[static_cast<std::size_t>(Operator::shift_right_assign)].spelling == ">>=");
static_assert(operator_table[static_cast<std::size_t>(Operator::decrement)].spelling == "--");
static_assert(operator_table[static_cast<std::size_t>(Operator::sum)].spelling == "sum");

}  // namespace

const OperatorSyntax& operator_syntax(Operator op) {
  return operator_table[static_cast<std::size_t>(op)];
}

bool is_comparison(Operator op) {
  return op == Operator::less || op == Operator::less_equal || op == Operator::equal ||
         op == Operator::not_equal || op == Operator::greater_equal || op == Operator::greater;
}

Operator negated_comparison(Operator op) {
  switch (op) {
    case Operator::less:
      return Operator::greater_equal;
    case Operator::less_equal:
      return Operator::greater;
    case Operator::greater:
      return Operator::less_equal;
    case Operator::greater_equal:
      return Operator::less;
    case Operator::equal:
      return Operator::not_equal;
    case Operator::not_equal:
      return Operator::equal;
    default:
      return Operator::none;
  }
}

Operator mirrored_comparison(Operator op) {
  switch (op) {
    case Operator::less:
      return Operator::greater;
    case Operator::less_equal:
      return Operator::greater_equal;
    case Operator::greater:
      return Operator::less;
    case Operator::greater_equal:
      return Operator::less_equal;
    case Operator::equal:
    case Operator::not_equal:
      return op;
    default:
      return Operator::none;
  }
}

Operator compound_operation(Operator op) {
  switch (op) {
    case Operator::add_assign:
      return Operator::add;
    case Operator::subtract_assign:
      return Operator::subtract;
    case Operator::multiply_assign:
      return Operator::multiply;
    case Operator::divide_assign:
      return Operator::divide;
    case Operator::modulo_assign:
      return Operator::modulo;
    case Operator::and_assign:
      return Operator::bit_and;
    case Operator::or_assign:
      return Operator::bit_or;
    case Operator::xor_assign:
      return Operator::bit_xor;
    case Operator::shift_left_assign:
      return Operator::shift_left;
    case Operator::shift_right_assign:
      return Operator::shift_right;
    default:
      return Operator::none;
  }
}

}  // namespace gotiga::models::language
