// Expressions → bytecode, with type checks and constant folding.
#include <algorithm>

#include "language/compiler.hpp"

namespace gotiga::models::language {

namespace {

// `a op b` for constant operands; nullopt, with the reason in `why`, when the
// operation fails (division by zero, a bad shift, a result beyond 64 bits).
std::optional<std::int64_t> fold(Operator op, std::int64_t a, std::int64_t b, std::string& why) {
  std::int64_t r = 0;
  auto overflow = [&]() -> std::optional<std::int64_t> {
    why = "integer overflow: " + std::to_string(a) + " " + std::string(spelling(op)) + " " +
          std::to_string(b) + " is outside the 64-bit range";
    return std::nullopt;
  };
  switch (op) {
    case Operator::add:
      return __builtin_add_overflow(a, b, &r) ? overflow() : r;
    case Operator::subtract:
      return __builtin_sub_overflow(a, b, &r) ? overflow() : r;
    case Operator::multiply:
      return __builtin_mul_overflow(a, b, &r) ? overflow() : r;
    case Operator::divide:
    case Operator::modulo:
      if (b == 0) {
        why = op == Operator::divide ? "division by zero" : "modulo by zero";
        return std::nullopt;
      }
      if (b == -1 && a == INT64_MIN) return overflow();
      return op == Operator::divide ? a / b : a % b;
    case Operator::bit_and:
      return a & b;
    case Operator::bit_or:
      return a | b;
    case Operator::bit_xor:
      return a ^ b;
    case Operator::shift_left:
    case Operator::shift_right:
      if (b < 0 || b > 62) {
        why = "shift by " + std::to_string(b);
        return std::nullopt;
      }
      if (op == Operator::shift_right) return a >> b;
      if (a > (INT64_MAX >> b) || a < (INT64_MIN >> b)) return overflow();
      return a * (std::int64_t{1} << b);
    case Operator::minimum:
      return std::min(a, b);
    case Operator::maximum:
      return std::max(a, b);
    case Operator::less:
      return a < b;
    case Operator::less_equal:
      return a <= b;
    case Operator::equal:
      return a == b;
    case Operator::not_equal:
      return a != b;
    case Operator::greater_equal:
      return a >= b;
    case Operator::greater:
      return a > b;
    case Operator::logical_and:
      return (a != 0) && (b != 0);
    case Operator::logical_or:
      return (a != 0) || (b != 0);
    case Operator::imply:
      return (a == 0) || (b != 0);
    default:
      break;
  }
  why = "unknown operator '" + std::string(spelling(op)) + "'";
  return std::nullopt;
}

Op arithmetic_op(Operator op) {
  switch (op) {
    case Operator::add:
      return Op::add;
    case Operator::subtract:
      return Op::sub;
    case Operator::multiply:
      return Op::mul;
    case Operator::divide:
      return Op::div;
    case Operator::modulo:
      return Op::mod;
    case Operator::bit_and:
      return Op::bit_and;
    case Operator::bit_or:
      return Op::bit_or;
    case Operator::bit_xor:
      return Op::bit_xor;
    case Operator::shift_left:
      return Op::shift_left;
    case Operator::shift_right:
      return Op::shift_right;
    case Operator::minimum:
      return Op::minimum;
    case Operator::maximum:
      return Op::maximum;
    case Operator::less:
      return Op::less;
    case Operator::less_equal:
      return Op::less_equal;
    case Operator::equal:
      return Op::equal;
    case Operator::not_equal:
      return Op::not_equal;
    case Operator::greater_equal:
      return Op::greater_equal;
    default:
      return Op::greater;
  }
}

// Operations that fail at run time (their instruction carries an error site).
bool can_fail(Op op) {
  return op == Op::add || op == Op::sub || op == Op::mul || op == Op::div || op == Op::mod || op == Op::neg ||
         op == Op::shift_left || op == Op::shift_right;
}

}  // namespace

std::string expression_text(const Expr& e, const std::string& source) {
  if (e.begin < e.end && e.end <= source.size()) return source.substr(e.begin, e.end - e.begin);
  return e.name;
}

std::string expression_excerpt(const Expr& e, const std::string& source) {
  constexpr std::size_t longest = 80;
  if (e.begin < e.end && e.end <= source.size()) {
    if (e.end - e.begin <= longest) return source.substr(e.begin, e.end - e.begin);
    return source.substr(e.begin, longest - 3) + "...";
  }
  return e.name;
}

void Compiler::emit_constant(std::int64_t v) {
  if (v >= INT32_MIN && v <= INT32_MAX)
    emit(Op::push, static_cast<std::int32_t>(v));
  else
    sys_.program.code.push_back(wide_push(v));
}

std::int32_t Compiler::operation_site(const Expr& e) {
  std::string what = "'";
  what += expression_excerpt(e, source_text);
  what += "'";
  return site(e.where, std::move(what));
}

Compiler::Compiler(CheckedSystem& system, Diagnostics& diagnostics) : sys_(system), diag_(diagnostics) {
  if (!sys_.scopes) sys_.scopes = std::make_shared<detail::Scopes>();
}

std::int32_t Compiler::site(const SourceLocation& where, std::string what) {
  sys_.program.sites.push_back({where, std::move(what)});
  return static_cast<std::int32_t>(sys_.program.sites.size() - 1);
}

void Compiler::error(const SourceLocation& where, const std::string& message) {
  Diagnostic d{Severity::error, where, message};
  if (scopes().reported.insert(d.format()).second) diag_.add(std::move(d));
  throw CompileError{};
}

void Compiler::warning(const SourceLocation& where, const std::string& message) {
  Diagnostic d{Severity::warning, where, message};
  if (scopes().reported.insert(d.format()).second) diag_.add(std::move(d));
}

void Compiler::unanalysed(const std::string& construct, const SourceLocation& where) {
  for (const auto& u : sys_.unanalysed)
    if (u.construct == construct && u.where.line == where.line && u.where.column == where.column &&
        u.where.file == where.file && u.where.element == where.element)
      return;
  sys_.unanalysed.push_back({construct, where});
  warning(where,
          "unanalysed construct: " + construct + " (kept; verification and synthesis refuse this model)");
}

Expression Compiler::constant_expression(std::int64_t v, const SourceLocation& where) {
  Expression x;
  x.entry = pc();
  emit_constant(v);
  emit(Op::end);
  x.constant = v;
  x.where = where;
  x.text = std::to_string(v);
  return x;
}

namespace {
struct BlockGuard {
  Compiler& c;
  FrameBuilder* saved_frame;
  Mode saved_mode;
  bool saved_writes;
  FrameBuilder frame;
  BlockGuard(Compiler& compiler, const Mode& mode)
      : c(compiler),
        saved_frame(compiler.frame),
        saved_mode(compiler.mode),
        saved_writes(compiler.writes_state) {
    c.frame = &frame;
    c.mode = mode;
    c.writes_state = false;
  }
  ~BlockGuard() {
    c.frame = saved_frame;
    c.mode = saved_mode;
    c.writes_state = saved_writes;
  }
};
}  // namespace

Expression Compiler::compile_root(const Expr& e, Scope& scope, const Mode& m) {
  BlockGuard guard(*this, m);
  Expression x;
  std::int32_t entry = pc();
  try {
    Operand o = value(e, scope);
    x.constant = o.constant;
  } catch (const CompileError&) {
    truncate(entry);
    throw;
  }
  emit(Op::end);
  x.entry = entry;
  x.frame_size = static_cast<std::int32_t>(guard.frame.slots.size());
  x.where = e.where;
  x.text = expression_text(e, source_text);
  return x;
}

// A clock or channel reference compiled to its index: a constant when the
// reference is (the usual case), else the operand's code with the kind tag
// shifted off. `what` names the expected thing in the error message; with a
// `side_effect_message` the expression must not write the state.
Expression Compiler::compile_index_root(const Expr& e, Scope& scope, const Mode& m, Operand::Kind kind,
                                        Type::Kind type, const std::string& what,
                                        const char* side_effect_message) {
  BlockGuard guard(*this, m);
  std::int32_t entry = pc();
  Operand o;
  try {
    o = compile(e, scope);
    if (o.kind != kind || o.type->kind != type)
      error(e.where, "expected " + what + ", found '" + expression_text(e, source_text) + "'");
  } catch (const CompileError&) {
    truncate(entry);
    throw;
  }
  last_index_type = o.type;
  Expression x;
  if (pc() == o.start + 1 && sys_.program.code[o.start].op == Op::push) {
    std::int64_t v = sys_.program.code[o.start].a >> 3;
    truncate(o.start);
    emit(Op::push, static_cast<std::int32_t>(v));
    x.constant = v;
  } else {
    emit(Op::push, 3);
    emit(Op::shift_right);
  }
  emit(Op::end);
  x.entry = entry;
  x.frame_size = static_cast<std::int32_t>(guard.frame.slots.size());
  x.where = e.where;
  x.text = expression_text(e, source_text);
  if (side_effect_message != nullptr && writes_state) error(e.where, side_effect_message);
  return x;
}

Expression Compiler::compile_clock_root(const Expr& e, Scope& scope, const Mode& m) {
  return compile_index_root(e, scope, m, Operand::Kind::clock, Type::Kind::clock, "a clock", nullptr);
}

Expression Compiler::compile_channel_root(const Expr& e, Scope& scope, const Mode& m) {
  Expression x = compile_index_root(e, scope, m, Operand::Kind::channel, Type::Kind::channel,
                                    "a channel in the synchronisation",
                                    "the channel expression must be side-effect free");
  last_channel_type = last_index_type;
  return x;
}

// ---- operands ------------------------------------------------------------------

namespace {
// The static (space, index) of an operand whose code is a single address/push.
std::optional<std::pair<Space, std::int32_t>> static_address(const Program& p, const Operand& o) {
  if (static_cast<std::int32_t>(p.code.size()) != o.start + 1) return std::nullopt;
  const Instruction& i = p.code[o.start];
  if (i.op == Op::address) return std::make_pair(static_cast<Space>(i.a), i.b);
  if (i.op == Op::push && (o.kind == Operand::Kind::clock || o.kind == Operand::Kind::channel))
    return std::make_pair(Space::state, i.a >> 3);
  return std::nullopt;
}
}  // namespace

Operand Compiler::value(const Expr& e, Scope& scope) {
  Operand o = compile(e, scope);
  return load(std::move(o), e);
}

Operand Compiler::load(Operand o, const Expr& e) {
  switch (o.kind) {
    case Operand::Kind::value:
    case Operand::Kind::location_value:
      return o;
    case Operand::Kind::clock:
      error(e.where,
            "clock '" + expression_text(e, source_text) +
                "' cannot be used as an integer here (clocks may appear in clock constraints of guards, "
                "invariants and queries, and be reset in updates)");
    case Operand::Kind::channel:
      error(e.where, "channel '" + expression_text(e, source_text) + "' cannot be used as a value");
    case Operand::Kind::process:
      error(e.where, "process '" + expression_text(e, source_text) +
                         "' cannot be used as a value (expected P.location or P.variable)");
    case Operand::Kind::address:
      break;
  }
  if (!o.type->is_value())
    error(e.where, "'" + expression_text(e, source_text) + "' is an " + o.type->describe() +
                       ", expected an integer or boolean value");
  Operand r;
  r.kind = Operand::Kind::value;
  r.type = o.type;
  r.start = o.start;
  if (auto sa = static_address(sys_.program, o)) {
    truncate(o.start);
    switch (sa->first) {
      case Space::state:
        emit(Op::load_state, sa->second);
        break;
      case Space::frame:
        emit(Op::load_frame, sa->second);
        break;
      case Space::binding:
        emit(Op::load_binding, sa->second);
        break;
      case Space::constant: {
        std::int64_t v = sys_.program.constants.at(static_cast<std::size_t>(sa->second));
        emit(Op::push, static_cast<std::int32_t>(v));
        r.constant = v;
        break;
      }
    }
  } else {
    emit(Op::load_indirect);
  }
  return r;
}

Operand Compiler::lvalue(const Expr& e, Scope& scope) {
  Operand o = compile(e, scope);
  if (o.kind == Operand::Kind::clock) return o;
  if (o.kind == Operand::Kind::value && o.constant && e.kind == ExprKind::identifier)
    error(e.where, "cannot assign to '" + e.name + "': it is constant");
  if (o.kind != Operand::Kind::address)
    error(e.where, "expected a variable to assign, found '" + expression_text(e, source_text) + "'");
  if (!o.assignable)
    error(e.where, "cannot assign to '" + expression_text(e, source_text) + "': it is constant");
  return o;
}

Operand Compiler::compile(const Expr& e, Scope& scope) {
  switch (e.kind) {
    case ExprKind::integer: {
      Operand o;
      o.start = pc();
      if (e.value > INT32_MAX) error(e.where, "integer literal is out of the 32-bit range");
      emit(Op::push, static_cast<std::int32_t>(e.value));
      o.type = make_integer(default_int_lower, default_int_upper);
      o.constant = e.value;
      return o;
    }
    case ExprKind::boolean: {
      Operand o;
      o.start = pc();
      emit(Op::push, static_cast<std::int32_t>(e.value));
      o.type = make_boolean();
      o.constant = e.value;
      return o;
    }
    case ExprKind::real: {
      unanalysed("double literal " + e.name, e.where);
      Operand o;
      o.start = pc();
      emit(Op::push, 0);
      o.type = make_integer(default_int_lower, default_int_upper);
      return o;
    }
    case ExprKind::string:
      error(e.where,
            "string literals are only allowed as arguments of external functions, which are not supported");
    case ExprKind::identifier:
      return compile_identifier(e, scope);
    case ExprKind::unary:
      return compile_unary(e, scope);
    case ExprKind::binary:
      return compile_binary(e, scope);
    case ExprKind::ternary:
      return compile_ternary(e, scope);
    case ExprKind::assignment:
      return compile_assignment(e, scope);
    case ExprKind::increment:
      return compile_increment(e, scope);
    case ExprKind::call:
      return compile_call(e, scope);
    case ExprKind::index:
      return compile_index(e, scope);
    case ExprKind::member:
      return compile_member(e, scope);
    case ExprKind::quantifier:
      return compile_quantifier(e, scope);
    case ExprKind::prime:
      error(e.where, "a clock rate (x') is only allowed in an invariant, as 'x' == e'");
    case ExprKind::deadlock:
      error(e.where, "'deadlock' is only allowed in query predicates");
  }
  error(e.where, "unexpected expression");
}

Operand Compiler::compile_identifier(const Expr& e, Scope& scope) {
  const Symbol* sym = scope.find(e.name);
  if (!sym) error(e.where, "unknown identifier '" + e.name + "'");
  Operand o;
  o.start = pc();
  o.name = e.name;
  o.type = sym->type;
  switch (sym->kind) {
    case Symbol::Kind::constant:
      if (sym->type->is_value()) {
        emit_constant(sym->value);
        o.constant = sym->value;
      } else {
        emit(Op::address, static_cast<std::int32_t>(Space::constant), sym->index);
        o.kind = Operand::Kind::address;
        o.space = Space::constant;
      }
      return o;
    case Symbol::Kind::variable:
      o.kind = Operand::Kind::address;
      if (sym->frame_reference) {
        emit(Op::load_frame, sym->index);
      } else {
        emit(Op::address, static_cast<std::int32_t>(sym->space), sym->index);
        o.space = sym->space;
      }
      o.assignable = !sym->type->is_const && sym->space != Space::binding && sym->space != Space::constant;
      return o;
    case Symbol::Kind::clock:
      emit(Op::push, static_cast<std::int32_t>(encode_address(Space::state, sym->index)));
      o.kind = Operand::Kind::clock;
      o.assignable = true;
      return o;
    case Symbol::Kind::channel:
      emit(Op::push, static_cast<std::int32_t>(encode_address(Space::state, sym->index)));
      o.kind = Operand::Kind::channel;
      return o;
    case Symbol::Kind::process:
      if (!mode.query) error(e.where, "process '" + e.name + "' can only be referred to in queries");
      o.kind = Operand::Kind::process;
      o.process = sym->index;
      return o;
    case Symbol::Kind::group:
      if (!mode.query) error(e.where, "process '" + e.name + "' can only be referred to in queries");
      error(e.where, "'" + e.name + "' has parameters: expected " + e.name + "(...)");
    case Symbol::Kind::function:
      error(e.where, "function '" + e.name + "' must be called: expected '" + e.name + "(...)'");
    case Symbol::Kind::type:
      error(e.where, "'" + e.name + "' is a type, expected a value");
    case Symbol::Kind::template_:
      error(e.where, "template '" + e.name + "' is not instantiated in the system line");
    case Symbol::Kind::unanalysed: {
      unanalysed(sym->type->describe() + " variable '" + e.name + "'", e.where);
      emit(Op::push, 0);
      o.type = make_integer(default_int_lower, default_int_upper);
      return o;
    }
  }
  error(e.where, "unexpected symbol");
}

Operand Compiler::compile_unary(const Expr& e, Scope& scope) {
  Operand a = value(*e.operands[0], scope);
  Operand o;
  o.start = a.start;
  o.type =
      e.op == Operator::logical_not ? make_boolean() : make_integer(default_int_lower, default_int_upper);
  std::optional<std::int64_t> c;
  if (a.constant) {
    if (e.op == Operator::negate) {
      if (*a.constant == INT64_MIN)
        error(e.where, "integer overflow: -(" + std::to_string(*a.constant) +
                           ") is outside the 64-bit range in the constant expression '" +
                           expression_excerpt(e, source_text) + "'");
      c = -*a.constant;
    }
    if (e.op == Operator::unary_plus) c = *a.constant;
    if (e.op == Operator::logical_not) c = *a.constant == 0;
    if (e.op == Operator::bit_not) c = ~*a.constant;
  }
  if (c) {
    truncate(o.start);
    emit_constant(*c);
    o.constant = c;
    return o;
  }
  if (e.op == Operator::negate) emit(Op::neg, 0, 0, 0, operation_site(e));
  if (e.op == Operator::logical_not) emit(Op::logical_not);
  if (e.op == Operator::bit_not) emit(Op::bit_not);
  if (e.op == Operator::unary_plus) o.type = a.type;
  return o;
}

// A chain of left-associative operators (`1 + 1 + ... + 1`, `a && b && ...`)
// is a left-deep tree: it is compiled along its left spine in a loop, so that
// its length is not bounded by the stack (the parser bounds all other nesting).
Operand Compiler::compile_binary(const Expr& e, Scope& scope) {
  std::vector<const Expr*> spine;
  const Expr* leftmost = &e;
  while (leftmost->kind == ExprKind::binary) {
    spine.push_back(leftmost);
    leftmost = leftmost->operands[0].get();
  }
  Operand a = spine.back()->op == Operator::comma ? compile(*leftmost, scope) : value(*leftmost, scope);
  for (auto it = spine.rbegin(); it != spine.rend(); ++it) a = compile_binary_step(**it, std::move(a), scope);
  return a;
}

// `e` = `left op right` with `left` already compiled to `a`.
Operand Compiler::compile_binary_step(const Expr& e, Operand a, Scope& scope) {
  const Operator op = e.op;
  if (op == Operator::comma) {
    if (a.kind == Operand::Kind::value || a.kind == Operand::Kind::address) emit(Op::pop);
    Operand b = value(*e.operands[1], scope);
    b.start = a.start;
    b.constant.reset();
    return b;
  }
  std::string why;
  if (op == Operator::logical_and || op == Operator::logical_or || op == Operator::imply) {
    std::int32_t jump_at = pc();
    emit(op == Operator::logical_or ? Op::jump_if_not_zero : Op::jump_if_zero);
    Operand b = value(*e.operands[1], scope);
    Operand o;
    o.start = a.start;
    o.type = make_boolean();
    if (a.constant && b.constant) {
      o.constant = fold(op, *a.constant, *b.constant, why);
      truncate(o.start);
      emit_constant(*o.constant);
      return o;
    }
    emit(Op::to_bool);
    std::int32_t skip = pc();
    emit(Op::jump);
    sys_.program.code[jump_at].a = pc();
    emit(Op::push, op == Operator::logical_and ? 0 : 1);
    sys_.program.code[skip].a = pc();
    return o;
  }
  Operand b = value(*e.operands[1], scope);
  Operand o;
  o.start = a.start;
  o.type = is_comparison(op) ? make_boolean() : make_integer(default_int_lower, default_int_upper);
  if (a.constant && b.constant) {
    auto c = fold(op, *a.constant, *b.constant, why);
    if (!c) error(e.where, why + " in the constant expression '" + expression_excerpt(e, source_text) + "'");
    truncate(o.start);
    emit_constant(*c);
    o.constant = c;
    return o;
  }
  Op code = arithmetic_op(op);
  emit(code, 0, 0, 0, can_fail(code) ? operation_site(e) : -1);
  return o;
}

Operand Compiler::compile_ternary(const Expr& e, Scope& scope) {
  Operand c = value(*e.operands[0], scope);
  if (c.constant) {
    truncate(c.start);
    Operand r = value(*e.operands[*c.constant ? 1 : 2], scope);
    r.start = c.start;
    return r;
  }
  std::int32_t to_else = pc();
  emit(Op::jump_if_zero);
  Operand a = value(*e.operands[1], scope);
  std::int32_t to_end = pc();
  emit(Op::jump);
  sys_.program.code[to_else].a = pc();
  Operand b = value(*e.operands[2], scope);
  sys_.program.code[to_end].a = pc();
  Operand o;
  o.start = c.start;
  o.type = a.type->kind == Type::Kind::boolean && b.type->kind == Type::Kind::boolean
               ? make_boolean()
               : make_integer(default_int_lower, default_int_upper);
  return o;
}

void Compiler::store(const Operand& target, const Expr& e) {
  if (target.space != Space::frame) writes_state = true;
  std::int32_t s = site(e.where, "assignment to '" + expression_text(e, source_text) + "'");
  emit(Op::store_indirect, 0, 0, 0, s);
}

Operand Compiler::compile_assignment(const Expr& e, Scope& scope) {
  const Expr& lhs = *e.operands[0];
  if (!mode.side_effects)
    error(e.where, "a " + mode.context + " must be side-effect free: assignment to '" +
                       expression_text(lhs, source_text) + "'");
  Operand t = lvalue(lhs, scope);
  if (t.kind == Operand::Kind::clock)
    error(e.where, "clock '" + expression_text(lhs, source_text) +
                       "' can only be assigned at the top level of an update (e.g. 'x = 0')");
  if (t.space != Space::frame) writes_state = true;
  std::int32_t s = site(e.where, "assignment to '" + expression_text(lhs, source_text) + "'");
  auto sa = static_address(sys_.program, t);
  if (!t.type->is_value()) {
    if (e.op != Operator::assign) error(e.where, "compound assignment to an array or struct");
    Operand src = compile(*e.operands[1], scope);
    if (src.kind != Operand::Kind::address || !same_shape(*src.type, *t.type))
      error(e.operands[1]->where, "expected a value of type " + t.type->describe() + " to assign");
    emit(Op::copy, t.type->slots, 0, 0, s);
    emit(Op::push, 0);
    Operand o;
    o.start = t.start;
    o.type = make_integer(0, 0);
    return o;
  }
  if (sa && (sa->first == Space::state || sa->first == Space::frame)) {
    truncate(t.start);
    Op load_op = sa->first == Space::state ? Op::load_state : Op::load_frame;
    Op store_op = sa->first == Space::state ? Op::store_state : Op::store_frame;
    if (e.op != Operator::assign) emit(load_op, sa->second);
    value(*e.operands[1], scope);
    if (e.op != Operator::assign) emit_compound_operation(e);
    emit(store_op, sa->second, 0, 0, s);
  } else {
    if (e.op != Operator::assign) {
      emit(Op::dup);
      emit(Op::load_indirect);
    }
    value(*e.operands[1], scope);
    if (e.op != Operator::assign) emit_compound_operation(e);
    emit(Op::store_indirect, 0, 0, 0, s);
  }
  Operand o;
  o.start = t.start;
  o.type = t.type;
  return o;
}

// The operation of a compound assignment `x op= v` (old value and v on the stack).
void Compiler::emit_compound_operation(const Expr& e) {
  Op code = arithmetic_op(compound_operation(e.op));
  emit(code, 0, 0, 0, can_fail(code) ? operation_site(e) : -1);
}

Operand Compiler::compile_increment(const Expr& e, Scope& scope) {
  const Expr& target = *e.operands[0];
  if (!mode.side_effects)
    error(e.where, "a " + mode.context + " must be side-effect free: '" + std::string(spelling(e.op)) +
                       "' on '" + expression_text(target, source_text) + "'");
  Operand t = lvalue(target, scope);
  if (t.kind == Operand::Kind::clock || !t.type->is_value())
    error(e.where, "'" + std::string(spelling(e.op)) + "' needs an integer variable");
  if (t.space != Space::frame) writes_state = true;
  std::int32_t s = site(
      e.where, "'" + std::string(spelling(e.op)) + "' on '" + expression_text(target, source_text) + "'");
  emit(Op::add_indirect, e.op == Operator::increment ? 1 : -1, e.postfix ? 1 : 0, 0, s);
  Operand o;
  o.start = t.start;
  o.type = t.type;
  return o;
}

Operand Compiler::compile_index(const Expr& e, Scope& scope) {
  Operand base = compile(*e.operands[0], scope);
  if ((base.kind != Operand::Kind::address && base.kind != Operand::Kind::clock &&
       base.kind != Operand::Kind::channel) ||
      base.type->kind != Type::Kind::array)
    error(e.where, "'" + expression_text(*e.operands[0], source_text) + "' is not an array");
  const Type& array = *base.type;
  auto sa = static_address(sys_.program, base);
  Operand index = value(*e.operands[1], scope);
  Operand o = base;
  o.type = array.element;
  if (array.is_const && !o.type->is_const) o.type = with_qualifiers(o.type, true, false);
  std::int32_t stride = array.element->slots;
  if (index.constant && sa) {
    std::int64_t i = *index.constant;
    if (i < array.index_lower || i >= array.index_lower + array.size)
      error(e.operands[1]->where, "index " + std::to_string(i) + " is out of range [" +
                                      std::to_string(array.index_lower) + "," +
                                      std::to_string(array.index_lower + array.size - 1) + "] of '" +
                                      expression_text(*e.operands[0], source_text) + "'");
    truncate(base.start);
    std::int32_t at = sa->second + static_cast<std::int32_t>(i - array.index_lower) * stride;
    if (base.kind == Operand::Kind::address)
      emit(Op::address, static_cast<std::int32_t>(sa->first), at);
    else
      emit(Op::push, static_cast<std::int32_t>(encode_address(Space::state, at)));
    return o;
  }
  std::int32_t s =
      site(e.operands[1]->where, "index of '" + expression_text(*e.operands[0], source_text) + "'");
  emit(Op::index, array.index_lower, array.size, stride, s);
  return o;
}

Operand Compiler::compile_member(const Expr& e, Scope& scope) {
  Operand base = compile(*e.operands[0], scope);
  if (base.kind == Operand::Kind::process) return compile_process_member(base, e);
  if (base.kind != Operand::Kind::address || base.type->kind != Type::Kind::record)
    error(e.where, "'" + expression_text(*e.operands[0], source_text) + "' is not a struct or a process");
  for (const Field& f : base.type->fields) {
    if (f.name != e.name) continue;
    Operand o = base;
    o.type = base.type->is_const ? with_qualifiers(f.type, true, false) : f.type;
    if (auto sa = static_address(sys_.program, base)) {
      truncate(base.start);
      emit(Op::address, static_cast<std::int32_t>(sa->first), sa->second + f.offset);
    } else if (f.offset != 0) {
      emit(Op::offset, f.offset);
    }
    return o;
  }
  error(e.where, "struct has no field '" + e.name + "'");
}

Operand Compiler::compile_process_member(const Operand& process, const Expr& e) {
  const auto& scopes_ = scopes();
  std::vector<std::int32_t> members;  // processes the reference may denote
  if (process.process) {
    members.push_back(*process.process);
  } else {
    members = process.group->processes;
  }
  const Process& first = sys_.processes.at(static_cast<std::size_t>(members.front()));
  const Template& tmpl = sys_.network->templates.at(static_cast<std::size_t>(first.template_index));
  std::int32_t location = -1;
  for (std::size_t i = 0; i < tmpl.locations.size(); ++i)
    if (tmpl.locations[i].internal_name == e.name && tmpl.locations[i].name)
      location = static_cast<std::int32_t>(i);
  Operand o;
  o.start = process.start;
  if (location >= 0) {
    o.kind = Operand::Kind::location_value;
    o.type = make_boolean();
    if (process.process) {
      emit(Op::load_location, *process.process);
    } else {
      auto table_at = static_cast<std::int32_t>(sys_.program.tables.size());
      for (auto p : members) sys_.program.tables.push_back(p);
      emit(Op::table, table_at, static_cast<std::int32_t>(members.size()), 0,
           site(e.where, "process index of '" + expression_text(*e.operands[0], source_text) + "'"));
      emit(Op::load_location_indirect, 0, 0, 0, site(e.where, "location vector"));
    }
    emit(Op::push, location);
    emit(Op::equal);
    return o;
  }
  // A variable, constant or clock of the process.
  std::vector<const Symbol*> symbols;
  for (auto p : members) {
    const Symbol* s = scopes_.process_scopes.at(static_cast<std::size_t>(p))->find_local(e.name);
    if (!s)
      error(e.where, "process '" + sys_.processes[static_cast<std::size_t>(p)].name +
                         "' has no location, variable or clock named '" + e.name + "'");
    symbols.push_back(s);
  }
  const Symbol& s0 = *symbols.front();
  o.type = s0.type;
  if (process.process) {
    Expr id;
    id.kind = ExprKind::identifier;
    id.name = e.name;
    id.where = e.where;
    Operand r = compile_identifier(id, *scopes_.process_scopes[static_cast<std::size_t>(members.front())]);
    r.start = o.start;
    return r;
  }
  auto table_at = static_cast<std::int32_t>(sys_.program.tables.size());
  for (const Symbol* s : symbols) {
    if (s->kind == Symbol::Kind::constant && s->type->is_value()) {
      sys_.program.tables.push_back(static_cast<std::int32_t>(s->value));
    } else if (s->kind == Symbol::Kind::variable && !s->frame_reference && s->space == Space::state) {
      sys_.program.tables.push_back(static_cast<std::int32_t>(encode_address(Space::state, s->index)));
    } else if (s->kind == Symbol::Kind::clock) {
      sys_.program.tables.push_back(static_cast<std::int32_t>(encode_address(Space::state, s->index)));
    } else {
      error(e.where, "'" + e.name + "' cannot be referred to through a process index");
    }
  }
  emit(Op::table, table_at, static_cast<std::int32_t>(symbols.size()), 0,
       site(e.where, "process index of '" + expression_text(*e.operands[0], source_text) + "'"));
  if (s0.kind == Symbol::Kind::constant) {
    o.kind = Operand::Kind::value;
  } else if (s0.kind == Symbol::Kind::clock) {
    o.kind = Operand::Kind::clock;
  } else {
    o.kind = Operand::Kind::address;
    o.space = Space::state;
    o.assignable = false;  // queries do not assign
  }
  return o;
}

Operand Compiler::compile_call(const Expr& e, Scope& scope) {
  const Expr& callee = *e.operands[0];
  if (callee.kind != ExprKind::identifier) error(e.where, "expected a function or process name before '('");
  const Symbol* sym = scope.find(callee.name);
  if (!sym) error(callee.where, "unknown function or process '" + callee.name + "'");
  std::size_t argc = e.operands.size() - 1;
  if (sym->kind == Symbol::Kind::group) {
    if (!mode.query) error(e.where, "process '" + callee.name + "(...)' can only be referred to in queries");
    if (argc != sym->parameter_ranges.size())
      error(e.where, "'" + callee.name + "' takes " + std::to_string(sym->parameter_ranges.size()) +
                         " argument(s), found " + std::to_string(argc));
    Operand o;
    o.kind = Operand::Kind::process;
    o.group = sym;
    o.start = pc();
    std::int64_t flat = 0;
    bool all_constant = true;
    std::int32_t stride = 1;
    std::vector<std::int32_t> strides(argc);
    for (std::size_t j = argc; j-- > 0;) {
      strides[j] = stride;
      stride *= sym->parameter_ranges[j].second - sym->parameter_ranges[j].first + 1;
    }
    for (std::size_t j = 0; j < argc; ++j) {
      const auto [lo, hi] = sym->parameter_ranges[j];
      Operand a = value(*e.operands[j + 1], scope);
      if (a.constant) {
        if (*a.constant < lo || *a.constant > hi)
          error(e.operands[j + 1]->where, "argument " + std::to_string(*a.constant) + " is out of range [" +
                                              std::to_string(lo) + "," + std::to_string(hi) + "] of '" +
                                              callee.name + "'");
        flat += (*a.constant - lo) * strides[j];
      } else {
        all_constant = false;
      }
    }
    if (all_constant) {
      truncate(o.start);
      o.process = sym->processes.at(static_cast<std::size_t>(flat));
      return o;
    }
    // Recompute with run-time checks: k = sum (a_j - lo_j) * stride_j.
    truncate(o.start);
    emit(Op::push, 0);
    for (std::size_t j = 0; j < argc; ++j) {
      const auto [lo, hi] = sym->parameter_ranges[j];
      value(*e.operands[j + 1], scope);
      emit(Op::check_range, lo, hi, 0, site(e.operands[j + 1]->where, "argument of '" + callee.name + "'"));
      emit(Op::push, lo);
      emit(Op::sub);
      emit(Op::push, strides[j]);
      emit(Op::mul);
      emit(Op::add);
    }
    return o;
  }
  if (sym->kind != Symbol::Kind::function) error(callee.where, "'" + callee.name + "' is not a function");
  const auto& sig = scopes().signatures.at(static_cast<std::size_t>(sym->function));
  if (argc != sig.parameters.size())
    error(e.where, "function '" + callee.name + "' takes " + std::to_string(sig.parameters.size()) +
                       " argument(s), found " + std::to_string(argc));
  Operand o;
  o.start = pc();
  for (std::size_t j = 0; j < argc; ++j) {
    const auto& p = sig.parameters[j];
    const Expr& arg = *e.operands[j + 1];
    if (p.by_reference) {
      Operand a = compile(arg, scope);
      if (a.kind != Operand::Kind::address)
        error(arg.where, "argument " + std::to_string(j + 1) + " of '" + callee.name +
                             "' must be a variable (reference parameter)");
      if (!p.type->is_const && !a.assignable)
        error(arg.where, "argument " + std::to_string(j + 1) + " of '" + callee.name +
                             "' is constant but the parameter is a non-const reference");
      if (!same_shape(*a.type, *p.type))
        error(arg.where, "argument " + std::to_string(j + 1) + " of '" + callee.name + "' has type " +
                             a.type->describe() + ", expected " + p.type->describe());
      if (auto sa = static_address(sys_.program, a); sa && sa->first == Space::frame) {
        // relative frame addresses become absolute through Op::address at run time (already emitted)
      }
    } else if (p.type->is_value()) {
      value(arg, scope);
    } else {
      Operand a = compile(arg, scope);
      if (a.kind != Operand::Kind::address || !same_shape(*a.type, *p.type))
        error(arg.where, "argument " + std::to_string(j + 1) + " of '" + callee.name + "' must be of type " +
                             p.type->describe());
    }
  }
  if (sig.writes_state) {
    writes_state = true;
    if (!mode.side_effects)
      error(e.where, "a " + mode.context + " must be side-effect free, but function '" + callee.name +
                         "' assigns variables");
  }
  emit(Op::call, sym->function, 0, 0, site(e.where, "call of '" + callee.name + "'"));
  o.type = sig.result;
  if (sig.result->kind == Type::Kind::void_) o.type = make_integer(0, 0);
  return o;
}

Operand Compiler::compile_quantifier(const Expr& e, Scope& scope) {
  if (!frame) error(e.where, "quantifier outside an expression");
  TypePtr range = resolve_type(*e.bound_type, scope);
  if (!range->is_value())
    error(e.where, "the range of '" + std::string(spelling(e.op)) + "' must be a bounded integer type");
  Scope& inner = *scopes().make(&scope);
  std::int32_t slot = frame->allocate(1, FrameSlotRange{});
  Symbol s;
  s.kind = Symbol::Kind::variable;
  s.name = e.name;
  s.type = with_qualifiers(range, true, false);
  s.space = Space::frame;
  s.index = slot;
  s.where = e.where;
  inner.symbols[e.name] = s;
  Operand o;
  o.start = pc();
  o.type = e.op == Operator::sum ? make_integer(default_int_lower, default_int_upper) : make_boolean();
  // slot = lower; acc (sum) = 0
  if (e.op == Operator::sum) emit(Op::push, 0);
  emit(Op::push, range->lower);
  emit(Op::store_frame, slot);
  emit(Op::pop);
  std::int32_t loop = pc();
  emit(Op::load_frame, slot);
  emit(Op::push, range->upper);
  emit(Op::greater);
  std::int32_t exit_jump = pc();
  emit(Op::jump_if_not_zero);
  value(*e.operands[0], inner);
  std::int32_t early = -1;
  if (e.op == Operator::sum) {
    emit(Op::add, 0, 0, 0, operation_site(e));
  } else {
    early = pc();
    emit(e.op == Operator::forall ? Op::jump_if_zero : Op::jump_if_not_zero);
  }
  emit(Op::load_frame, slot);
  emit(Op::push, 1);
  emit(Op::add);
  emit(Op::store_frame, slot);
  emit(Op::pop);
  emit(Op::jump, loop, 0, 0, operation_site(e));
  sys_.program.code[exit_jump].a = pc();
  if (e.op != Operator::sum) {
    emit(Op::push, e.op == Operator::forall ? 1 : 0);
    std::int32_t done = pc();
    emit(Op::jump);
    sys_.program.code[early].a = pc();
    emit(Op::push, e.op == Operator::forall ? 0 : 1);
    sys_.program.code[done].a = pc();
  }
  return o;
}

bool Compiler::mentions_deadlock(const Expr& e) {
  const Expr* n = &e;
  // Along the left spine of operator chains in a loop (see compile_binary).
  for (; n->kind == ExprKind::binary; n = n->operands[0].get())
    if (mentions_deadlock(*n->operands[1])) return true;
  if (n->kind == ExprKind::deadlock) return true;
  for (const auto& o : n->operands)
    if (o && mentions_deadlock(*o)) return true;
  return false;
}

bool Compiler::mentions_clock(const Expr& e, Scope& scope, const std::set<std::string>& bound) {
  switch (e.kind) {
    case ExprKind::identifier: {
      if (bound.count(e.name)) return false;
      const Symbol* s = scope.find(e.name);
      return s && (s->kind == Symbol::Kind::clock);
    }
    case ExprKind::binary: {
      const Expr* n = &e;
      for (; n->kind == ExprKind::binary; n = n->operands[0].get())
        if (mentions_clock(*n->operands[1], scope, bound)) return true;
      return mentions_clock(*n, scope, bound);
    }
    case ExprKind::quantifier: {
      auto inner = bound;
      inner.insert(e.name);
      return mentions_clock(*e.operands[0], scope, inner);
    }
    case ExprKind::index:
      return mentions_clock(*e.operands[0], scope, bound);
    case ExprKind::prime:
      return true;
    case ExprKind::member: {
      // P.x / P(i).x: a clock of a process?
      const Expr& base = *e.operands[0];
      const Expr* name = &base;
      if (base.kind == ExprKind::call) name = base.operands[0].get();
      if (name->kind != ExprKind::identifier) return false;
      const Symbol* s = scope.find(name->name);
      if (!s) return false;
      std::int32_t p = -1;
      if (s->kind == Symbol::Kind::process) p = s->index;
      if (s->kind == Symbol::Kind::group && !s->processes.empty()) p = s->processes.front();
      if (p < 0) return false;
      const Symbol* m = scopes().process_scopes.at(static_cast<std::size_t>(p))->find_local(e.name);
      return m && m->kind == Symbol::Kind::clock;
    }
    case ExprKind::call: {
      for (std::size_t i = 1; i < e.operands.size(); ++i)
        if (mentions_clock(*e.operands[i], scope, bound)) return true;
      return false;
    }
    default:
      for (const auto& o : e.operands)
        if (o && mentions_clock(*o, scope, bound)) return true;
      return false;
  }
}

}  // namespace gotiga::models::language
