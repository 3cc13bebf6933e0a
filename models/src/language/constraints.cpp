// Guards, invariants and query predicates → Constraint (NNF formula with
// discrete leaves and clock-constraint leaves).
#include <functional>

#include "language/compiler.hpp"

namespace gotiga::models::language {

namespace {

struct Builder {
  Compiler& c;
  Constraint& out;
  const Mode& mode;

  std::int32_t add(ConstraintNode n) {
    out.nodes.push_back(std::move(n));
    return static_cast<std::int32_t>(out.nodes.size() - 1);
  }
  bool clocky(const Expr& e, Scope& scope) { return c.mentions_clock(e, scope) || c.mentions_deadlock(e); }

  // One discrete expression for a group of clock-free operands (a conjunction
  // or a disjunction, each operand possibly negated).
  std::int32_t discrete_group(const std::vector<std::pair<const Expr*, bool>>& items, bool conjunction,
                              Scope& scope) {
    FrameBuilder fb;
    FrameBuilder* saved_frame = c.frame;
    Mode saved_mode = c.mode;
    bool saved_writes = c.writes_state;
    c.frame = &fb;
    c.mode = mode;
    c.writes_state = false;
    struct Restore {
      Compiler& c;
      FrameBuilder* f;
      Mode m;
      bool w;
      ~Restore() {
        c.frame = f;
        c.mode = m;
        c.writes_state = w;
      }
    } restore{c, saved_frame, saved_mode, saved_writes};
    Expression x;
    x.entry = c.pc();
    std::vector<std::int32_t> exits;
    bool all_constant = true;
    bool constant_result = conjunction;
    try {
      for (const auto& [e, negated] : items) {
        Operand o = c.value(*e, scope);
        if (negated) c.emit(Op::logical_not);
        if (o.constant) {
          bool v = (*o.constant != 0) != negated;
          c.truncate(o.start);
          if (conjunction && !v) constant_result = false;
          if (!conjunction && v) constant_result = true;
          continue;
        }
        all_constant = false;
        exits.push_back(c.pc());
        c.emit(conjunction ? Op::jump_if_zero : Op::jump_if_not_zero);
      }
    } catch (const CompileError&) {
      c.truncate(x.entry);
      throw;
    }
    ConstraintNode n;
    if (all_constant || (conjunction && !constant_result) || (!conjunction && constant_result)) {
      c.truncate(x.entry);
      n.kind = constant_result ? ConstraintNode::Kind::constant_true : ConstraintNode::Kind::constant_false;
      return add(n);
    }
    c.emit(Op::push, conjunction ? 1 : 0);
    std::int32_t done = c.pc();
    c.emit(Op::jump);
    for (auto at : exits) c.system().program.code[static_cast<std::size_t>(at)].a = c.pc();
    c.emit(Op::push, conjunction ? 0 : 1);
    c.system().program.code[static_cast<std::size_t>(done)].a = c.pc();
    c.emit(Op::end);
    x.frame_size = static_cast<std::int32_t>(fb.slots.size());
    x.where = items.front().first->where;
    for (const auto& [e, negated] : items) {
      if (!x.text.empty()) x.text += conjunction ? " && " : " || ";
      x.text += (negated ? "!(" : "") + expression_text(*e, c.source_text) + (negated ? ")" : "");
    }
    n.kind = ConstraintNode::Kind::discrete;
    n.discrete = std::move(x);
    return add(n);
  }

