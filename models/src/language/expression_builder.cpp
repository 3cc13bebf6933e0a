#include "gotiga/models/language/expression_builder.hpp"

#include <stdexcept>

namespace gotiga::models::language {

namespace {

ExprPtr node(ExprKind kind) {
  auto e = std::make_unique<Expr>();
  e->kind = kind;
  return e;
}

// A left-deep chain: its depth is the printer's and the compiler's loop, not their stack.
ExprPtr chain(Operator op, std::vector<ExprPtr> operands, bool empty_value) {
  if (operands.empty()) return boolean(empty_value);
  ExprPtr e = std::move(operands.front());
  for (std::size_t k = 1; k < operands.size(); ++k) e = binary(op, std::move(e), std::move(operands[k]));
  return e;
}

}  // namespace

ExprPtr identifier(std::string name) {
  auto e = node(ExprKind::identifier);
  e->name = std::move(name);
  return e;
}

ExprPtr integer(std::int64_t value) {
  auto e = node(ExprKind::integer);
  e->value = value;
  return e;
}

ExprPtr boolean(bool value) {
  auto e = node(ExprKind::boolean);
  e->value = value ? 1 : 0;
  return e;
}

ExprPtr binary(Operator op, ExprPtr a, ExprPtr b) {
  auto e = node(ExprKind::binary);
  e->op = op;
  e->operands.push_back(std::move(a));
  e->operands.push_back(std::move(b));
  return e;
}

ExprPtr comparison(Operator op, ExprPtr a, ExprPtr b) {
  if (!is_comparison(op)) throw std::logic_error("comparison with a non-comparison operator");
  return binary(op, std::move(a), std::move(b));
}

ExprPtr negation(ExprPtr e) {
  auto n = node(ExprKind::unary);
  n->op = Operator::logical_not;
  n->operands.push_back(std::move(e));
  return n;
}

ExprPtr conjunction(std::vector<ExprPtr> operands) {
  return chain(Operator::logical_and, std::move(operands), true);
}

ExprPtr disjunction(std::vector<ExprPtr> operands) {
  return chain(Operator::logical_or, std::move(operands), false);
}

ExprPtr location_test(std::string process, std::string location) {
  auto e = node(ExprKind::member);
  e->name = std::move(location);
  e->operands.push_back(identifier(std::move(process)));
  return e;
}

ExprPtr assignment(ExprPtr target, ExprPtr value) {
  auto e = node(ExprKind::assignment);
  e->op = Operator::assign;
  e->operands.push_back(std::move(target));
  e->operands.push_back(std::move(value));
  return e;
}

}  // namespace gotiga::models::language
