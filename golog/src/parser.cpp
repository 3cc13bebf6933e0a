#include "gotiga/golog/parser.hpp"

#include <set>
#include <utility>

#include "gotiga/golog/lexer.hpp"
#include "gotiga/models/limits.hpp"
#include "gotiga/models/nesting.hpp"

namespace gotiga::golog {

namespace {

using namespace syntax;

struct SyntaxError {
  Loc where;
  std::string message;
};

// golog++ statements and items we do not support, with the reason shown to the user.
const char* unsupported_statement(const std::string& w) {
  if (w == "solve")
    return "`solve` is not supported: decision-theoretic planning has no meaning in the PTA; use "
           "`choose`/`pick` and let synthesis decide";
  if (w == "search")
    return "`search` is not supported: the whole program is searched by synthesis anyway; remove `search`";
  if (w == "during") return "`during` is not supported: execution monitoring is not part of the dialect";
  if (w == "finish" || w == "fail" || w == "cancel")
    return "`finish`/`fail`/`cancel` are not supported: use `start(a);` and `end(a);`";
  if (w == "return") return "`return` is not supported: procedures have no values";
  if (w == "for") return "`for` is not supported: use `pick` or `while`";
  if (w == "iconc") return "`iconc` is not supported: unbounded concurrency makes the PTA infinite";
  if (w == "pconc") return "`pconc` is not supported: use `concurrent` (interleaving)";
  return nullptr;
}

const char* unsupported_item(const std::string& w) {
  if (w == "exog_action")
    return "`exog_action` is not supported: exogenous actions are modelled by the platform or by end actions";
  if (w == "exog_function") return "`exog_function` is not supported: only bool fluents over finite domains";
  if (w == "compound") return "`compound` types are not supported: only symbol domains";
  if (w == "list") return "`list` types are not supported: only symbol domains";
  if (w == "component")
    return "`component` sections are not supported in a program file: give the platform as UPPAAL XML";
  if (w == "constraints" || w == "mtl")
    return "constraint sections are not supported in a program file: give the constraints as an MTL file";
  return nullptr;
}

class Parser {
 public:
  Parser(std::vector<Token> tokens, const std::string& file, models::Diagnostics& diagnostics)
      : tokens_(std::move(tokens)), diagnostics_(diagnostics) {
    result_.file = file;
  }

  File run() {
    try {
      while (!at_end()) item();
    } catch (const SyntaxError& e) {
      diagnostics_.error(e.where, e.message);
    }
    return std::move(result_);
  }

 private:
  // ---------------------------------------------------------------- tokens
  [[nodiscard]] const Token& peek(std::size_t ahead = 0) const {
    std::size_t i = pos_ + ahead;
    return i < tokens_.size() ? tokens_[i] : tokens_.back();
  }
  [[nodiscard]] bool at_end() const { return peek().kind == TokenKind::end; }
  [[nodiscard]] bool is_word(std::size_t ahead = 0) const { return peek(ahead).kind == TokenKind::word; }
  [[nodiscard]] bool is_word(const char* w, std::size_t ahead = 0) const {
    return peek(ahead).kind == TokenKind::word && peek(ahead).text == w;
  }
  [[nodiscard]] bool is_punct(const char* p, std::size_t ahead = 0) const {
    return peek(ahead).kind == TokenKind::punctuation && peek(ahead).text == p;
  }
  const Token& next() {
    const Token& t = peek();
    if (pos_ + 1 < tokens_.size()) ++pos_;
    return t;
  }
  [[noreturn]] void fail(const std::string& expected) const { fail_at(peek(), expected); }
  [[noreturn]] static void fail_at(const Token& t, const std::string& expected) {
    throw SyntaxError{t.where, "expected " + expected + ", found " + describe(t)};
  }
  static std::string describe(const Token& t) {
    switch (t.kind) {
      case TokenKind::end:
        return "the end of the file";
      case TokenKind::word:
        return "`" + t.text + "`";
      case TokenKind::number:
        return "the number `" + t.text + "`";
      case TokenKind::string:
        return "a string";
      case TokenKind::punctuation:
        return "`" + t.text + "`";
    }
    return "?";
  }
  void expect_punct(const char* p, const std::string& context = {}) {
    if (!is_punct(p)) fail(std::string("`") + p + "`" + (context.empty() ? "" : " " + context));
    next();
  }
  void expect_word(const char* w, const std::string& context = {}) {
    if (!is_word(w)) fail(std::string("`") + w + "`" + (context.empty() ? "" : " " + context));
    next();
  }
  Name name(const std::string& what) {
    if (!is_word()) {
      if (peek().kind == TokenKind::number || peek().kind == TokenKind::string)
        throw SyntaxError{peek().where,
                          "expected " + what + ", found " + describe(peek()) +
                              " (number and string values are not supported: only symbol domains)"};
      fail(what);
    }
    const Token& t = next();
    return Name{t.text, t.where};
  }

