// Fragment check and observer construction. Two stages:
//  1. obligations: the constraint φ (at position 0) is the universal
//     obligation ∀j: ¬First(j) ∨ φ(j); universal future operators are
//     pastified (∀j: α ∨ G_I χ  ≡  ∀k: ¬O_I(¬α) ∨ χ), conjunctions split,
//     leaving safety checks (a past formula at every position) and
//     response obligations (∀j: α ∨ (q U_I r) with α, q, r past).
//  2. an evaluation program per position: clock comparisons (as guard
//     pairs), boolean temporaries, state updates, conditional clock resets;
//     rendered as a chain of committed locations.
#include "gotiga/mtl2ta/observer.hpp"

#include <cctype>
#include <map>
#include <set>
#include <stdexcept>

#include "gotiga/models/declaration_edit.hpp"
#include "gotiga/models/language/parser.hpp"
#include "gotiga/models/limits.hpp"
#include "gotiga/models/text.hpp"
#include "gotiga/mtl2ta/grounding.hpp"

namespace gotiga::mtl2ta {

namespace {

struct Rejected {
  models::SourceLocation where;
  std::string message;
};

// ---------------------------------------------------------------- formulas

FormulaPtr negate(const FormulaPtr& f) {
  if (f->op == Op::negation) return f->operands[0];
  if (f->op == Op::truth) return make_constant(false);
  if (f->op == Op::falsity) return make_constant(true);
  return make_unary(Op::negation, f, {}, f->where);
}
FormulaPtr disjoin(const FormulaPtr& a, const FormulaPtr& b) {
  if (a->op == Op::falsity || b->op == Op::truth) return b;
  if (b->op == Op::falsity || a->op == Op::truth) return a;
  return make_binary(Op::disjunction, a, b);
}

// The disjunction of `fs` (one balanced tree for many), constants folded as by disjoin.
FormulaPtr disjoin_all(std::vector<FormulaPtr> fs) {
  std::vector<FormulaPtr> kept;
  for (auto& f : fs) {
    if (f->op == Op::truth) return f;
    if (f->op != Op::falsity) kept.push_back(std::move(f));
  }
  if (kept.empty()) return make_constant(false);
  return make_junction(Op::disjunction, std::move(kept));
}

bool is_past(const Formula& f) {
  if (is_temporal_future(f.op)) return false;
  for (const auto& o : f.operands)
    if (!is_past(*o)) return false;
  return true;
}
bool uses_past_operator(const Formula& f) {
  if (is_temporal_past(f.op)) return true;
  for (const auto& o : f.operands)
    if (uses_past_operator(*o)) return true;
  return false;
}

void flatten_or(const FormulaPtr& f, std::vector<FormulaPtr>& out) {
  if (f->op == Op::disjunction) {
    flatten_or(f->operands[0], out);
    flatten_or(f->operands[1], out);
  } else {
    out.push_back(f);
  }
}

// Requests of α happen only at position 0 when ¬First is one of α's disjuncts.
bool only_initial_requests(const FormulaPtr& alpha) {
  std::vector<FormulaPtr> ds;
  flatten_or(alpha, ds);
  for (const auto& d : ds)
    if (d->op == Op::negation && d->operands[0]->op == Op::first) return true;
  return false;
}

// ψ can hold at position 0 only: First, or a conjunction with a First conjunct.
bool only_at_position_zero(const Formula& f) {
  if (f.op == Op::first) return true;
  if (f.op == Op::conjunction)
    return only_at_position_zero(*f.operands[0]) || only_at_position_zero(*f.operands[1]);
  return false;
}

// Negation normal form of the future structure; past subformulas stay whole.
FormulaPtr nnf(const FormulaPtr& f, bool neg) {
  if (is_past(*f)) return neg ? negate(f) : f;
  const auto& a = f->operands;
  switch (f->op) {
    case Op::negation:
      return nnf(a[0], !neg);
    case Op::conjunction:
    case Op::disjunction: {
      bool conj = (f->op == Op::conjunction) != neg;
      return make_binary(conj ? Op::conjunction : Op::disjunction, nnf(a[0], neg), nnf(a[1], neg), {},
                         f->where);
    }
    case Op::implication:
      return nnf(make_binary(Op::disjunction, negate(a[0]), a[1], {}, f->where), neg);
    case Op::equivalence:
      return nnf(make_binary(Op::disjunction, make_binary(Op::conjunction, a[0], a[1]),
                             make_binary(Op::conjunction, negate(a[0]), negate(a[1])), {}, f->where),
                 neg);
    case Op::globally:
    case Op::eventually: {
      bool g = (f->op == Op::globally) != neg;
      return make_unary(g ? Op::globally : Op::eventually, nnf(a[0], neg), f->interval, f->where);
    }
    case Op::until:
      if (neg)
        throw Rejected{f->where,
                       "the negated until '!" + to_string(f) +
                           "' is not in the fragment (its dual, release, has no deterministic observer "
                           "here); rewrite it with G/F or past operators"};
      return make_binary(Op::until, nnf(a[0], false), nnf(a[1], false), f->interval, f->where);
    default:
      if (is_temporal_past(f->op))
        throw Rejected{f->where,
                       "'" + to_string(f) +
                           "' has a future operator (U, F, G) inside a past operator; past operators may "
                           "only contain atoms, connectives and other past operators"};
      throw Rejected{f->where,
                     "unexpected formula '" + to_string(f) + "' (quantifiers must be expanded first)"};
  }
}

struct Response {
  FormulaPtr alpha, hold, goal;  // ∀j: α(j) ∨ (hold U_I goal)(j)
  Interval interval;
  bool initial_only = false;  // requested at position 0 only (¬First is a disjunct of α)
};

struct Obligations {
  std::vector<FormulaPtr> safety;  // past formulas required at every position
  std::vector<Response> responses;
  bool pastified = false;  // a future operator was rewritten into past form
  bool timed_top = false;  // a timed G at the top level
};

void obligation(const FormulaPtr& alpha, const FormulaPtr& psi, Obligations& out) {
  if (alpha->op == Op::truth) return;  // never asked: vacuous
  if (is_past(*psi)) {
    out.safety.push_back(disjoin(alpha, psi));
    return;
  }
  switch (psi->op) {
    case Op::conjunction:
      obligation(alpha, psi->operands[0], out);
      obligation(alpha, psi->operands[1], out);
      return;
    case Op::disjunction: {
      std::vector<FormulaPtr> ds;
      flatten_or(psi, ds);
      std::vector<FormulaPtr> past{alpha};
      FormulaPtr future;
      for (const auto& d : ds) {
        if (is_past(*d)) {
          past.push_back(d);
        } else if (future) {
          throw Rejected{psi->where,
                         "the disjunction of two future obligations '" + to_string(future) + "' and '" +
                             to_string(d) +
                             "' has no deterministic observer in this fragment (at most one disjunct "
                             "of a constraint may refer to the future)"};
        } else {
          future = d;
        }
      }
      obligation(disjoin_all(std::move(past)), future, out);
      return;
    }
    case Op::globally: {
      const Interval& iv = psi->interval;
      bool initial = only_initial_requests(alpha);
      if (!initial) out.pastified = true;
      if (initial && !iv.is_all()) out.timed_top = true;
      // With initial requests only, ¬α can hold at position 0 alone, so O_I(¬α)
      // sees at most one event and is exact for every interval.
      FormulaPtr trigger = negate(alpha);
      FormulaPtr new_alpha = negate(make_unary(Op::once, trigger, iv, psi->where));
      obligation(new_alpha, psi->operands[0], out);
      return;
    }
    case Op::eventually:
    case Op::until: {
      bool is_until = psi->op == Op::until;
      FormulaPtr hold = is_until ? psi->operands[0] : make_constant(true);
      FormulaPtr goal = is_until ? psi->operands[1] : psi->operands[0];
      for (const FormulaPtr& x : {hold, goal})
        if (!is_past(*x))
          throw Rejected{x->where,
                         "'" + to_string(psi) + "': the future formula '" + to_string(x) + "' inside " +
                             (is_until ? "U" : "F") +
                             " is not in the fragment (nested future operators are not determinisable "
                             "in general); the arguments of F and U must be past or state formulas"};
      const Interval& iv = psi->interval;
      const bool initial = only_initial_requests(alpha);
      if (initial && !iv.is_all()) out.timed_top = true;
      out.responses.push_back(Response{alpha, hold, goal, iv, initial});
      return;
    }
    default:
      throw Rejected{psi->where, "'" + to_string(psi) + "' is not in the fragment"};
  }
}

// ---------------------------------------------------------------- evaluation program

struct BoolExpr;
using BE = std::shared_ptr<const BoolExpr>;
using models::language::Operator;
struct BoolExpr {
  enum Kind { constant, variable, atom, negation, conjunction, disjunction } kind = constant;
  bool value = false;
  std::string text;  // variable name or atom expression
  std::vector<BE> args;
};

BE b_const(bool v) {
  auto e = std::make_shared<BoolExpr>();
  e->value = v;
  return e;
}
BE b_var(std::string name) {
  auto e = std::make_shared<BoolExpr>();
  e->kind = BoolExpr::variable;
  e->text = std::move(name);
  return e;
}
BE b_atom(std::string text) {
  auto e = std::make_shared<BoolExpr>();
  e->kind = BoolExpr::atom;
  e->text = std::move(text);
  return e;
}
BE b_not(const BE& a) {
  if (a->kind == BoolExpr::constant) return b_const(!a->value);
  if (a->kind == BoolExpr::negation) return a->args[0];
  auto e = std::make_shared<BoolExpr>();
  e->kind = BoolExpr::negation;
  e->args = {a};
  return e;
}
BE b_bin(BoolExpr::Kind k, const BE& a, const BE& b) {
  bool unit = k == BoolExpr::conjunction;  // neutral element
  if (a->kind == BoolExpr::constant) return a->value == unit ? b : b_const(!unit);
  if (b->kind == BoolExpr::constant) return b->value == unit ? a : b_const(!unit);
  auto e = std::make_shared<BoolExpr>();
  e->kind = k;
  e->args = {a, b};
  return e;
}
BE b_and(const BE& a, const BE& b) {
  return b_bin(BoolExpr::conjunction, a, b);
}
BE b_or(const BE& a, const BE& b) {
  return b_bin(BoolExpr::disjunction, a, b);
}

std::string render(const BE& e) {
  switch (e->kind) {
    case BoolExpr::constant:
      return e->value ? "true" : "false";
    case BoolExpr::variable:
    case BoolExpr::atom:
      return e->text;
    case BoolExpr::negation: {
      const BE& a = e->args[0];
      bool simple = a->kind == BoolExpr::variable || a->kind == BoolExpr::constant;
      return "!" + (simple ? render(a) : "(" + render(a) + ")");
    }
    case BoolExpr::conjunction:
    case BoolExpr::disjunction: {
      auto side = [&](const BE& s) {
        bool paren =
            (s->kind == BoolExpr::conjunction || s->kind == BoolExpr::disjunction) && s->kind != e->kind;
        return paren ? "(" + render(s) + ")" : render(s);
      };
      return side(e->args[0]) + (e->kind == BoolExpr::conjunction ? " && " : " || ") + side(e->args[1]);
    }
  }
  return "false";
}

// A clock comparison of the evaluation edge: one of the complementary
// guards `holds` / `fails` is taken, and `variable` records which.
struct Comparison {
  std::string variable;  // the boolean it sets
  std::string holds;     // e.g. "obs_x2 <= 10", "gc > 3"
  std::string fails;     // its complement, e.g. "obs_x2 > 10", "gc <= 3"
};
class Program {
 public:
  Program(std::string prefix, const std::set<std::string>& plant_clocks)
      : prefix_(std::move(prefix)), plant_clocks_(plant_clocks) {}

