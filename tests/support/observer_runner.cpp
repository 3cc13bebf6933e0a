#include "support/observer_runner.hpp"

#include <cctype>
#include <functional>
#include <stdexcept>
#include <string_view>

#include "gotiga/models/nesting.hpp"

namespace gotiga::mtl2ta {

namespace {

// ------------------------------------------------------------ expressions (the subset observers use)

// The operators observers use; `and`/`or`/`not` are spellings of &&, || and !.
enum class ExprOp {
  none,
  logical_or,
  logical_and,
  imply,
  equal,
  not_equal,
  less,
  at_most,
  greater,
  at_least,
  plus,
  minus,
  times,
  divide,
  modulo,
  logical_not,
  negate
};

struct Spelling {
  const char* text;
  ExprOp op;
  int precedence;
};

// Binary operators in the order they are tried (a longer spelling before its prefix).
constexpr Spelling binary_operators[] = {
    {"||", ExprOp::logical_or, 1}, {"&&", ExprOp::logical_and, 2}, {"==", ExprOp::equal, 3},
    {"!=", ExprOp::not_equal, 3},  {"<=", ExprOp::at_most, 4},     {">=", ExprOp::at_least, 4},
    {"<", ExprOp::less, 4},        {">", ExprOp::greater, 4},      {"+", ExprOp::plus, 5},
    {"-", ExprOp::minus, 5},       {"*", ExprOp::times, 6},        {"/", ExprOp::divide, 6},
    {"%", ExprOp::modulo, 6},      {"or", ExprOp::logical_or, 1},  {"and", ExprOp::logical_and, 2},
    {"imply", ExprOp::imply, 1}};
constexpr Spelling unary_operators[] = {
    {"!", ExprOp::logical_not, 0}, {"not", ExprOp::logical_not, 0}, {"-", ExprOp::negate, 0}};

struct Expr;
using ExprPtr = std::shared_ptr<const Expr>;
struct Expr {
  enum Kind { number, name, unary, binary } kind = number;
  std::int64_t value = 0;
  ExprOp op = ExprOp::none;       // unary/binary operator
  const char* spelling = "";      // unary/binary: as written
  std::string base;               // name: identifier
  std::vector<std::string> path;  // name: ".field" parts and "[]" markers
  std::vector<ExprPtr> args;      // unary/binary operands; name: index expressions
};

class ExprParser {
 public:
  explicit ExprParser(std::string text) : s_(std::move(text)) {}
  ExprPtr parse_all() {
    ExprPtr e = parse_binary(0);
    skip();
    if (p_ != s_.size()) fail("unexpected text");
    return e;
  }

 private:
  [[noreturn]] void fail(const std::string& m) const {
    throw std::logic_error("observer runner: " + m + " at offset " + std::to_string(p_) + " in '" + s_ + "'");
  }
  void skip() {
    while (p_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[p_]))) ++p_;
  }
  bool eat(const std::string& t) {
    skip();
    if (s_.compare(p_, t.size(), t) != 0) return false;
    if (std::isalpha(static_cast<unsigned char>(t[0])) && p_ + t.size() < s_.size() &&
        (std::isalnum(static_cast<unsigned char>(s_[p_ + t.size()])) || s_[p_ + t.size()] == '_'))
      return false;
    if ((t == "<" || t == ">" || t == "=" || t == "!") && p_ + 1 < s_.size() && s_[p_ + 1] == '=')
      return false;
    if ((t == "&" || t == "|") && p_ + 1 < s_.size() && s_[p_ + 1] == t[0]) return false;
    p_ += t.size();
    return true;
  }
  ExprPtr parse_binary(int min_prec) {
    ExprPtr lhs = parse_unary();
    while (true) {
      skip();
      const Spelling* found = nullptr;
      for (const Spelling& candidate : binary_operators)
        if (eat(candidate.text)) {
          found = &candidate;
          break;
        }
      if (!found) return lhs;
      if (found->precedence < min_prec) {
        p_ -= std::string_view(found->text).size();
        return lhs;
      }
      ExprPtr rhs = parse_binary(found->precedence + 1);
      auto e = std::make_shared<Expr>();
      e->kind = Expr::binary;
      e->op = found->op;
      e->spelling = found->text;
      e->args = {lhs, rhs};
      lhs = e;
    }
  }
  ExprPtr parse_unary() {
    // Guards and updates of observers embed the constraints' {expressions}: bound their nesting.
    if (++depth_ > models::max_nesting_depth)
      throw std::invalid_argument("observer runner: " + models::nesting_too_deep_message("parentheses") +
                                  " in '" + s_ + "'");
    struct Leave {
      int& depth;
      ~Leave() { --depth; }
    } leave{depth_};
    skip();
    for (const Spelling& unary : unary_operators)
      if (eat(unary.text)) {
        auto e = std::make_shared<Expr>();
        e->kind = Expr::unary;
        e->op = unary.op;
        e->spelling = unary.text;
        e->args = {parse_unary()};
        return e;
      }
    if (eat("(")) {
      ExprPtr e = parse_binary(0);
      if (!eat(")")) fail("expected ')'");
      return e;
    }
    skip();
    if (p_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[p_]))) {
      auto e = std::make_shared<Expr>();
      while (p_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[p_])))
        if (__builtin_mul_overflow(e->value, 10, &e->value) ||
            __builtin_add_overflow(e->value, s_[p_++] - '0', &e->value))
          fail("integer literal out of range");
      return e;
    }
    std::string id = ident();
    if (id.empty()) fail("expected an operand");
    auto e = std::make_shared<Expr>();
    if (id == "true" || id == "false") {
      e->value = id == "true";
      return e;
    }
    e->kind = Expr::name;
    e->base = id;
    while (true) {
      if (eat(".")) {
        std::string field = ".";
        field += ident();
        e->path.push_back(std::move(field));
      } else if (eat("[")) {
        e->path.push_back("[]");
        e->args.push_back(parse_binary(0));
        if (!eat("]")) fail("expected ']'");
      } else {
        break;
      }
    }
    return e;
  }
  std::string ident() {
    skip();
    std::string id;
    while (p_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[p_])) || s_[p_] == '_'))
      id += s_[p_++];
    return id;
  }

  std::string s_;
  std::size_t p_ = 0;
  int depth_ = 0;
};