  struct DepthGuard {
    explicit DepthGuard(Parser& p) : parser(p) {
      if (++parser.depth_ > models::max_nesting_depth) {
        --parser.depth_;
        throw SyntaxError{parser.peek().where, models::nesting_too_deep_message("statements and formulas")};
      }
    }
    ~DepthGuard() { --parser.depth_; }
    Parser& parser;
  };

  // ---------------------------------------------------------------- items
  void item() {
    const Token& t = peek();
    if (t.kind == TokenKind::punctuation && t.text == "#")
      throw SyntaxError{t.where, "`#include` is not supported: put the whole program into one file"};
    if (t.kind != TokenKind::word)
      fail("a declaration (`symbol domain`, `bool fluent`, `bool function`, `action`, `procedure`)");
    if (const char* why = unsupported_item(t.text)) throw SyntaxError{t.where, why};
    if (t.text == "symbol" && is_word("domain", 1)) return domain();
    if (is_word("domain", 1))
      throw SyntaxError{t.where, "`" + t.text + " domain` is not supported: only `symbol domain`s"};
    if (t.text == "rigid") {
      next();
      if (!is_word("bool") || !is_word("fluent", 1)) fail("`bool fluent` after `rigid`");
      return fluent(true);
    }
    if (is_word("fluent", 1)) {
      if (t.text != "bool")
        throw SyntaxError{
            t.where, "`" + t.text + " fluent` is not supported: only `bool` fluents over symbol domains"};
      return fluent(false);
    }
    if (is_word("function", 1)) {
      if (t.text != "bool")
        throw SyntaxError{t.where, "`" + t.text + " function` is not supported: only `bool function` macros"};
      return function();
    }
    if (t.text == "instant") {
      next();
      if (!is_word("action")) fail("`action` after `instant`");
      return action(true);
    }
    if (t.text == "action") return action(false);
    if (t.text == "procedure") return procedure();
    fail("a declaration (`symbol domain`, `bool fluent`, `bool function`, `action`, `procedure`)");
  }

  void domain() {
    next();  // symbol
    next();  // domain
    DomainDecl d;
    d.name = name("a domain name");
    expect_punct("=", "after the domain name");
    if (is_word()) {
      throw SyntaxError{
          peek().where,
          "domain expressions over other domains are not supported: object names must be unique "
          "across domains, so write the objects as `{ a, b }`"};
    }
    expect_punct("{", "to start the set of objects");
    if (!is_punct("}")) {
      d.objects.push_back(name("an object name"));
      while (is_punct(",")) {
        next();
        d.objects.push_back(name("an object name"));
      }
    }
    expect_punct("}", "to close the set of objects");
    if (is_punct("|") || is_punct("&") || is_punct("\\"))
      throw SyntaxError{peek().where,
                        "domain set operators (`|`, `&`, `\\`) are not supported: object names must be "
                        "unique across domains"};
    if (is_punct(";")) next();
    result_.domains.push_back(std::move(d));
  }

  std::vector<Param> params() {
    std::vector<Param> ps;
    expect_punct("(", "to start the parameter list");
    if (!is_punct(")")) {
      while (true) {
        Param p;
        p.type = name("a parameter type (a domain name)");
        p.name = name("a parameter name after its type `" + p.type.text + "`");
        ps.push_back(std::move(p));
        if (!is_punct(",")) break;
        next();
      }
    }
    expect_punct(")", "to close the parameter list");
    return ps;
  }