  // Flattens a chain of && (or ||) under the given polarity, in source order.
  // Iterative: a chain is a left-deep tree as long as the chain.
  void flatten(const Expr& root, bool root_negated, bool conjunction,
               std::vector<std::pair<const Expr*, bool>>& items) {
    std::vector<std::pair<const Expr*, bool>> work{{&root, root_negated}};
    while (!work.empty()) {
      auto [e, negated] = work.back();
      work.pop_back();
      if (e->kind == ExprKind::unary && e->op == Operator::logical_not) {
        work.emplace_back(e->operands[0].get(), !negated);
        continue;
      }
      if (e->kind == ExprKind::binary) {
        bool is_and = e->op == Operator::logical_and;
        bool is_or = e->op == Operator::logical_or;
        bool is_imply = e->op == Operator::imply;
        // Under negation && behaves as || and vice versa.
        if ((conjunction && ((is_and && !negated) || ((is_or || is_imply) && negated))) ||
            (!conjunction && ((is_or && !negated) || (is_and && negated) || (is_imply && !negated)))) {
          bool left_negated = is_imply ? !negated : negated;
          work.emplace_back(e->operands[1].get(), negated);
          work.emplace_back(e->operands[0].get(), left_negated);
          continue;
        }
      }
      items.emplace_back(e, negated);
    }
  }

  std::int32_t node(const Expr& e, bool negated, Scope& scope) {
    if (!clocky(e, scope)) return discrete_group({{&e, negated}}, true, scope);
    if (e.kind == ExprKind::deadlock) {
      ConstraintNode n;
      n.kind = negated ? ConstraintNode::Kind::not_deadlock : ConstraintNode::Kind::deadlock;
      out.has_deadlock = true;
      return add(n);
    }
    if (e.kind == ExprKind::unary && e.op == Operator::logical_not)
      return node(*e.operands[0], !negated, scope);
    if (e.kind == ExprKind::binary &&
        (e.op == Operator::logical_and || e.op == Operator::logical_or || e.op == Operator::imply)) {
      bool conjunction = (e.op == Operator::logical_and) != negated;
      if (e.op == Operator::imply) conjunction = negated;
      std::vector<std::pair<const Expr*, bool>> items;
      flatten(e, negated, conjunction, items);
      std::vector<std::pair<const Expr*, bool>> plain;
      ConstraintNode n;
      n.kind = conjunction ? ConstraintNode::Kind::conjunction : ConstraintNode::Kind::disjunction;
      for (const auto& it : items)
        if (!clocky(*it.first, scope)) plain.push_back(it);
      if (!plain.empty()) {
        std::int32_t d = discrete_group(plain, conjunction, scope);
        const auto kind = out.nodes[static_cast<std::size_t>(d)].kind;
        if (kind ==
            (conjunction ? ConstraintNode::Kind::constant_false : ConstraintNode::Kind::constant_true))
          return d;
        if (kind == ConstraintNode::Kind::discrete) n.children.push_back(d);
      }
      for (const auto& it : items) {
        if (!clocky(*it.first, scope)) continue;
        std::int32_t child = node(*it.first, it.second, scope);
        const auto kind = out.nodes[static_cast<std::size_t>(child)].kind;
        // Neutral operands (e.g. an unanalysed rate term) drop out; absorbing ones decide.
        if (kind ==
            (conjunction ? ConstraintNode::Kind::constant_true : ConstraintNode::Kind::constant_false))
          continue;
        if (kind ==
            (conjunction ? ConstraintNode::Kind::constant_false : ConstraintNode::Kind::constant_true))
          return child;
        n.children.push_back(child);
      }
      if (n.children.empty()) {
        ConstraintNode neutral;
        neutral.kind =
            conjunction ? ConstraintNode::Kind::constant_true : ConstraintNode::Kind::constant_false;
        return add(neutral);
      }
      if (n.children.size() == 1) return n.children.front();
      return add(std::move(n));
    }
    if (e.kind == ExprKind::quantifier && e.op != Operator::sum) {
      TypePtr range = c.resolve_type(*e.bound_type, scope);
      if (!range->is_value())
        c.error(e.where, "the range of '" + std::string(spelling(e.op)) + "' must be a bounded integer type");
      constexpr std::int64_t max_unrolled = 100'000;
      if (static_cast<std::int64_t>(range->upper) - range->lower >= max_unrolled)
        c.error(e.where, "'" + std::string(spelling(e.op)) +
                             "' over clock constraints is unrolled once per value; its range " +
                             range->describe() + " has more than " + std::to_string(max_unrolled) +
                             " values");
      bool conjunction = (e.op == Operator::forall) != negated;
      ConstraintNode n;
      n.kind = conjunction ? ConstraintNode::Kind::conjunction : ConstraintNode::Kind::disjunction;
      for (std::int64_t v = range->lower; v <= range->upper; ++v) {
        Scope& inner = *c.scopes().make(&scope);
        Symbol s;
        s.kind = Symbol::Kind::constant;
        s.name = e.name;
        s.type = with_qualifiers(range, true, false);
        s.value = v;
        s.where = e.where;
        inner.symbols[e.name] = s;
        n.children.push_back(node(*e.operands[0], negated, inner));
      }
      return add(std::move(n));
    }
    if (e.kind == ExprKind::binary && is_comparison(e.op)) return comparison(e, negated, scope);
    c.error(e.where,
            "clock constraints must have the form x ~ e or x - y ~ e, combined with &&, || or !; found '" +
                expression_text(e, c.source_text) + "'");
  }