std::vector<std::string> split_top_level(const std::string& s, char sep) {
  std::vector<std::string> out;
  int depth = 0;
  std::string cur;
  for (char c : s) {
    if (c == '(' || c == '[') ++depth;
    if (c == ')' || c == ']') --depth;
    if (c == sep && depth == 0) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (cur.find_first_not_of(" \t\r\n") != std::string::npos) out.push_back(cur);
  return out;
}

std::string trim(const std::string& s) {
  auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

}  // namespace

// ------------------------------------------------------------ runner

struct ObserverRunner::State {
  const Observer* observer = nullptr;
  int turn_count = 1;
  std::map<std::string, std::int64_t> vars;  // observer locals + observer globals + the turn counter
  std::string turn;                          // the turn counter's name
  std::map<std::string, Time> clock_reset;   // clock → time of its last reset
  const Valuation* plant = nullptr;
  const PlantClocks* plant_clocks = nullptr;
  Time now;
  bool started = false;
  std::string location;  // id
  std::map<std::string, ExprPtr> parsed;

  ExprPtr parse(const std::string& text) {
    auto it = parsed.find(text);
    if (it != parsed.end()) return it->second;
    ExprPtr e = ExprParser(text).parse_all();
    parsed[text] = e;
    return e;
  }

  void declare(const std::string& text) {
    for (const std::string& raw : split_top_level(text, ';')) {
      std::string d = trim(raw);
      while (d.rfind("//", 0) == 0) {
        auto nl = d.find('\n');
        d = nl == std::string::npos ? "" : trim(d.substr(nl));
      }
      if (d.empty()) continue;
      auto sp = d.find_first_of(" \t");
      std::string type = d.substr(0, sp);
      std::string rest = d.substr(sp + 1);
      if (type == "broadcast") continue;  // the step channel
      if (type.rfind("int", 0) == 0 && type.find('[') != std::string::npos &&
          type.find(']') == std::string::npos) {
        auto close = rest.find(']');
        rest = rest.substr(close + 1);
      }
      for (const std::string& item : split_top_level(rest, ',')) {
        std::string it = trim(item);
        auto eq = it.find('=');
        std::string name = trim(it.substr(0, eq));
        if (type == "clock") {
          clock_reset[name] = Time(0);
          continue;
        }
        std::int64_t v = 0;
        if (eq != std::string::npos) v = as_int(eval(*parse(trim(it.substr(eq + 1)))));
        vars[name] = v;
      }
    }
  }

  static std::int64_t as_int(const Time& t) {
    if (t.denominator() != 1)
      throw std::logic_error("observer runner: a non-integer value where an integer is needed");
    return t.numerator();
  }

  std::string key_of(const Expr& e) {
    std::string k = e.base;
    std::size_t idx = 0;
    for (const std::string& p : e.path) {
      if (p == "[]") {
        k += '[';
        k += std::to_string(as_int(eval(*e.args[idx++])));
        k += ']';
      } else
        k += p;
    }
    return k;
  }

  // A chain a && b && ... is a left-deep tree (thousands of conjuncts for a
  // quantifier or a long conjunction): evaluated along its spine, left to
  // right with short circuit, instead of one recursion per operand.
  Time junction(const Expr& e) {
    const bool conjunction = e.op == ExprOp::logical_and;
    auto same = [&](const Expr& x) { return x.kind == Expr::binary && x.op == e.op; };
    std::vector<const Expr*> operands;  // right operands, last first
    const Expr* left = &e;
    for (; same(*left); left = left->args[0].get()) operands.push_back(left->args[1].get());
    operands.push_back(left);
    for (auto it = operands.rbegin(); it != operands.rend(); ++it) {
      const bool value = eval(**it) != Time(0);
      if (value != conjunction) return Time(value ? 1 : 0);
    }
    return Time(conjunction ? 1 : 0);
  }

  Time eval(const Expr& e) {
    switch (e.kind) {
      case Expr::number:
        return Time(e.value);
      case Expr::name: {
        std::string k = key_of(e);
        if (auto c = clock_reset.find(k); c != clock_reset.end()) return now - c->second;
        if (auto v = vars.find(k); v != vars.end()) return Time(v->second);
        if (plant) {
          if (auto v = plant->find(k); v != plant->end()) return Time(v->second);
        }
        if (plant_clocks) {
          if (auto v = plant_clocks->find(k); v != plant_clocks->end()) return v->second;
        }
        throw std::logic_error("observer runner: no value for '" + k + "'");
      }
      case Expr::unary: {
        Time a = eval(*e.args[0]);
        if (e.op == ExprOp::logical_not) return Time(a == Time(0) ? 1 : 0);
        return Time(0) - a;
      }
      case Expr::binary: {
        const ExprOp op = e.op;
        if (op == ExprOp::logical_and || op == ExprOp::logical_or) return junction(e);
        if (op == ExprOp::imply) return Time(eval(*e.args[0]) == Time(0) || eval(*e.args[1]) != Time(0));
        Time a = eval(*e.args[0]);
        Time b = eval(*e.args[1]);
        switch (op) {
          case ExprOp::equal:
            return Time(a == b);
          case ExprOp::not_equal:
            return Time(a != b);
          case ExprOp::less:
            return Time(a < b);
          case ExprOp::at_most:
            return Time(a <= b);
          case ExprOp::greater:
            return Time(a > b);
          case ExprOp::at_least:
            return Time(a >= b);
          case ExprOp::plus:
            return a + b;
          case ExprOp::minus:
            return a - b;
          default:
            break;
        }
        std::int64_t x = as_int(a), y = as_int(b);
        std::int64_t product = 0;
        if (op == ExprOp::times) {
          if (__builtin_mul_overflow(x, y, &product)) overflow(x, e.spelling, y);
          return Time(product);
        }
        if (y == 0) throw std::logic_error("observer runner: division by zero");
        if (x == INT64_MIN && y == -1) overflow(x, e.spelling, y);
        if (op == ExprOp::divide) return Time(x / y);
        return Time(x % y);
      }
    }
    return Time(0);
  }

  [[noreturn]] static void overflow(std::int64_t x, const std::string& op, std::int64_t y) {
    throw std::overflow_error("observer runner: integer overflow: " + std::to_string(x) + " " + op + " " +
                              std::to_string(y) + " is outside the 64-bit range");
  }

  bool guard_holds(const models::Edge& e) { return e.guard.empty() || eval(*parse(e.guard.text)) != Time(0); }

  void apply(const models::Edge& e) {
    for (const std::string& raw : split_top_level(e.assignment.text, ',')) {
      std::string a = trim(raw);
      auto eq = a.find('=');
      if (eq == std::string::npos) throw std::logic_error("observer runner: not an assignment: " + a);
      std::string lhs_text = trim(a.substr(0, eq));
      ExprPtr lhs = parse(lhs_text);
      if (lhs->kind != Expr::name)
        throw std::logic_error("observer runner: bad assignment target " + lhs_text);
      std::string k = key_of(*lhs);
      Time v = eval(*parse(trim(a.substr(eq + 1))));
      if (clock_reset.count(k)) {
        if (v != Time(0))
          throw std::logic_error("observer runner: clock " + k + " assigned a non-zero value");
        clock_reset[k] = now;
      } else if (vars.count(k)) {
        vars[k] = as_int(v);
      } else {
        throw std::logic_error("observer runner: the observer assigns '" + k + "', which it does not own");
      }
    }
    location = e.target;
  }

  const models::Location& loc(const std::string& id) const {
    for (const auto& l : observer->automaton.locations)
      if (l.id == id) return l;
    throw std::logic_error("observer runner: no location " + id);
  }

  const models::Edge& unique_enabled(bool receiving) {
    const models::Edge* found = nullptr;
    for (const auto& e : observer->automaton.edges) {
      if (e.source != location) continue;
      bool recv = e.synchronisation.text == observer->names.step_channel() + "?";
      if (recv != receiving) continue;
      if (!receiving && !e.synchronisation.empty())
        throw std::logic_error("observer runner: unexpected synchronisation " + e.synchronisation.text);
      if (!guard_holds(e)) continue;
      if (found)
        throw std::logic_error("observer runner: nondeterminism at location " + loc(location).internal_name +
                               " of " + observer->template_name);
      found = &e;
    }
    if (!found)
      throw std::logic_error("observer runner: " + observer->template_name + " blocks at location " +
                             loc(location).internal_name);
    return *found;
  }

  void run_committed() {
    std::size_t guard_steps = 0;
    while (loc(location).committed) {
      apply(unique_enabled(false));
      if (++guard_steps > 100000) throw std::logic_error("observer runner: committed loop");
    }
  }
};

ObserverRunner::ObserverRunner(const Observer& observer, int turn_count) : s_(std::make_unique<State>()) {
  s_->observer = &observer;
  s_->turn_count = turn_count;
  s_->declare(observer.global_declarations);
  s_->declare(observer.automaton.declarations.text);
  s_->turn = observer.names.turn_variable();
  s_->vars[s_->turn] = 0;
  s_->location = observer.automaton.initial;
}

ObserverRunner::~ObserverRunner() = default;

void ObserverRunner::step(const Time& time, const Valuation& globals, const PlantClocks& clocks) {
  State& s = *s_;
  if (s.started && time < s.now) throw std::invalid_argument("time stamps must not decrease");
  if (!s.started) {
    for (auto& [c, t] : s.clock_reset) t = time;  // clocks are 0 at position 0
  }
  s.now = time;
  s.plant = &globals;
  s.plant_clocks = &clocks;
  if (s.vars[s.turn] != 0) throw std::logic_error("observer runner: previous step did not hand on the turn");
  if (s.started) s.apply(s.unique_enabled(true));  // the plant step's obs_step!
  s.started = true;
  s.vars[s.turn] = s.observer->turn;  // observers before it have had their turn
  s.run_committed();
  int expected = s.observer->turn == s.turn_count ? 0 : s.observer->turn + 1;
  if (s.vars[s.turn] != expected) throw std::logic_error("observer runner: turn not handed on");
  s.vars[s.turn] = 0;  // the later observers have had theirs
  s.plant = nullptr;
  s.plant_clocks = nullptr;
}

bool ObserverRunner::violated() const {
  return s_->vars.at(s_->observer->violated_variable) != 0;
}
bool ObserverRunner::pending() const {
  const std::string& p = s_->observer->pending_variable;
  return !p.empty() && s_->vars.at(p) != 0;
}
const std::string& ObserverRunner::location() const {
  return s_->loc(s_->location).internal_name;
}
Valuation valuation_of(const Position& position, const Vocabulary& vocabulary,
                       const std::vector<Atom>& atoms) {
  Valuation v;
  for (const Domain& d : vocabulary.domains)
    for (std::size_t i = 0; i < d.objects.size(); ++i) v[d.objects[i]] = static_cast<std::int64_t>(i);
  std::int64_t next_action = 1;
  v["ACT_NONE"] = 0;
  v["program_action"] = 0;
  for (const Atom& a : atoms) {
    bool truth = position.true_atoms.count(a.key()) > 0;
    std::string idx;
    for (const Term& t : a.args) {
      idx += '[';
      idx += std::to_string(vocabulary.object_index(t.name));
      idx += ']';
    }
    switch (a.kind) {
      case AtomKind::fluent:
      case AtomKind::identifier:
        v[a.name + idx] = truth;
        break;
      case AtomKind::perf:
        v["Perf_" + a.name + idx] = truth;
        break;
      case AtomKind::occurrence: {
        std::string c = "ACT_" + a.name;
        for (const Term& t : a.args) c += "_" + t.name;
        if (!v.count(c)) v[c] = next_action++;
        if (position.action == a.action_text()) v["program_action"] = v[c];
        break;
      }
      default:
        break;
    }
  }
  return v;
}

}  // namespace gotiga::mtl2ta