  void fluent(bool rigid) {
    next();  // bool
    next();  // fluent
    FluentDecl f;
    f.rigid = rigid;
    f.name = name("a fluent name");
    f.params = params();
    if (is_punct(";")) {
      next();
    } else {
      expect_punct("{", "or `;` after the fluent's parameters");
      if (is_word("initially") && is_punct(":", 1)) {
        next();
        next();
        f.has_initially = true;
        while (is_punct("(")) {
          InitialValue v;
          v.where = peek().where;
          next();
          if (!is_punct(")")) {
            v.args.push_back(name("an object or a parameter name"));
            while (is_punct(",")) {
              next();
              v.args.push_back(name("an object or a parameter name"));
            }
          }
          expect_punct(")", "to close the arguments of the initial value");
          expect_punct("=", "after the arguments of the initial value");
          v.value = truth_value("as the initial value (only bool fluents)");
          expect_punct(";", "after the initial value");
          f.initially.push_back(std::move(v));
        }
      } else if (!is_punct("}")) {
        fail("`initially:` or `}` in the fluent's body");
      }
      expect_punct("}", "to close the fluent (or `(` to start another initial value)");
    }
    result_.fluents.push_back(std::move(f));
  }

  bool truth_value(const std::string& context) {
    if (is_word("true")) {
      next();
      return true;
    }
    if (is_word("false")) {
      next();
      return false;
    }
    fail("`true` or `false` " + context);
  }

  void function() {
    next();  // bool
    next();  // function
    FunctionDecl f;
    f.name = name("a function name");
    f.params = params();
    expect_punct("=", "after the function's parameters");
    f.body = formula();
    if (is_punct(";")) next();
    result_.functions.push_back(std::move(f));
  }

  [[nodiscard]] bool at_section() const { return is_word() && is_punct(":", 1); }

  void action(bool instant) {
    next();  // action
    ActionDecl a;
    a.instant = instant;
    a.name = name("an action name");
    a.params = params();
    expect_punct("{", "to start the action's sections");
    std::set<std::string> seen;
    while (!is_punct("}")) {
      if (!at_section()) fail("a section (`precondition:`, `start_effect:`, `effect:`, `duration:`) or `}`");
      const Token& section = next();
      next();  // ':'
      if (!seen.insert(section.text).second)
        throw SyntaxError{section.where,
                          "section `" + section.text + ":` appears twice in action `" + a.name.text + "`"};
      if (section.text == "precondition") {
        a.precondition_where = section.where;
        a.precondition = formula();
      } else if (section.text == "start_effect") {
        a.has_start_effects = true;
        a.start_effects_where = section.where;
        effects(a.start_effects);
      } else if (section.text == "effect") {
        effects(a.effects);
      } else if (section.text == "duration") {
        a.duration_where = section.where;
        expect_punct("[", "to start the duration interval `[l, u]`");
        long lo = number("the lower bound of the duration");
        expect_punct(",", "between the duration bounds");
        long hi = number("the upper bound of the duration");
        expect_punct("]", "to close the duration interval");
        a.duration = std::make_pair(lo, hi);
      } else if (section.text == "senses") {
        throw SyntaxError{section.where,
                          "`senses:` is not supported: sensing needs an incomplete initial state, but the "
                          "initial state must be determinate"};
      } else if (section.text == "mapping") {
        throw SyntaxError{section.where, "`mapping:` is not supported: there is no execution back end"};
      } else if (section.text == "silent") {
        throw SyntaxError{section.where, "`silent:` is not supported"};
      } else {
        throw SyntaxError{section.where,
                          "unknown action section `" + section.text +
                              ":`: expected `precondition:`, `start_effect:`, `effect:` or `duration:`"};
      }
    }
    next();  // }
    result_.actions.push_back(std::move(a));
  }

  long number(const std::string& what) {
    if (peek().kind != TokenKind::number) fail(what + " (a non-negative integer)");
    const Token& t = next();
    // A duration is a clock bound of the program automaton.
    if (t.text.size() > 9 || std::stol(t.text) > models::max_clock_constant)
      throw SyntaxError{t.where, what + " is too large: clock constants are at most " +
                                     std::to_string(models::max_clock_constant) +
                                     " (the range of gotiga's clock zones)"};
    return std::stol(t.text);
  }