  std::vector<std::string> clocks;
  std::vector<std::pair<std::string, bool>> states;  // name, initial value
  std::vector<std::string> temps;
  std::vector<Comparison> comparisons;
  std::vector<std::pair<std::string, BE>> values;                       // temp = expr, in order
  std::vector<std::pair<std::string, BE>> updates;                      // state = expr (after all values)
  std::vector<std::pair<std::string, std::string>> conditional_resets;  // clock, condition temp
  std::vector<std::string> step_resets;                                 // clocks reset at every position
  std::int64_t max_constant = 0;
  bool uses_first = false;

  BE first() {
    uses_first = true;
    return b_var(prefix_ + "first");
  }

  // Locals carry the reserved prefix so that they never shadow a plant global an atom reads.
  std::string fresh(const std::string& stem) { return prefix_ + stem + std::to_string(++counter_); }
  std::string new_clock() {
    clocks.push_back(fresh("x"));
    return clocks.back();
  }
  std::string new_state(bool init = false) {
    states.emplace_back(fresh("s"), init);
    return states.back().first;
  }
  // Stores `e` in a fresh temporary (unless it already is one): state
  // variables change in the update list, temporaries keep this position's value.
  BE temp(const BE& e, const std::string& stem = "v") {
    if (e->kind == BoolExpr::constant) return e;
    if (e->kind == BoolExpr::variable && temp_set_.count(e->text)) return e;
    std::string t = fresh(stem);
    temps.push_back(t);
    temp_set_.insert(t);
    values.emplace_back(t, e);
    return b_var(t);
  }
  void add_reset(const std::string& clock, const BE& condition) {
    if (condition->kind == BoolExpr::constant) {
      if (condition->value) step_resets.push_back(clock);
      return;
    }
    conditional_resets.emplace_back(clock, temp(condition, "r")->text);
  }
  BE compare(const std::string& clock, Operator op, std::int64_t c) {
    max_constant = std::max(max_constant, c);
    return compare(clock, op, std::to_string(c));
  }
  // `clock op bound`: the clock is a name or a difference `x - y`, the bound an integer expression.
  BE compare(const std::string& clock, Operator op, const std::string& bound) {
    const std::string holds = clock + " " + std::string(spelling(op)) + " " + bound;
    if (auto it = comparisons_.find(holds); it != comparisons_.end()) return b_var(it->second);
    std::string v = fresh("c");
    temps.push_back(v);
    temp_set_.insert(v);
    comparisons.push_back(
        {v, holds, clock + " " + std::string(spelling(negated_comparison(op))) + " " + bound});
    comparisons_[holds] = v;
    return b_var(v);
  }
  // clock − (reference) ∈ I as comparisons, for a clock that is exact (not for a pending-free state).
  BE in_interval(const std::string& clock, const Interval& iv) {
    BE r = b_const(true);
    if (!iv.starts_at_zero())
      r = b_and(r, compare(clock, iv.lower_open ? Operator::greater : Operator::greater_equal, iv.lower));
    if (iv.upper)
      r = b_and(r, compare(clock, iv.upper_open ? Operator::less : Operator::less_equal, *iv.upper));
    return r;
  }
  BE lower_ok(const std::string& clock, const Interval& iv) {
    if (iv.starts_at_zero()) return b_const(true);
    return compare(clock, iv.lower_open ? Operator::greater : Operator::greater_equal, iv.lower);
  }
  BE upper_ok(const std::string& clock, const Interval& iv) {
    if (!iv.upper) return b_const(true);
    return compare(clock, iv.upper_open ? Operator::less : Operator::less_equal, *iv.upper);
  }