  struct Term {
    const Expr* e;
    int sign;
  };
  // Splits a clock comparison's side into clock terms and discrete terms (a
  // clock-free subtree stays one term). A `+`/`-` chain is walked along its
  // left spine in a loop, testing each operand for clocks once (linear time).
  void linear(const Expr& e, int sign, std::vector<Term>& clocks, std::vector<Term>& discrete, Scope& scope) {
    auto additive = [](const Expr& x) {
      return x.kind == ExprKind::binary && (x.op == Operator::add || x.op == Operator::subtract);
    };
    if (additive(e)) {
      std::vector<const Expr*> spine;  // spine[k + 1] is the left operand of spine[k]
      const Expr* leftmost = &e;
      while (additive(*leftmost)) {
        spine.push_back(leftmost);
        leftmost = leftmost->operands[0].get();
      }
      // clocked[k]: the subtree rooted at spine[k] (k == size: leftmost) mentions a clock.
      std::vector<bool> clocked(spine.size() + 1);
      clocked[spine.size()] = c.mentions_clock(*leftmost, scope);
      for (std::size_t k = spine.size(); k-- > 0;)
        clocked[k] = clocked[k + 1] || c.mentions_clock(*spine[k]->operands[1], scope);
      if (!clocked[0]) {
        discrete.push_back({&e, sign});
        return;
      }
      // As the recursion on the left operand would: down to the first clock-free subtree.
      const std::size_t n = spine.size();
      std::size_t free = 0;
      while (free <= n && clocked[free]) ++free;
      if (free > n)
        linear(*leftmost, sign, clocks, discrete, scope);
      else
        discrete.push_back({free == n ? leftmost : spine[free], sign});
      for (std::size_t k = std::min(free, n); k-- > 0;)
        linear(*spine[k]->operands[1], spine[k]->op == Operator::add ? sign : -sign, clocks, discrete, scope);
      return;
    }
    if (!c.mentions_clock(e, scope)) {
      discrete.push_back({&e, sign});
      return;
    }
    if (e.kind == ExprKind::unary && (e.op == Operator::negate || e.op == Operator::unary_plus)) {
      linear(*e.operands[0], e.op == Operator::negate ? -sign : sign, clocks, discrete, scope);
      return;
    }
    if (e.kind == ExprKind::identifier || e.kind == ExprKind::index || e.kind == ExprKind::member) {
      clocks.push_back({&e, sign});
      return;
    }
    c.error(e.where,
            "clocks may only be added or subtracted in a clock constraint (x ~ e, x - y ~ e); found '" +
                expression_text(e, c.source_text) + "'");
  }

