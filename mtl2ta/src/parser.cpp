// Recursive-descent parser for .mtl files. Precedence, lowest first:
// `<->`, `->` (right), `|`, `&`, `U`/`S` (right), prefix `! G F Y O H`,
// quantifiers (their body extends as far right as possible).
#include "gotiga/mtl2ta/parser.hpp"

#include <cctype>
#include <set>

#include "gotiga/models/file_io.hpp"
#include "gotiga/models/limits.hpp"
#include "gotiga/models/nesting.hpp"

namespace gotiga::mtl2ta {

namespace {

using models::SourceLocation;

enum class Tok { ident, number, rational, braced, punct, newline, end };

struct Token {
  Tok kind = Tok::end;
  std::string text;
  SourceLocation where;
};

class Lexer {
 public:
  Lexer(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {}

  std::vector<Token> run() {
    std::vector<Token> out;
    int depth = 0;
    while (true) {
      skip_blanks();
      Token t;
      t.where = here();
      if (pos_ >= text_.size()) {
        t.kind = Tok::end;
        out.push_back(t);
        return out;
      }
      char c = text_[pos_];
      if (c == '\n') {
        advance();
        if (depth == 0) {
          t.kind = Tok::newline;
          out.push_back(t);
        }
        continue;
      }
      if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
        t.kind = Tok::ident;
        while (pos_ < text_.size() &&
               (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_'))
          t.text += advance();
      } else if (std::isdigit(static_cast<unsigned char>(c))) {
        t.kind = Tok::number;
        while (pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_])))
          t.text += advance();
        if (pos_ + 1 < text_.size() && (text_[pos_] == '.' || text_[pos_] == '/') &&
            std::isdigit(static_cast<unsigned char>(text_[pos_ + 1]))) {
          t.kind = Tok::rational;
          t.text += advance();
          while (pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_])))
            t.text += advance();
        }
      } else if (c == '{') {
        advance();
        t.kind = Tok::braced;
        while (pos_ < text_.size() && text_[pos_] != '}') t.text += advance();
        if (pos_ >= text_.size())
          throw models::InputError(t.where, "expected '}' to close the UPPAAL expression");
        advance();
      } else {
        t.kind = Tok::punct;
        // The seed paper's (and many textbooks') arrows, which this syntax spells differently.
        if (text_.substr(pos_, 3) == "<=>")
          throw models::InputError(t.where, "`<=>` is not an operator here: write `<->` for equivalence");
        if (text_.substr(pos_, 2) == "=>")
          throw models::InputError(t.where, "`=>` is not an operator here: write `->` for implication");
        static const char* multi[] = {"<->", "->", "<=", ">=", "&&", "||", "!="};
        bool matched = false;
        for (const char* m : multi) {
          std::string_view mv(m);
          if (text_.substr(pos_, mv.size()) == mv) {
            for (std::size_t i = 0; i < mv.size(); ++i) advance();
            t.text = m;
            matched = true;
            break;
          }
        }
        if (!matched) {
          if (std::string_view("()[],;:!&|<>=").find(c) == std::string_view::npos)
            throw models::InputError(t.where, std::string("unexpected character '") + c + "'");
          t.text = std::string(1, advance());
          if (c == '(' || c == '[') ++depth;
          if ((c == ')' || c == ']') && depth > 0) --depth;
        }
        if (t.text == "&&") t.text = "&";
        if (t.text == "||") t.text = "|";
      }
      out.push_back(t);
    }
  }

 private:
  SourceLocation here() const {
    SourceLocation l;
    l.file = file_;
    l.line = line_;
    l.column = column_;
    return l;
  }
  char advance() {
    char c = text_[pos_++];
    if (c == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    return c;
  }
  void skip_blanks() {
    while (pos_ < text_.size()) {
      char c = text_[pos_];
      if (c == ' ' || c == '\t' || c == '\r') {
        advance();
      } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
        while (pos_ < text_.size() && text_[pos_] != '\n') advance();
      } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*') {
        advance();
        advance();
        while (pos_ + 1 < text_.size() && !(text_[pos_] == '*' && text_[pos_ + 1] == '/')) advance();
        if (pos_ + 1 < text_.size()) {
          advance();
          advance();
        } else {
          pos_ = text_.size();
        }
      } else {
        break;
      }
    }
  }

  std::string_view text_;
  std::string file_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
};

std::string describe(const Token& t) {
  switch (t.kind) {
    case Tok::end:
      return "end of input";
    case Tok::newline:
      return "end of line";
    case Tok::braced:
      return "'{" + t.text + "}'";
    default:
      return "'" + t.text + "'";
  }
}