  // The value of a past formula at the current position.
  BE value(const FormulaPtr& f) {
    std::string key = to_string(f);
    if (auto it = memo_.find(key); it != memo_.end()) return it->second;
    BE v = compute(f);
    memo_[key] = v;
    return v;
  }

 private:
  std::string step_clock() {
    if (step_clock_.empty()) {
      step_clock_ = new_clock();
      step_resets.push_back(step_clock_);
    }
    return step_clock_;
  }
  std::string start_clock() {
    if (start_clock_.empty()) start_clock_ = new_clock();  // never reset: time since position 0
    return start_clock_;
  }

  BE compute(const FormulaPtr& f) {
    const auto& a = f->operands;
    switch (f->op) {
      case Op::truth:
        return b_const(true);
      case Op::falsity:
        return b_const(false);
      case Op::first:
        return first();
      case Op::atom:
        return atom(f->atom);
      case Op::negation:
        return b_not(value(a[0]));
      case Op::conjunction:
        return b_and(value(a[0]), value(a[1]));
      case Op::disjunction:
        return b_or(value(a[0]), value(a[1]));
      case Op::implication:
        return b_or(b_not(value(a[0])), value(a[1]));
      case Op::equivalence: {
        BE x = temp(value(a[0]));
        BE y = temp(value(a[1]));
        return b_or(b_and(x, y), b_and(b_not(x), b_not(y)));
      }
      case Op::previous: {
        BE phi = value(a[0]);
        std::string prev = new_state();
        updates.emplace_back(prev, phi);
        BE v = b_var(prev);
        if (!f->interval.is_all()) v = b_and(v, in_interval(step_clock(), f->interval));
        return temp(v);
      }
      case Op::historically:
        return b_not(value(make_unary(Op::once, negate(a[0]), f->interval, f->where)));
      case Op::once:
        if (a[0]->op == Op::first) {  // O_I First: time since position 0 in I
          if (f->interval.is_all()) return b_not(first());
          return temp(b_and(b_not(first()), in_interval(start_clock(), f->interval)));
        }
        return since(b_const(true), value(a[0]), f->interval, only_at_position_zero(*a[0]));
      case Op::since:
        return since(value(a[0]), value(a[1]), f->interval, only_at_position_zero(*a[1]));
      default:
        throw std::logic_error("not a past formula: " + to_string(f));
    }
  }