  // The bound of the clock comparison `comparison`: the sum of its discrete terms.
  Expression bound(const std::vector<Term>& terms, int flip, const Expr& comparison, Scope& scope) {
    FrameBuilder fb;
    FrameBuilder* saved_frame = c.frame;
    Mode saved_mode = c.mode;
    c.frame = &fb;
    c.mode = mode;
    struct Restore {
      Compiler& c;
      FrameBuilder* f;
      Mode m;
      ~Restore() {
        c.frame = f;
        c.mode = m;
      }
    } restore{c, saved_frame, saved_mode};
    Expression x;
    x.entry = c.pc();
    std::int64_t folded = 0;
    bool constant = true;
    std::int32_t site = -1;
    c.emit(Op::push, 0);
    for (const Term& t : terms) {
      Operand o = c.value(*t.e, scope);
      int s = t.sign * flip;
      if (o.constant) {
        std::int64_t term = 0;
        if (__builtin_mul_overflow(*o.constant, s, &term) || __builtin_add_overflow(folded, term, &folded))
          c.error(comparison.where, "integer overflow in the constant part of the bound of '" +
                                        expression_excerpt(comparison, c.source_text) + "'");
        c.truncate(o.start);
        continue;
      }
      constant = false;
      if (site < 0) site = c.operation_site(comparison);
      c.emit(s > 0 ? Op::add : Op::sub, 0, 0, 0, site);
      if (!x.text.empty() || s < 0) x.text += s > 0 ? " + " : " - ";
      x.text += expression_text(*t.e, c.source_text);
    }
    if (constant) {
      c.truncate(x.entry);
      return c.constant_expression(folded, comparison.where);
    }
    if (folded != 0) {
      c.emit_constant(folded);
      if (site < 0) site = c.operation_site(comparison);
      c.emit(Op::add, 0, 0, 0, site);
      x.text += (folded > 0 ? " + " : " - ") + (folded == INT64_MIN
                                                    ? std::to_string(folded).substr(1)
                                                    : std::to_string(folded > 0 ? folded : -folded));
    }
    c.emit(Op::end);
    x.frame_size = static_cast<std::int32_t>(fb.slots.size());
    x.where = comparison.where;
    return x;
  }

  std::int32_t clock_leaf(const Expression& i, const Expression& j, bool strict, Expression b,
                          const SourceLocation& where) {
    ConstraintNode n;
    n.kind = ConstraintNode::Kind::clock;
    n.clock.left = i;
    n.clock.right = j;
    n.clock.strict = strict;
    n.clock.bound = std::move(b);
    n.clock.where = where;
    out.has_clocks = true;
    return add(std::move(n));
  }