  void effects(std::vector<EffectDecl>& out) {
    while (!is_punct("}") && !at_section()) {
      EffectDecl e;
      e.where = peek().where;
      while (is_word("forall")) {
        next();
        expect_punct("(", "after `forall` in an effect");
        Param p;
        p.type = name("a domain name");
        p.name = name("a variable name");
        expect_punct(")", "to close `forall (T x)`");
        e.forall.push_back(std::move(p));
      }
      if (is_word("if")) {
        next();
        expect_punct("(", "after `if` in an effect");
        e.condition = formula();
        expect_punct(")", "to close the effect's condition");
      }
      e.fluent = name("a fluent name in an effect");
      e.args = call_args("the fluent's arguments");
      expect_punct("=", "in the effect `" + e.fluent.text + "(..) = true|false;`");
      e.value = truth_value("as the effect's value (only bool fluents)");
      expect_punct(";", "after the effect");
      out.push_back(std::move(e));
    }
  }

  void procedure() {
    next();  // procedure
    ProcedureDecl p;
    p.name = name("a procedure name");
    p.params = params();
    p.body = statement();
    result_.procedures.push_back(std::move(p));
  }

  std::vector<Name> call_args(const std::string& what) {
    std::vector<Name> args;
    expect_punct("(", "to start " + what);
    if (!is_punct(")")) {
      while (true) {
        args.push_back(name("an object or a variable"));
        if (is_punct("("))
          throw SyntaxError{peek().where,
                            "expected `,` or `)`, found `(`: arguments are objects or "
                            "variables, not calls"};
        if (!is_punct(",")) break;
        next();
      }
    }
    expect_punct(")", "to close " + what);
    return args;
  }

  // ---------------------------------------------------------------- statements
  StmtPtr block_of(StmtKind kind, const Loc& where) {
    auto s = std::make_unique<Stmt>();
    s->kind = kind;
    s->where = where;
    expect_punct("{", kind == StmtKind::sequence ? "" : "to start the alternatives/threads");
    while (!is_punct("}")) {
      if (at_end()) fail("`}` to close the block");
      s->body.push_back(statement());
    }
    next();
    return s;
  }

  // The seed paper writes a nondeterministic branch `a | b` and interleaving
  // `a || b` between statements; this dialect (golog++) writes blocks.
  [[noreturn]] void fail_paper_operator() const {
    if (is_punct("|", 1))
      throw SyntaxError{
          peek().where,
          "`||` between statements is not supported: interleaving is written `concurrent { a(..); "
          "b(..); }`"};
    throw SyntaxError{
        peek().where,
        "`|` between statements is not supported: a nondeterministic branch is written `choose { "
        "a(..); b(..); }` (`|` is the `or` of formulas)"};
  }
  void end_statement(const std::string& after) {
    if (is_punct("|")) fail_paper_operator();
    expect_punct(";", after);
  }

