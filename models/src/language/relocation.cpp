#include "language/relocation.hpp"

#include <utility>
#include <vector>

namespace gotiga::models::language {

namespace {

// Where the lexer starts counting for a text at `origin` (lexer.cpp).
std::pair<int, int> lexer_start(const SourceLocation& origin) {
  int line = origin.line > 0 ? origin.line : 1;
  int column = origin.line > 0 && origin.column > 0 ? origin.column : 1;
  return {line, column};
}

}  // namespace

ExprPtr relocated(const Expr& tree, const SourceLocation& from, const SourceLocation& to) {
  const auto [from_line, from_column] = lexer_start(from);
  const auto [to_line, to_column] = lexer_start(to);
  auto copy = [&](const Expr& s) {
    auto d = std::make_unique<Expr>();
    d->kind = s.kind;
    d->op = s.op;
    d->name = s.name;
    d->value = s.value;
    d->postfix = s.postfix;
    d->begin = s.begin;
    d->end = s.end;
    d->where = s.where;
    if (s.where.line > 0) {
      // Only the first line of a label is shifted sideways by its column.
      if (s.where.line == from_line) d->where.column = s.where.column - from_column + to_column;
      d->where.line = s.where.line - from_line + to_line;
      d->where.file = to.file;
      d->where.element = to.element;
    }
    d->operands.reserve(s.operands.size());
    return d;
  };
  if (tree.bound_type) return nullptr;
  ExprPtr root = copy(tree);
  // Iterative: an operator chain is a left-deep tree as long as the chain.
  std::vector<std::pair<const Expr*, Expr*>> work{{&tree, root.get()}};
  while (!work.empty()) {
    auto [s, d] = work.back();
    work.pop_back();
    for (const auto& operand : s->operands) {
      if (!operand) {
        d->operands.push_back(nullptr);
        continue;
      }
      if (operand->bound_type) return nullptr;
      d->operands.push_back(copy(*operand));
      work.emplace_back(operand.get(), d->operands.back().get());
    }
  }
  return root;
}

}  // namespace gotiga::models::language