const std::set<std::string>& prefix_operators() {
  static const std::set<std::string> ops = {"G", "F", "Y", "O", "H"};
  return ops;
}
bool is_reserved(const std::string& s) {
  static const std::set<std::string> words = {"G", "F",    "U",     "S",      "Y",     "O",
                                              "H", "true", "false", "exists", "forall"};
  return words.count(s) > 0;
}

class Parser {
 public:
  explicit Parser(std::vector<Token> tokens) : toks_(std::move(tokens)) {}

  std::vector<Constraint> constraints(models::Diagnostics& diags) {
    std::vector<Constraint> out;
    std::set<std::string> names;
    int index = 0;
    while (true) {
      while (peek().kind == Tok::newline || is_punct(";")) ++pos_;
      if (peek().kind == Tok::end) break;
      ++index;
      try {
        Constraint c;
        c.where = peek().where;
        if (peek().kind == Tok::ident && peek(1).kind == Tok::punct && peek(1).text == ":") {
          if (is_reserved(peek().text))
            throw models::InputError(peek().where,
                                     "'" + peek().text + "' is reserved and cannot name a constraint");
          c.name = peek().text;
          pos_ += 2;
        } else {
          c.name = "constraint_" + std::to_string(index);
        }
        c.formula = formula();
        if (peek().kind != Tok::end && peek().kind != Tok::newline && !is_punct(";"))
          fail("expected an operator, ';' or the end of the line after the formula, found " +
               describe(peek()));
        if (!names.insert(c.name).second)
          throw models::InputError(c.where, "constraint name '" + c.name + "' is used twice");
        out.push_back(std::move(c));
      } catch (const models::InputError& e) {
        for (const auto& d : e.diagnostics()) diags.add(d);
        // Recover: skip to the next constraint separator.
        while (peek().kind != Tok::end && peek().kind != Tok::newline && !is_punct(";")) ++pos_;
      }
    }
    return out;
  }

  FormulaPtr single() {
    skip_newlines();
    FormulaPtr f = formula();
    skip_newlines();
    if (peek().kind != Tok::end) fail("expected the end of the formula, found " + describe(peek()));
    return f;
  }

 private:
  const Token& peek(std::size_t ahead = 0) const {
    std::size_t i = std::min(pos_ + ahead, toks_.size() - 1);
    return toks_[i];
  }
  bool is_punct(const char* p, std::size_t ahead = 0) const {
    return peek(ahead).kind == Tok::punct && peek(ahead).text == p;
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw models::InputError(peek().where, message);
  }
  void expect(const char* p, const std::string& context) {
    if (!is_punct(p)) fail("expected '" + std::string(p) + "' " + context + ", found " + describe(peek()));
    ++pos_;
  }
  void skip_newlines() {
    while (peek().kind == Tok::newline) ++pos_;
  }
  // A binary operator may start the next line: look past newlines for it.
  bool binary_ahead(const char* op) {
    std::size_t i = 0;
    while (peek(i).kind == Tok::newline) ++i;
    bool match = (peek(i).kind == Tok::punct || peek(i).kind == Tok::ident) && peek(i).text == op;
    if (match) pos_ += i;
    return match;
  }

  FormulaPtr formula() { return equivalence(); }

  // Nesting (models/nesting.hpp): each recursive parse of an operand is one
  // level deeper; the chains of & | <-> are loops.
  class Nest {
   public:
    explicit Nest(Parser& p) : parser_(p) {
      if (parser_.depth_ >= models::max_nesting_depth)
        parser_.fail(models::nesting_too_deep_message("parentheses, operators and terms"));
      ++parser_.depth_;
    }
    ~Nest() { --parser_.depth_; }
    Nest(const Nest&) = delete;
    Nest& operator=(const Nest&) = delete;

   private:
    Parser& parser_;
  };

  // A left-associative chain `x op x op ...` of operands parsed by `operand`.
  template <class Operand>
  FormulaPtr chain(Op op, const char* symbol, Operand operand) {
    std::vector<FormulaPtr> operands{operand()};
    std::vector<SourceLocation> joints;
    while (binary_ahead(symbol)) {
      joints.push_back(peek().where);
      ++pos_;
      skip_newlines();
      operands.push_back(operand());
    }
    return make_junction(op, std::move(operands), std::move(joints));
  }