  // φ S_I ψ (O_I ψ = true S_I ψ). `valid`: some ψ before, with φ ever since.
  // `single`: ψ can hold at position 0 only, so one clock is exact for every interval.
  BE since(const BE& phi, const BE& psi, const Interval& iv, bool single) {
    if (!single && !iv.starts_at_zero() && iv.upper) return windowed_since(phi, psi, iv);
    std::string valid = new_state();
    BE vvalid = b_var(valid);
    BE result = vvalid;
    if (!iv.is_all()) {
      std::string x = new_clock();
      if (iv.starts_at_zero()) {
        // the latest ψ matters: reset at every ψ
        result = b_and(vvalid, upper_ok(x, iv));
        add_reset(x, psi);
      } else {
        // the earliest ψ of the current run matters: reset when a new run starts
        result = b_and(vvalid, in_interval(x, iv));
        BE cond = b_and(psi, b_not(b_and(vvalid, phi)));
        add_reset(x, cond);
      }
    }
    BE v = temp(result);
    updates.emplace_back(valid, b_or(psi, b_and(vvalid, phi)));
    return v;
  }

  // φ S_I ψ for a window I with a positive (or open) lower end and a finite
  // upper end: the ψ positions are remembered in up to `obligations` slots
  // (active bit, matured bit, clock since the position). A slot is freed when
  // its clock passes the upper end, when φ fails, or when it had matured
  // (clock inside the lower end) and a younger slot matures now: the younger
  // one is in every later window the older one is in. ψ at the time stamp of
  // the youngest slot shares it (same clock, and φ held in between). A ψ with
  // every slot taken is an overflow (ObserverSet::overflow_predicate()).
  BE windowed_since(const BE& phi, const BE& psi, const Interval& iv) {
    struct Slot {
      BE active, matured, lower, upper;
      std::string active_name, matured_name, clock;
    };
    std::vector<Slot> slots;
    BE result = b_const(false), newly_matured = b_const(false);
    for (int k = 0; k < obligations; ++k) {
      Slot s;
      s.active_name = new_state();
      s.matured_name = new_state();
      s.clock = new_clock();
      s.active = b_var(s.active_name);
      s.matured = b_var(s.matured_name);
      s.lower = lower_ok(s.clock, iv);
      s.upper = upper_ok(s.clock, iv);
      result = b_or(result, b_and(s.active, b_and(s.lower, s.upper)));
      newly_matured = b_or(newly_matured, b_and(b_and(s.active, s.upper), b_and(s.lower, b_not(s.matured))));
      slots.push_back(s);
    }
    const BE value = temp(result);
    const BE superseded = temp(newly_matured);
    const auto [shared, latest] = same_time_slot(psi, phi);
    const BE need = temp(b_and(psi, b_not(shared)));
    BE earlier_full = b_const(true);
    for (const Slot& s : slots) {
      const BE keep = temp(b_and(b_and(s.active, s.upper), b_and(phi, b_not(b_and(s.matured, superseded)))));
      const BE allocate = temp(b_and(need, b_and(b_not(keep), earlier_full)));
      earlier_full = b_and(earlier_full, keep);
      add_reset(s.clock, allocate);
      updates.emplace_back(s.active_name, temp(b_or(keep, allocate)));
      updates.emplace_back(s.matured_name, temp(b_and(keep, s.lower)));
    }
    updates.emplace_back(latest.first, latest.second);
    overflow = b_or(overflow, b_and(need, earlier_full));
    windowed = true;
    return value;
  }

 public:
  // A new event (a ψ position, a request) at the time stamp of the youngest
  // slot, which is still taken, shares that slot. Returns "shares" and the
  // update of the state bit "a slot was taken at the current time stamp and
  // is still valid" (`alive`: it stays valid through this position). Valid
  // only for windows that exclude 0, so that a slot with clock 0 is never
  // discharged or freed by its clock.
  std::pair<BE, std::pair<std::string, BE>> same_time_slot(const BE& event, const BE& alive) {
    const std::string latest = new_state();
    const BE same_time = compare(step_clock(), Operator::less_equal, 0);
    const BE still = temp(b_and(b_and(b_var(latest), same_time), alive));
    const BE shares = temp(b_and(event, still));
    return {shares, {latest, temp(b_or(event, still))}};
  }
  int obligations = 2;           // slots per bounded-obligation construction
  BE overflow = b_const(false);  // this position needs one slot more than there are
  bool windowed = false;         // some construction uses slots

 private:
  // An atom; one that compares plant clocks (`{gc > 3}`) is evaluated by
  // comparisons of the evaluation edge, as the observer's own clocks are:
  // positions are instants, and the guard reads the clock's value there.
  BE atom(const Atom& a) {
    if (a.kind != AtomKind::expression || plant_clocks_.empty()) return b_atom(a.uppaal_expression());
    models::Diagnostics ignored;  // the synthesis reports syntax errors at the atom
    models::Text text;
    text.text = a.text;
    const models::language::ExprShared e = models::language::parse_expression(text, {}, ignored);
    if (!e || !reads_clock(*e)) return b_atom(a.uppaal_expression());
    return clock_atom(*e, a);
  }