  StmtPtr statement() {
    DepthGuard guard(*this);
    const Token& t = peek();
    if (is_punct("|")) fail_paper_operator();
    if (t.kind == TokenKind::punctuation && t.text == "{") return block_of(StmtKind::sequence, t.where);
    if (t.kind != TokenKind::word) fail("a statement");
    Loc where = t.where;
    const std::string& w = t.text;
    if (const char* why = unsupported_statement(w)) throw SyntaxError{where, why};
    if (w == "choose") {
      next();
      return block_of(StmtKind::choose, where);
    }
    if (w == "concurrent") {
      next();
      if (!noted_concurrent_) {
        noted_concurrent_ = true;
        diagnostics_.note(
            where,
            "`concurrent` means interleaving (the paper's `||`, ConGolog `conc`), not golog++'s "
            "prioritised concurrency (`pconc`)");
      }
      return block_of(StmtKind::concurrent, where);
    }
    if (w == "pick") {
      next();
      auto s = std::make_unique<Stmt>();
      s->kind = StmtKind::pick;
      s->where = where;
      expect_punct("(", "after `pick`");
      if (is_word() && (is_punct(")", 1) || is_punct(",", 1) || is_punct("(", 1)))
        throw SyntaxError{peek().where,
                          "expected `pick (T x) statement`: `pick` starts a pick statement; to run an "
                          "action named `pick`, write `start(pick(..)); end(pick(..));`"};
      Param p;
      p.type = name("a domain name in `pick (T x)`");
      p.name = name("a variable name in `pick (T x)`");
      s->variable = std::move(p);
      if (is_word("in")) {
        next();
        expect_punct("{", "after `in`");
        std::vector<Name> objects;
        objects.push_back(name("an object name"));
        while (is_punct(",")) {
          next();
          objects.push_back(name("an object name"));
        }
        expect_punct("}", "to close the objects of `in`");
        s->in = std::move(objects);
      }
      expect_punct(")", "to close `pick (T x ...)`");
      if (!noted_pick_) {
        noted_pick_ = true;
        diagnostics_.note(
            where,
            "`pick` chooses nondeterministically among all objects (the paper's pi; the choice is "
            "left to synthesis), not golog++'s decision-theoretic `pickBest`");
      }
      s->body.push_back(statement());
      return s;
    }
    if (w == "star") {
      next();
      auto s = std::make_unique<Stmt>();
      s->kind = StmtKind::star;
      s->where = where;
      s->body.push_back(statement());
      return s;
    }
    if (w == "while" || w == "if") {
      next();
      auto s = std::make_unique<Stmt>();
      s->kind = w == "while" ? StmtKind::while_loop : StmtKind::if_then;
      s->where = where;
      expect_punct("(", "after `" + w + "`");
      s->condition = formula();
      expect_punct(")", "to close the condition of `" + w + "`");
      s->body.push_back(statement());
      if (s->kind == StmtKind::if_then && is_word("else")) {
        next();
        s->body.push_back(statement());
      }
      return s;
    }
    if (w == "test") {
      next();
      auto s = std::make_unique<Stmt>();
      s->kind = StmtKind::test;
      s->where = where;
      expect_punct("(", "after `test`");
      s->condition = formula();
      expect_punct(")", "to close `test(...)`");
      end_statement("after `test(...)`");
      return s;
    }
    if ((w == "start" || w == "end") && is_punct("(", 1)) {
      next();
      next();
      auto s = std::make_unique<Stmt>();
      s->kind = w == "start" ? StmtKind::start : StmtKind::end;
      s->where = where;
      s->callee = name("an action name");
      s->args = call_args("the action's arguments");
      expect_punct(")", "to close `" + w + "(...)`");
      end_statement("after `" + w + "(...)`");
      return s;
    }
    if (w == "else") throw SyntaxError{where, "`else` without `if`"};
    auto s = std::make_unique<Stmt>();
    s->kind = StmtKind::call;
    s->where = where;
    s->callee = name("a statement");
    if (!is_punct("("))
      fail("`(` after `" + w + "` (an action or procedure call is written `" + w + "(...);`)");
    s->args = call_args("the call's arguments");
    if (is_punct("="))
      throw SyntaxError{peek().where, "assignments `" + w +
                                          "(..) = ...;` are not supported in programs: fluents change "
                                          "only through action effects"};
    end_statement("after the call `" + w + "(...)`");
    return s;
  }

  // ---------------------------------------------------------------- formulas
  ExprPtr make(ExprKind kind, const Loc& where) {
    auto e = std::make_unique<Expr>();
    e->kind = kind;
    e->where = where;
    return e;
  }
  ExprPtr binary(ExprKind kind, ExprPtr lhs, ExprPtr rhs) {
    auto e = make(kind, lhs->where);
    e->children.push_back(std::move(lhs));
    e->children.push_back(std::move(rhs));
    return e;
  }