  FormulaPtr equivalence() {
    return chain(Op::equivalence, "<->", [this] { return implication(); });
  }
  FormulaPtr implication() {
    FormulaPtr lhs = disjunction();
    if (binary_ahead("->")) {
      SourceLocation w = peek().where;
      ++pos_;
      skip_newlines();
      Nest level(*this);
      return make_binary(Op::implication, lhs, implication(), {}, w);
    }
    return lhs;
  }
  FormulaPtr disjunction() {
    return chain(Op::disjunction, "|", [this] { return conjunction(); });
  }
  FormulaPtr conjunction() {
    return chain(Op::conjunction, "&", [this] { return binary_temporal(); });
  }
  FormulaPtr binary_temporal() {
    FormulaPtr lhs = unary();
    for (const char* op : {"U", "S"}) {
      if (binary_ahead(op)) {
        SourceLocation w = peek().where;
        ++pos_;
        Interval iv = interval_opt();
        skip_newlines();
        Nest level(*this);
        return make_binary(std::string(op) == "U" ? Op::until : Op::since, lhs, binary_temporal(), iv, w);
      }
    }
    return lhs;
  }

  FormulaPtr unary() {
    Nest level(*this);
    skip_newlines();
    const Token& t = peek();
    if (is_punct("!")) {
      ++pos_;
      return make_unary(Op::negation, unary(), {}, t.where);
    }
    if (t.kind == Tok::ident && prefix_operators().count(t.text)) {
      SourceLocation w = t.where;
      char c = t.text[0];
      ++pos_;
      Interval iv = interval_opt();
      Op op = c == 'G'   ? Op::globally
              : c == 'F' ? Op::eventually
              : c == 'Y' ? Op::previous
              : c == 'O' ? Op::once
                         : Op::historically;
      return make_unary(op, unary(), iv, w);
    }
    if (t.kind == Tok::ident && (t.text == "exists" || t.text == "forall")) {
      SourceLocation w = t.where;
      Op op = t.text == "exists" ? Op::exists : Op::forall;
      ++pos_;
      expect("(", "after '" + std::string(op == Op::exists ? "exists" : "forall") +
                      "' (as in exists (Domain x) φ)");
      if (peek().kind != Tok::ident) fail("expected a domain name, found " + describe(peek()));
      std::string domain = peek().text;
      ++pos_;
      if (peek().kind != Tok::ident || is_reserved(peek().text))
        fail("expected a variable name after the domain '" + domain + "', found " + describe(peek()));
      std::string var = peek().text;
      ++pos_;
      expect(")", "after the quantified variable");
      auto f = std::make_shared<Formula>();
      f->op = op;
      f->domain = domain;
      f->variable = var;
      f->where = w;
      f->operands = {formula()};
      return f;
    }
    return primary();
  }

  FormulaPtr primary() {
    const Token& t = peek();
    if (t.kind == Tok::punct && t.text == "(") {
      ++pos_;
      FormulaPtr f = formula();
      skip_newlines();
      expect(")",
             "to close '(' opened at " + std::to_string(t.where.line) + ":" + std::to_string(t.where.column));
      return f;
    }
    if (t.kind == Tok::braced) {
      ++pos_;
      Atom a;
      a.kind = AtomKind::expression;
      std::string s = t.text;
      auto b = s.find_first_not_of(" \t\r\n");
      auto e = s.find_last_not_of(" \t\r\n");
      a.text = b == std::string::npos ? "" : s.substr(b, e - b + 1);
      a.where = t.where;
      a.text_where = b == std::string::npos ? t.where : t.where.advanced("{" + s, b + 1);
      if (a.text.empty())
        throw models::InputError(t.where, "expected a UPPAAL expression between '{' and '}'");
      return make_atom(std::move(a));
    }
    if (t.kind == Tok::ident) {
      if (t.text == "true" || t.text == "false") {
        ++pos_;
        return make_constant(t.text == "true", t.where);
      }
      if (is_reserved(t.text)) fail("expected an operand, found the operator '" + t.text + "'");
      Atom a;
      a.where = t.where;
      Term term = parse_term();
      a.name = term.name;
      a.args = std::move(term.args);
      return make_atom(std::move(a));
    }
    fail("expected an atom, '(', '!', a temporal operator or a quantifier, found " + describe(t));
  }