  bool reads_clock(const models::language::Expr& e) const {
    if (e.kind == models::language::ExprKind::identifier && plant_clocks_.count(e.name)) return true;
    for (const auto& o : e.operands)
      if (o && reads_clock(*o)) return true;
    return false;
  }

  BE clock_atom(const models::language::Expr& e, const Atom& a) {
    using models::language::ExprKind;
    auto source = [&](const models::language::Expr& x) { return a.text.substr(x.begin, x.end - x.begin); };
    if (!reads_clock(e)) return b_atom("(" + source(e) + ")");
    const auto& o = e.operands;
    if (e.kind == ExprKind::unary && e.op == Operator::logical_not) return b_not(clock_atom(*o[0], a));
    if (e.kind == ExprKind::binary) {
      if (e.op == Operator::logical_and) return b_and(clock_atom(*o[0], a), clock_atom(*o[1], a));
      if (e.op == Operator::logical_or) return b_or(clock_atom(*o[0], a), clock_atom(*o[1], a));
      if (e.op == Operator::imply) return b_or(b_not(clock_atom(*o[0], a)), clock_atom(*o[1], a));
      const bool ordering =
          models::language::is_comparison(e.op) && e.op != Operator::equal && e.op != Operator::not_equal;
      if (models::language::is_comparison(e.op)) {
        // clock op bound, or bound op clock (mirrored).
        const bool left = reads_clock(*o[0]);
        const models::language::Expr& clock = left ? *o[0] : *o[1];
        const models::language::Expr& bound = left ? *o[1] : *o[0];
        if (clock_term(clock) && !reads_clock(bound)) {
          const std::string c = source(clock);
          if (bound.kind == ExprKind::integer && bound.value > models::max_clock_constant)
            throw Rejected{a.where, "the atom '{" + a.text + "}' compares a clock with " +
                                        std::to_string(bound.value) + ": clock constants are at most " +
                                        std::to_string(models::max_clock_constant) +
                                        " (the range of gotiga's clock zones)"};
          auto with = [&](Operator op) {
            if (bound.kind == ExprKind::integer) return compare(c, op, bound.value);
            return compare(c, op, "(" + source(bound) + ")");
          };
          if (ordering) return with(left ? e.op : models::language::mirrored_comparison(e.op));
          BE equal = b_and(with(Operator::greater_equal), with(Operator::less_equal));
          return e.op == Operator::equal ? equal : b_not(equal);
        }
      }
    }
    throw Rejected{a.where, "the atom '{" + a.text + "}' uses the clock in '" + source(e) +
                                "': a clock atom compares clocks (x, or x - y) with integer expressions "
                                "(<, <=, ==, !=, >=, >) and combines comparisons with !, &&, || and imply"};
  }

  // A clock or a difference of two clocks.
  bool clock_term(const models::language::Expr& e) const {
    using models::language::ExprKind;
    auto is_clock = [&](const models::language::Expr& x) {
      return x.kind == ExprKind::identifier && plant_clocks_.count(x.name) > 0;
    };
    return is_clock(e) || (e.kind == ExprKind::binary && e.op == Operator::subtract &&
                           is_clock(*e.operands[0]) && is_clock(*e.operands[1]));
  }

  std::string prefix_;
  const std::set<std::string>& plant_clocks_;
  int counter_ = 0;
  std::map<std::string, BE> memo_;
  std::map<std::string, std::string> comparisons_;
  std::set<std::string> temp_set_;
  std::string step_clock_, start_clock_;
};

// ---------------------------------------------------------------- template

struct TemplateBuilder {
  models::Template t;
  std::string id_prefix;
  int count = 0;

