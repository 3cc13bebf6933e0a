#include "gotiga/models/language/printer.hpp"

#include <vector>

namespace gotiga::models::language {

namespace {

Precedence tighter(Precedence p) {
  return static_cast<Precedence>(static_cast<int>(p) + 1);
}

Precedence precedence_of(const Expr& e) {
  switch (e.kind) {
    case ExprKind::integer:
      return e.value < 0 ? Precedence::unary : Precedence::primary;
    case ExprKind::unary:
      return Precedence::unary;
    case ExprKind::increment:
      return e.postfix ? Precedence::postfix : Precedence::unary;
    case ExprKind::binary:
      return precedence(e.op);
    case ExprKind::assignment:
      return Precedence::assignment;
    case ExprKind::ternary:
      return Precedence::ternary;
    case ExprKind::call:
    case ExprKind::index:
    case ExprKind::member:
    case ExprKind::prime:
      return Precedence::postfix;
    // The body of a quantifier extends as far as it can: as an operand it is parenthesised.
    case ExprKind::quantifier:
      return Precedence::comma;
    default:
      return Precedence::primary;
  }
}

class Printer {
 public:
  std::string out;

  void expression(const Expr& e, Precedence at_least) {
    const bool parenthesised = precedence_of(e) < at_least;
    if (parenthesised) out += '(';
    bare(e);
    if (parenthesised) out += ')';
  }

 private:
  void bare(const Expr& e) {
    const auto& o = e.operands;
    switch (e.kind) {
      case ExprKind::integer:
        out += std::to_string(e.value);
        return;
      case ExprKind::boolean:
        out += e.value ? "true" : "false";
        return;
      case ExprKind::real:
      case ExprKind::string:
      case ExprKind::identifier:
        out += e.name;
        return;
      case ExprKind::deadlock:
        out += "deadlock";
        return;
      case ExprKind::unary:
        return prefix(spelling(e.op), *o[0]);
      case ExprKind::increment:
        if (!e.postfix) return prefix(spelling(e.op), *o[0]);
        expression(*o[0], Precedence::postfix);
        out += spelling(e.op);
        return;
      case ExprKind::binary:
        return binary(e);
      case ExprKind::assignment:
        // A conditional on the left is parenthesised: its else branch would take the assignment.
        expression(*o[0], Precedence::logical_or);
        out += ' ';
        out += spelling(e.op);
        out += ' ';
        expression(*o[1], Precedence::assignment);
        return;
      case ExprKind::ternary:
        expression(*o[0], Precedence::logical_or);
        out += " ? ";
        expression(*o[1], Precedence::assignment);
        out += " : ";
        expression(*o[2], Precedence::assignment);
        return;
      case ExprKind::call:
        expression(*o[0], Precedence::postfix);
        out += '(';
        for (std::size_t k = 1; k < o.size(); ++k) {
          if (k > 1) out += ", ";
          expression(*o[k], Precedence::imply);
        }
        out += ')';
        return;
      case ExprKind::index:
        expression(*o[0], Precedence::postfix);
        out += '[';
        expression(*o[1], Precedence::imply);
        out += ']';
        return;
      case ExprKind::member:
        expression(*o[0], Precedence::postfix);
        out += '.';
        out += e.name;
        return;
      case ExprKind::prime:
        expression(*o[0], Precedence::postfix);
        out += '\'';
        return;
      case ExprKind::quantifier:
        out += spelling(e.op);
        out += " (";
        out += e.name;
        out += " : ";
        out += e.bound_type ? print(*e.bound_type) : std::string("int");
        out += ") ";
        expression(*o[0], Precedence::imply);
        return;
    }
  }

  void prefix(std::string_view op, const Expr& operand) {
    Printer inner;
    inner.expression(operand, Precedence::unary);
    out += op;
    // `- -x`, `! !b`: two operators written together would lex as another one.
    if (!inner.out.empty() && inner.out.front() == op.back()) out += ' ';
    out += inner.out;
  }

  // A chain of one precedence (`a + b - c`, `p && q && r`) is walked along its
  // left spine in a loop: generated conjunctions may be long.
  void binary(const Expr& e) {
    const Precedence p = precedence(e.op);
    if (p == Precedence::imply) {  // right associative
      expression(*e.operands[0], tighter(p));
      out += " imply ";
      expression(*e.operands[1], p);
      return;
    }
    std::vector<const Expr*> spine{&e};
    const Expr* leftmost = e.operands[0].get();
    while (leftmost->kind == ExprKind::binary && precedence(leftmost->op) == p) {
      spine.push_back(leftmost);
      leftmost = leftmost->operands[0].get();
    }
    expression(*leftmost, p);
    for (auto it = spine.rbegin(); it != spine.rend(); ++it) {
      const Expr& step = **it;
      if (step.op == Operator::comma) {
        out += ", ";
      } else {
        out += ' ';
        out += spelling(step.op);
        out += ' ';
      }
      expression(*step.operands[1], tighter(p));
    }
  }
};

}  // namespace

std::string print(const Expr& e) {
  Printer p;
  p.expression(e, Precedence::comma);
  return std::move(p.out);
}

std::string print(const TypeSyntax& t) {
  std::string out;
  if (t.is_const) out += "const ";
  if (t.is_meta) out += "meta ";
  if (t.is_urgent) out += "urgent ";
  if (t.is_broadcast) out += "broadcast ";
  if (t.is_hybrid) out += "hybrid ";
  switch (t.base) {
    case TypeSyntax::Base::int_:
      out += "int";
      if (t.lower && t.upper) {
        out += '[';
        out += print(*t.lower);
        out += ", ";
        out += print(*t.upper);
        out += ']';
      }
      break;
    case TypeSyntax::Base::bool_:
      out += "bool";
      break;
    case TypeSyntax::Base::clock:
      out += "clock";
      break;
    case TypeSyntax::Base::chan:
      out += "chan";
      break;
    case TypeSyntax::Base::void_:
      out += "void";
      break;
    case TypeSyntax::Base::double_:
      out += "double";
      break;
    case TypeSyntax::Base::string_:
      out += "string";
      break;
    case TypeSyntax::Base::scalar:
      out += "scalar[";
      if (t.scalar_size) out += print(*t.scalar_size);
      out += ']';
      break;
    case TypeSyntax::Base::struct_:
      out += "struct {";
      for (const auto& f : t.fields) {
        out += ' ';
        out += f.type ? print(*f.type) : std::string("int");
        out += ' ';
        out += f.name;
        for (const auto& d : f.dimensions) {
          out += '[';
          if (d.size) out += print(*d.size);
          if (!d.size && d.index_type) out += print(*d.index_type);
          out += ']';
        }
        out += ';';
      }
      out += " }";
      break;
    case TypeSyntax::Base::named:
      out += t.name;
      break;
  }
  return out;
}

}  // namespace gotiga::models::language