  Term parse_term() {
    Nest level(*this);
    Term term;
    term.where = peek().where;
    if (peek().kind != Tok::ident || is_reserved(peek().text))
      fail("expected a name (object, variable or action), found " + describe(peek()));
    term.name = peek().text;
    ++pos_;
    if (is_punct("(")) {
      ++pos_;
      if (is_punct(")")) fail("expected an argument, found ')' (write nullary atoms without parentheses)");
      while (true) {
        term.args.push_back(parse_term());
        if (is_punct(",")) {
          ++pos_;
          continue;
        }
        expect(")", "or ',' in the argument list of '" + term.name + "'");
        break;
      }
    }
    return term;
  }

  std::int64_t bound(const char* what) {
    const Token& t = peek();
    if (t.kind == Tok::rational)
      fail("the time bound " + t.text +
           " is not an integer: bounds are non-negative integers in UPPAAL's time base (scale the "
           "constants of the whole model instead)");
    if (t.kind != Tok::number)
      fail(std::string("expected ") + what + " (a non-negative integer), found " + describe(t));
    // Observers compare clocks with the bounds: larger ones are beyond the zones' range.
    if (t.text.size() > 15 || std::stoll(t.text) > models::max_clock_constant)
      fail("the time bound " + t.text + " is too large: clock constants are at most " +
           std::to_string(models::max_clock_constant) + " (the range of gotiga's clock zones)");
    ++pos_;
    return std::stoll(t.text);
  }

  // [a,b] [a,b) (a,b] (a,b) [a,inf) and <=c <c >=c >c =c; absent: [0,inf).
  Interval interval_opt() {
    Interval iv;
    SourceLocation w = peek().where;
    if (is_punct("[") || (is_punct("(") && (peek(1).kind == Tok::number || peek(1).kind == Tok::rational) &&
                          peek(2).kind == Tok::punct && peek(2).text == ",")) {
      iv.lower_open = peek().text == "(";
      ++pos_;
      iv.lower = bound("the lower end of the interval");
      expect(",", "between the ends of the interval");
      if (peek().kind == Tok::ident && peek().text == "inf") {
        ++pos_;
        iv.upper.reset();
        if (!is_punct(")"))
          fail("expected ')' after 'inf' (an infinite end is open), found " + describe(peek()));
        ++pos_;
        iv.upper_open = true;
      } else {
        iv.upper = bound("the upper end of the interval or 'inf'");
        if (is_punct("]")) {
          iv.upper_open = false;
        } else if (is_punct(")")) {
          iv.upper_open = true;
        } else {
          fail("expected ']' or ')' to close the interval, found " + describe(peek()));
        }
        ++pos_;
      }
    } else if (is_punct("<=") || is_punct("<") || is_punct(">=") || is_punct(">") || is_punct("=")) {
      // [<=c] is [0,c], [<c] is [0,c), [>=c] is [c,inf), [>c] is (c,inf), [=c] is [c,c].
      const bool exactly = is_punct("="), at_most = is_punct("<=") || is_punct("<");
      const bool strict = is_punct("<") || is_punct(">");
      ++pos_;
      std::int64_t c = bound("a time bound");
      if (exactly)
        iv = {c, false, c, false};
      else if (at_most)
        iv = {0, false, c, strict};
      else
        iv = {c, strict, std::nullopt, true};
    } else {
      return iv;
    }
    if (iv.empty()) throw models::InputError(w, "the interval " + iv.to_string() + " is empty");
    return iv;
  }

  std::vector<Token> toks_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

std::vector<Constraint> parse_constraints(std::string_view text, const std::string& file_name,
                                          models::Diagnostics& diagnostics) {
  std::vector<Token> tokens;
  try {
    tokens = Lexer(text, file_name).run();
  } catch (const models::InputError& e) {
    for (const auto& d : e.diagnostics()) diagnostics.add(d);
    return {};
  }
  return Parser(std::move(tokens)).constraints(diagnostics);
}

std::vector<Constraint> parse_constraint_file(const std::string& path, models::Diagnostics& diagnostics) {
  std::string text;
  try {
    text = models::read_text_file(path);
  } catch (const models::InputError& e) {
    for (const auto& d : e.diagnostics()) diagnostics.add(d);
    return {};
  }
  const std::size_t errors = diagnostics.error_count();
  std::vector<Constraint> constraints = parse_constraints(text, path, diagnostics);
  if (constraints.empty() && diagnostics.error_count() == errors)
    diagnostics.warning(models::SourceLocation{path, 0, 0, {}},
                        "no constraint in this file: nothing is constrained");
  return constraints;
}

FormulaPtr parse_formula(std::string_view text, const std::string& file_name) {
  return Parser(Lexer(text, file_name).run()).single();
}

}  // namespace gotiga::mtl2ta