  std::string location(const std::string& name, bool committed) {
    models::Location l;
    l.id = id_prefix + "_" + name;
    models::Text n;
    n.text = name;
    l.name = n;
    l.internal_name = name;
    l.committed = committed;
    t.locations.push_back(l);
    return l.id;
  }
  void edge(const std::string& from, const std::string& to, const std::string& guard, const std::string& sync,
            const std::string& update) {
    models::Edge e;
    e.id = id_prefix + "_e" + std::to_string(count++);
    e.source = from;
    e.target = to;
    e.guard.text = guard == "true" ? "" : guard;
    e.synchronisation.text = sync;
    e.assignment.text = update;
    // The evaluation chain runs in committed locations and belongs to the
    // environment: committed means "at its bound", so the forced-transition
    // rule makes the environment take it, and the controller cannot stall
    // an observation in a timelock (docs/observers.md).
    for (const auto& l : t.locations)
      if (l.id == from && l.committed) e.controllable = false;
    t.edges.push_back(e);
  }
};

bool valid_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

// e with the variables of `env` replaced by their expressions (constants folded).
BE substitute(const BE& e, const std::map<std::string, BE>& env) {
  switch (e->kind) {
    case BoolExpr::variable: {
      auto it = env.find(e->text);
      return it == env.end() ? e : it->second;
    }
    case BoolExpr::negation:
      return b_not(substitute(e->args[0], env));
    case BoolExpr::conjunction:
      return b_and(substitute(e->args[0], env), substitute(e->args[1], env));
    case BoolExpr::disjunction:
      return b_or(substitute(e->args[0], env), substitute(e->args[1], env));
    default:
      return e;
  }
}

// ∀j: α(j) ∨ (hold U_I goal)(j) for a window I = [a,b] with a positive (or
// open) lower end: each open request has a slot (active bit, clock since the
// request). An answer discharges every request whose clock is inside I; an
// open request fails when its clock passes b or `hold` fails. Requests at
// one time stamp share a slot (an answer needs a later time stamp, since
// 0 is not in I). A request with every slot taken is an overflow. Returns
// the violation; the slots' active bits are the pending state.
BE windowed_response(Program& p, const BE& alpha, const BE& hold, const BE& goal, const Interval& iv,
                     std::vector<std::string>& pendings) {
  const BE request = p.temp(b_not(alpha));
  const auto [shared, latest] = p.same_time_slot(request, b_const(true));
  const BE need = p.temp(b_and(request, b_not(shared)));
  BE violation = b_const(false), earlier_full = b_const(true);
  for (int k = 0; k < p.obligations; ++k) {
    const std::string active_name = p.new_state();
    const std::string clock = p.new_clock();
    const BE active = b_var(active_name);
    const BE upper = p.upper_ok(clock, iv);
    const BE discharged = p.temp(b_and(b_and(active, goal), b_and(p.lower_ok(clock, iv), upper)), "d");
    const BE open = p.temp(b_and(active, b_not(discharged)));
    violation = b_or(violation, p.temp(b_and(open, b_or(b_not(upper), b_not(hold))), "f"));
    const BE allocate = p.temp(b_and(need, b_and(b_not(open), earlier_full)));
    earlier_full = b_and(earlier_full, open);
    p.add_reset(clock, allocate);
    p.updates.emplace_back(active_name, p.temp(b_or(open, allocate)));
    pendings.push_back(active_name);
  }
  p.updates.emplace_back(latest.first, latest.second);
  p.overflow = b_or(p.overflow, b_and(need, earlier_full));
  p.windowed = true;
  return violation;
}

Observer build(const Constraint& c, int turn, int turn_count, const ObserverOptions& options) {
  const ObserverShape shape = options.shape;
  const ObserverNames& names = options.names;
  if (!valid_identifier(c.name))
    throw Rejected{c.where, "constraint name '" + c.name + "' is not an identifier"};
  Obligations ob;
  FormulaPtr top = nnf(c.formula, false);
  obligation(negate(make_first()), top, ob);

  const std::string& prefix = names.prefix;
  Program p(prefix, options.plant_clocks);
  p.obligations = options.obligations_of(c.name);
  Observer o;
  o.names = names;
  o.constraint_name = c.name;
  o.template_name = names.template_prefix + c.name;
  o.turn = turn;
  o.violated_variable = prefix + c.name + "_violated";

  BE violation = b_const(false);
  for (const FormulaPtr& s : ob.safety) violation = b_or(violation, b_not(p.value(s)));

  std::vector<std::string> pendings;
  bool youngest_request = false;
  for (const Response& r : ob.responses) {
    BE alpha = p.value(r.alpha);
    BE hold = p.value(r.hold);
    BE goal = p.value(r.goal);
    if (!r.initial_only && !r.interval.starts_at_zero()) {
      if (r.interval.upper) {
        violation = b_or(violation, windowed_response(p, alpha, hold, goal, r.interval, pendings));
        continue;
      }
      // [a,inf), (a,inf): the youngest open request implies every older one
      // (a later answer is late enough for all of them, and `hold` held since
      // the older ones), so one clock reset at every request is exact.
      youngest_request = true;
      std::string pend = p.new_state();
      std::string x = p.new_clock();
      BE vp = b_var(pend);
      BE discharge = p.temp(b_and(b_and(vp, goal), p.lower_ok(x, r.interval)), "d");
      violation = b_or(violation, p.temp(b_and(b_and(vp, b_not(discharge)), b_not(hold)), "f"));
      BE request = p.temp(b_not(alpha));
      p.add_reset(x, request);
      p.updates.emplace_back(pend, p.temp(b_or(b_and(vp, b_not(discharge)), request)));
      pendings.push_back(pend);
      continue;
    }
    std::string pend = p.new_state();
    std::string x = p.new_clock();
    BE vp = b_var(pend);
    BE discharge = p.temp(b_and(b_and(vp, goal), p.in_interval(x, r.interval)), "d");
    BE overdue = b_not(p.upper_ok(x, r.interval));
    BE fail = b_and(b_and(vp, b_not(discharge)), b_or(overdue, b_not(hold)));
    violation = b_or(violation, p.temp(fail, "f"));
    BE still = b_and(vp, b_not(discharge));
    p.add_reset(x, b_and(b_not(alpha), b_not(still)));
    p.updates.emplace_back(pend, b_or(still, b_not(alpha)));
    pendings.push_back(pend);
  }
  BE viol = p.temp(violation, "bad");
  BE ovf = p.temp(p.overflow, "ovf");

  // rows
  if (uses_past_operator(*c.formula)) o.fragment_rows.push_back("past formula under G");
  if (ob.pastified) o.fragment_rows.push_back("bounded future under G, pastified");
  if (ob.timed_top) o.fragment_rows.push_back("timed G/F at the top level (clock since position 0)");
  if (!ob.responses.empty()) o.fragment_rows.push_back("bounded response (one clock per response)");
  if (youngest_request) o.fragment_rows.push_back("delayed response [a,inf) under G (youngest request)");
  if (p.windowed)
    o.fragment_rows.push_back("bounded obligations (" + std::to_string(p.obligations) +
                              " slots, one clock each; overflow counts as a violation)");
  if (o.fragment_rows.empty()) o.fragment_rows.push_back("invariant G of a state formula");

  // declarations
  std::string decl;
  if (!p.clocks.empty()) decl += "clock " + models::join(p.clocks, ", ") + ";\n";
  std::vector<std::string> bools;
  if (p.uses_first) bools.push_back(prefix + "first = true");
  for (const auto& [n, init] : p.states) bools.push_back(n + (init ? " = true" : " = false"));
  for (const auto& t : p.temps) bools.push_back(t + " = false");
  if (!bools.empty()) decl += "bool " + models::join(bools, ", ") + ";\n";

  o.global_declarations = "bool " + o.violated_variable + " = false;\n";
  if (!pendings.empty()) {
    o.pending_variable = prefix + c.name + "_pending";
    o.global_declarations += "bool " + o.pending_variable + " = false;\n";
  }
  if (p.windowed) {
    o.obligation_slots = p.obligations;
    o.overflow_variable = prefix + c.name + "_overflow";
    o.global_declarations += "bool " + o.overflow_variable + " = false;\n";
  }

  TemplateBuilder tb;
  tb.id_prefix = prefix + c.name;
  tb.t.name.text = o.template_name;
  tb.t.declarations.text = decl;
  std::string my_turn = names.turn_variable() + " == " + std::to_string(turn);
  std::string pass = names.turn_variable() + " = " + std::to_string(turn == turn_count ? 0 : turn + 1);
  std::string recv = names.step_channel() + "?";

  std::string idle = tb.location("idle", false);
  std::string wait = tb.location("step", true);
  tb.t.initial = wait;
  std::string bad = tb.location("bad", false);
  std::string bad_wait = tb.location("bad_step", true);
  tb.edge(idle, wait, "", recv, "");
  tb.edge(bad, bad_wait, "", recv, "");
  tb.edge(bad_wait, bad, my_turn, "", pass);
  std::string overflow;
  if (p.windowed) {  // a sink like bad, told apart by its own variable
    overflow = tb.location("overflow", false);
    std::string overflow_wait = tb.location("overflow_step", true);
    tb.edge(overflow, overflow_wait, "", recv, "");
    tb.edge(overflow_wait, overflow, my_turn, "", pass);
  }

  // values and state updates (executed on the edge that evaluates the position)
  std::vector<std::string> assigns;
  for (const auto& [t, e] : p.values) assigns.push_back(t + " = " + render(e));
  for (const auto& [s, e] : p.updates) assigns.push_back(s + " = " + render(e));
  if (!o.pending_variable.empty()) {
    BE any = b_const(false);
    for (const auto& s : pendings) any = b_or(any, b_var(s));
    assigns.push_back(o.pending_variable + " = " + render(any));
  }
  std::vector<std::string> tidy;  // temporaries back to false: one state per configuration between steps
  for (const auto& t : p.temps) tidy.push_back(t + " = false");
  std::vector<std::string> to_bad = {o.violated_variable + " = true"};
  to_bad.insert(to_bad.end(), tidy.begin(), tidy.end());
  to_bad.push_back(pass);
  // Overflow also sets `violated`: whoever reads only that treats it as a violation.
  std::vector<std::string> to_overflow = {o.violated_variable + " = true"};
  if (p.windowed) to_overflow.push_back(o.overflow_variable + " = true");
  to_overflow.insert(to_overflow.end(), tidy.begin(), tidy.end());
  to_overflow.push_back(pass);
  auto is_false = [](const BE& e) { return e->kind == BoolExpr::constant && !e->value; };
  std::vector<std::string> last;
  for (const auto& clk : p.step_resets) last.push_back(clk + " = 0");
  if (p.uses_first) last.push_back(prefix + "first = false");
  last.insert(last.end(), tidy.begin(), tidy.end());
  last.push_back(pass);
  auto concat = [](std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };

  const std::size_t branches = p.comparisons.size() + p.conditional_resets.size();
  if (shape == ObserverShape::collapsed && branches <= 6) {
    // One edge per outcome: the comparisons' guards, then the verdict and the
    // conditional resets as discrete conditions on the state before the
    // update (the temporaries they read are substituted by their definitions).
    for (std::size_t outcome = 0; outcome < (std::size_t{1} << p.comparisons.size()); ++outcome) {
      std::map<std::string, BE> env;
      std::vector<std::string> guards = {my_turn};
      std::vector<std::string> update;
      for (std::size_t i = 0; i < p.comparisons.size(); ++i) {
        const Comparison& cmp = p.comparisons[i];
        const bool holds = (outcome >> i) & 1u;
        env[cmp.variable] = b_const(holds);
        guards.push_back(holds ? cmp.holds : cmp.fails);
        update.push_back(cmp.variable + (holds ? " = true" : " = false"));
      }
      for (const auto& [t, e] : p.values) env[t] = substitute(e, env);
      update = concat(update, assigns);
      auto with = [&](const BE& condition) {
        std::vector<std::string> g = guards;
        if (condition->kind != BoolExpr::constant) g.push_back("(" + render(condition) + ")");
        return models::join(g, " && ");
      };
      const BE violation_here = substitute(viol, env);
      if (!is_false(violation_here))
        tb.edge(wait, bad, with(violation_here), "", models::join(concat(update, to_bad), ",\n"));
      const BE overflow_here = b_and(b_not(violation_here), substitute(ovf, env));
      if (!is_false(overflow_here))
        tb.edge(wait, overflow, with(overflow_here), "", models::join(concat(update, to_overflow), ",\n"));
      const BE fine = b_and(b_not(violation_here), b_not(substitute(ovf, env)));
      if (fine->kind == BoolExpr::constant && !fine->value) continue;
      for (std::size_t r = 0; r < (std::size_t{1} << p.conditional_resets.size()); ++r) {
        BE condition = fine;
        std::vector<std::string> resets;
        for (std::size_t j = 0; j < p.conditional_resets.size(); ++j) {
          const auto& [clk, cond] = p.conditional_resets[j];
          const BE reset_here = substitute(b_var(cond), env);
          const bool reset = (r >> j) & 1u;
          condition = b_and(condition, reset ? reset_here : b_not(reset_here));
          if (reset) resets.push_back(clk + " = 0");
        }
        if (condition->kind == BoolExpr::constant && !condition->value) continue;
        tb.edge(wait, idle, with(condition), "", models::join(concat(concat(update, resets), last), ",\n"));
      }
    }
    o.automaton = std::move(tb.t);
    o.clocks = static_cast<int>(p.clocks.size());
    o.max_constant = p.max_constant;
    o.atoms = atoms_of(*c.formula);
    return o;
  }

  // comparisons
  std::string cur = wait;
  std::string guard = my_turn;
  for (std::size_t i = 0; i < p.comparisons.size(); ++i) {
    const Comparison& cmp = p.comparisons[i];
    std::string next = tb.location("cmp" + std::to_string(i + 1), true);
    const std::string& g1 = cmp.holds;
    const std::string& g2 = cmp.fails;
    auto with = [&](const std::string& g) { return guard.empty() ? g : guard + " && " + g; };
    tb.edge(cur, next, with(g1), "", cmp.variable + " = true");
    tb.edge(cur, next, with(g2), "", cmp.variable + " = false");
    guard.clear();
    cur = next;
  }
  std::string check = tb.location("check", true);
  tb.edge(cur, check, guard.empty() ? "" : guard, "", models::join(assigns, ",\n"));
  // verdict
  auto guard_of = [](const BE& e) { return e->kind == BoolExpr::constant && e->value ? "" : render(e); };
  if (!is_false(viol)) tb.edge(check, bad, guard_of(viol), "", models::join(to_bad, ", "));
  const BE overflow_here = b_and(b_not(viol), ovf);
  if (!is_false(overflow_here))
    tb.edge(check, overflow, guard_of(overflow_here), "", models::join(to_overflow, ", "));
  cur = check;
  guard = guard_of(b_and(b_not(viol), b_not(ovf)));
  for (std::size_t i = 0; i < p.conditional_resets.size(); ++i) {
    const auto& [clk, cond] = p.conditional_resets[i];
    std::string next = tb.location("reset" + std::to_string(i + 1), true);
    auto with = [&](const std::string& g) { return guard.empty() ? g : guard + " && " + g; };
    tb.edge(cur, next, with(cond), "", clk + " = 0");
    tb.edge(cur, next, with("!" + cond), "", "");
    guard.clear();
    cur = next;
  }
  tb.edge(cur, idle, guard, "", models::join(last, ", "));

  o.automaton = std::move(tb.t);
  o.clocks = static_cast<int>(p.clocks.size());
  o.max_constant = p.max_constant;
  o.atoms = atoms_of(*c.formula);
  return o;
}

}  // namespace

ObserverSet compile_observers(const std::vector<Constraint>& constraints, models::Diagnostics& diagnostics,
                              ObserverShape shape) {
  ObserverOptions options;
  options.shape = shape;
  return compile_observers(constraints, diagnostics, options);
}

ObserverSet compile_observers(const std::vector<Constraint>& constraints, models::Diagnostics& diagnostics,
                              const ObserverOptions& options) {
  // First pass finds the constraints inside the fragment, so that turns are consecutive.
  std::vector<const Constraint*> accepted;
  for (const Constraint& c : constraints) {
    try {
      (void)build(c, 1, 1, options);
      accepted.push_back(&c);
    } catch (const Rejected& r) {
      diagnostics.error(r.where.line ? r.where : c.where,
                        "constraint '" + c.name + "' is outside the observable fragment: " + r.message);
    }
  }
  ObserverSet set;
  set.names = options.names;
  int n = static_cast<int>(accepted.size());
  for (int k = 0; k < n; ++k)
    set.observers.push_back(build(*accepted[static_cast<std::size_t>(k)], k + 1, n, options));
  return set;
}

std::string ObserverSet::declarations() const {
  if (observers.empty()) return "";
  const std::string step = names.step_channel(), turn = names.turn_variable();
  std::string d = "// MTL observers (gotiga mtl2ta): every plant step ends with " + step + "! and " + turn +
                  " = 1;\n// observer k evaluates the new position when " + turn +
                  " == k, in committed locations.\n";
  d += "broadcast chan " + step + ";\n";
  d += "int[0," + std::to_string(observers.size()) + "] " + turn + " = 1;\n";
  for (const Observer& o : observers) d += o.global_declarations;
  return d;
}

std::string ObserverSet::error_predicate() const {
  std::string s;
  for (const Observer& o : observers) s += (s.empty() ? "" : " || ") + o.violated_variable;
  return s.empty() ? "false" : s;
}

std::string ObserverSet::overflow_predicate() const {
  std::string s;
  for (const Observer& o : observers)
    if (!o.overflow_variable.empty()) s += (s.empty() ? "" : " || ") + o.overflow_variable;
  return s.empty() ? "false" : s;
}

std::string ObserverSet::settled_predicate() const {
  if (observers.empty()) return "true";
  std::string s = names.turn_variable() + " == 0";
  for (const Observer& o : observers)
    if (!o.pending_variable.empty()) s += " && !" + o.pending_variable;
  return s;
}

models::Network ObserverSet::network() const {
  models::Network n;
  n.format = models::FormatVersion::flat_1_6;
  n.declarations.text = declarations();
  std::vector<std::string> names;
  for (const Observer& o : observers) {
    n.templates.push_back(o.automaton);
    names.push_back(o.template_name);
  }
  if (!names.empty()) n.system.text = models::system_line_text({names}) + "\n";
  return n;
}

}  // namespace gotiga::mtl2ta