  // Precedence as in golog++: `->`, `==`, `!=` (right-associative) < `|` < `&` < `!`.
  ExprPtr formula() {
    DepthGuard guard(*this);
    ExprPtr lhs = disjunction();
    if (is_punct("->") || is_punct("==") || is_punct("!=")) {
      const ExprKind kind = is_punct("->")   ? ExprKind::implication
                            : is_punct("==") ? ExprKind::equivalence
                                             : ExprKind::antivalence;
      next();
      ExprPtr rhs = formula();
      return binary(kind, std::move(lhs), std::move(rhs));
    }
    reject_comparison();
    return lhs;
  }
  void reject_comparison() {
    if (is_punct("<") || is_punct("<=") || is_punct(">") || is_punct(">="))
      throw SyntaxError{peek().where,
                        "numeric comparisons are not supported: only bool fluents over symbol domains"};
    if (is_punct("+") || is_punct("-") || is_punct("*") || is_punct("/"))
      throw SyntaxError{peek().where, "arithmetic is not supported: only bool fluents over symbol domains"};
  }
  ExprPtr disjunction() {
    ExprPtr lhs = conjunction();
    while (is_punct("|")) {
      next();
      lhs = binary(ExprKind::disjunction, std::move(lhs), conjunction());
    }
    return lhs;
  }
  ExprPtr conjunction() {
    ExprPtr lhs = unary();
    while (is_punct("&")) {
      next();
      lhs = binary(ExprKind::conjunction, std::move(lhs), unary());
    }
    return lhs;
  }
  ExprPtr unary() {
    DepthGuard guard(*this);
    if (is_punct("!")) {
      Loc where = next().where;
      auto e = make(ExprKind::negation, where);
      e->children.push_back(unary());
      return e;
    }
    if ((is_word("exists") || is_word("forall")) && is_punct("(", 1)) {
      const Token& q = next();
      auto e = make(q.text == "exists" ? ExprKind::exists : ExprKind::forall, q.where);
      next();  // (
      Param p;
      p.type = name("a domain name in `" + q.text + " (T x)`");
      p.name = name("a variable name in `" + q.text + " (T x)`");
      expect_punct(")", "to close `" + q.text + " (T x)`");
      e->bound = std::move(p);
      // The body is a whole formula and extends as far right as possible (as in golog++).
      e->children.push_back(formula());
      return e;
    }
    return primary();
  }
  ExprPtr primary() {
    const Token& t = peek();
    if (t.kind == TokenKind::punctuation && t.text == "(") {
      next();
      ExprPtr e = formula();
      expect_punct(")", "to close the parenthesis");
      return e;
    }
    if (t.kind == TokenKind::number || t.kind == TokenKind::string)
      throw SyntaxError{t.where, "expected a formula, found " + describe(t) +
                                     " (number and string values are not supported: only bool fluents)"};
    if (t.kind != TokenKind::word) fail("a formula");
    if (t.text == "true" || t.text == "false") {
      next();
      return make(t.text == "true" ? ExprKind::truth : ExprKind::falsity, t.where);
    }
    if (t.text == "Perf" && is_punct("(", 1)) {
      next();
      next();
      auto e = make(ExprKind::perf, t.where);
      e->name = name("an action in `Perf(a(..))`");
      e->args = call_args("the action's arguments");
      expect_punct(")", "to close `Perf(...)`");
      return e;
    }
    Name n{t.text, t.where};
    next();
    if (is_punct("(")) {
      auto e = make(ExprKind::call, n.where);
      e->name = n;
      e->args = call_args("the arguments of `" + n.text + "`");
      return e;
    }
    // A bare name: an object or variable compared with another one, or a nullary fluent.
    if ((is_punct("==") || is_punct("!=")) && is_word(1) && !is_punct("(", 2) && !is_word("true", 1) &&
        !is_word("false", 1) && !is_word("Perf", 1) && !is_word("exists", 1) && !is_word("forall", 1)) {
      bool eq = next().text == "==";
      auto e = make(eq ? ExprKind::term_eq : ExprKind::term_neq, n.where);
      e->args.push_back(n);
      e->args.push_back(name("an object or a variable"));
      return e;
    }
    auto e = make(ExprKind::name, n.where);
    e->name = n;
    return e;
  }

  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  models::Diagnostics& diagnostics_;
  File result_;
  bool noted_concurrent_ = false;
  bool noted_pick_ = false;
};

}  // namespace

syntax::File parse(std::string_view text, const std::string& file, models::Diagnostics& diagnostics) {
  models::Diagnostics lexical;
  std::vector<Token> tokens = lex(text, file, lexical);
  diagnostics.merge(lexical);
  if (lexical.has_errors()) {
    syntax::File empty;
    empty.file = file;
    return empty;
  }
  return Parser(std::move(tokens), file, diagnostics).run();
}

}  // namespace gotiga::golog