  std::int32_t comparison(const Expr& e, bool negated, Scope& scope) {
    const Operator op = negated ? negated_comparison(e.op) : e.op;
    if (e.operands[0]->kind == ExprKind::prime || e.operands[1]->kind == ExprKind::prime) {
      c.unanalysed("clock rate '" + expression_text(e, c.source_text) + "' (stopwatch/hybrid)", e.where);
      ConstraintNode n;
      n.kind = ConstraintNode::Kind::constant_true;
      return add(n);
    }
    std::vector<Term> clocks, discrete;
    linear(*e.operands[0], +1, clocks, discrete, scope);
    linear(*e.operands[1], -1, clocks, discrete, scope);
    std::vector<Expression> plus, minus;
    for (const Term& t : clocks) {
      Expression x = c.compile_clock_root(*t.e, scope, mode);
      (t.sign > 0 ? plus : minus).push_back(std::move(x));
    }
    // x - x cancels.
    for (std::size_t a = 0; a < plus.size(); ++a)
      for (std::size_t b = 0; b < minus.size(); ++b)
        if (plus[a].constant && minus[b].constant && *plus[a].constant == *minus[b].constant) {
          plus.erase(plus.begin() + static_cast<std::ptrdiff_t>(a));
          minus.erase(minus.begin() + static_cast<std::ptrdiff_t>(b));
          a = static_cast<std::size_t>(-1);
          break;
        }
    if (plus.size() > 1 || minus.size() > 1)
      c.error(e.where, "a clock constraint relates at most two clocks, as x - y ~ e; found '" +
                           expression_text(e, c.source_text) + "'");
    Expression zero = c.constant_expression(0, e.where);
    Expression X = plus.empty() ? zero : plus.front();
    Expression Y = minus.empty() ? zero : minus.front();
    // X - Y + D ~ 0
    if (op == Operator::less || op == Operator::less_equal)
      return clock_leaf(X, Y, op == Operator::less, bound(discrete, -1, e, scope), e.where);
    if (op == Operator::greater || op == Operator::greater_equal)
      return clock_leaf(Y, X, op == Operator::greater, bound(discrete, +1, e, scope), e.where);
    ConstraintNode n;
    bool equal = op == Operator::equal;
    n.kind = equal ? ConstraintNode::Kind::conjunction : ConstraintNode::Kind::disjunction;
    n.children.push_back(clock_leaf(X, Y, !equal, bound(discrete, -1, e, scope), e.where));
    n.children.push_back(clock_leaf(Y, X, !equal, bound(discrete, +1, e, scope), e.where));
    return add(std::move(n));
  }
};

bool node_has_clocks(const Constraint& c, std::int32_t i) {
  const ConstraintNode& n = c.nodes[static_cast<std::size_t>(i)];
  if (n.kind == ConstraintNode::Kind::clock) return true;
  for (auto ch : n.children)
    if (node_has_clocks(c, ch)) return true;
  return false;
}

bool node_state_conjunctive(const Constraint& c, std::int32_t i) {
  const ConstraintNode& n = c.nodes[static_cast<std::size_t>(i)];
  int clocked = 0;
  for (auto ch : n.children) {
    if (!node_state_conjunctive(c, ch)) return false;
    if (node_has_clocks(c, ch)) ++clocked;
  }
  return n.kind != ConstraintNode::Kind::disjunction || clocked <= 1;
}

}  // namespace

Constraint Compiler::compile_constraint(const Expr& e, Scope& scope, const Mode& m,
                                        bool allow_disjunctive_clocks) {
  Constraint c;
  c.where = e.where;
  c.text = expression_text(e, source_text);
  Builder b{*this, c, m};
  Mode saved = mode;
  mode = m;
  try {
    c.root = b.node(e, false, scope);
  } catch (const CompileError&) {
    mode = saved;
    throw;
  }
  mode = saved;
  const ConstraintNode& root = c.nodes[static_cast<std::size_t>(c.root)];
  if (root.kind == ConstraintNode::Kind::constant_true) {
    c.root = -1;
    c.nodes.clear();
    return c;
  }
  c.state_conjunctive = node_state_conjunctive(c, c.root);
  if (!c.state_conjunctive && !allow_disjunctive_clocks)
    error(e.where, "clock constraints in a " + m.context +
                       " must be conjunctive (a disjunction may have at most one operand with clocks): '" +
                       c.text + "'");
  // Fast path: discrete && clock && clock ...
  c.simple = false;
  auto leaf_ok = [&](const ConstraintNode& n) {
    return n.kind == ConstraintNode::Kind::discrete || n.kind == ConstraintNode::Kind::clock ||
           n.kind == ConstraintNode::Kind::constant_false;
  };
  if (leaf_ok(root)) {
    c.simple = true;
    if (root.kind == ConstraintNode::Kind::discrete) c.discrete = root.discrete;
    if (root.kind == ConstraintNode::Kind::clock) c.clocks.push_back(root.clock);
    if (root.kind == ConstraintNode::Kind::constant_false) c.discrete = constant_expression(0, e.where);
  } else if (root.kind == ConstraintNode::Kind::conjunction) {
    int discrete = 0;
    bool all = true;
    for (auto ch : root.children) {
      const ConstraintNode& n = c.nodes[static_cast<std::size_t>(ch)];
      if (n.kind == ConstraintNode::Kind::clock) continue;
      if (n.kind == ConstraintNode::Kind::discrete && discrete++ == 0) continue;
      all = false;
    }
    if (all) {
      c.simple = true;
      for (auto ch : root.children) {
        const ConstraintNode& n = c.nodes[static_cast<std::size_t>(ch)];
        if (n.kind == ConstraintNode::Kind::clock)
          c.clocks.push_back(n.clock);
        else
          c.discrete = n.discrete;
      }
    }
  }
  return c;
}

}  // namespace gotiga::models::language
