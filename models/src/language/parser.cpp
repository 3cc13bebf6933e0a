#include "gotiga/models/language/parser.hpp"

#include <array>

#include "gotiga/models/language/lexer.hpp"
#include "gotiga/models/nesting.hpp"

namespace gotiga::models::language {

namespace {

struct ParseFailure {};

class Parser {
 public:
  Parser(const Text& text, const TypeNames& type_names, Diagnostics& diagnostics,
         TypeNames* new_types = nullptr)
      : source_(text.text),
        origin_(text.origin),
        types_(type_names),
        new_types_(new_types),
        diag_(diagnostics) {
    tokens_ = tokenize(source_, origin_, diagnostics);
  }

  bool at_end() const { return peek().kind == TokenKind::end; }

  // ---- declarations -------------------------------------------------------
  std::vector<Declaration> declarations(DeclarationContext context) {
    std::vector<Declaration> result;
    while (!at_end()) {
      std::size_t start = pos_;
      try {
        declaration(context, result);
      } catch (const ParseFailure&) {
        if (too_deep_) break;  // the rest of the text would only give follow-up errors
        recover();
      }
      if (pos_ == start) ++pos_;  // never loop on the same token
    }
    return result;
  }

  std::vector<ParameterSyntax> parameters_until_end() {
    std::vector<ParameterSyntax> result;
    if (at_end()) return result;
    try {
      result = parameter_list(TokenKind::end);
      if (!at_end()) fail("expected ',' or the end of the parameter list");
    } catch (const ParseFailure&) {
    }
    return result;
  }

  ExprShared single_expression() {
    if (at_end()) return nullptr;
    try {
      ExprPtr e = expression();
      if (!at_end()) fail("expected an operator or the end of the expression");
      return ExprShared(std::move(e));
    } catch (const ParseFailure&) {
      return nullptr;
    }
  }

  std::vector<ExprShared> expression_list() {
    std::vector<ExprShared> result;
    if (at_end()) return result;
    try {
      do {
        result.emplace_back(expression());
      } while (accept(","));
      if (!at_end()) fail("expected ',' or the end of the assignment list");
    } catch (const ParseFailure&) {
      result.clear();
      result.push_back(nullptr);  // marks the failure for the caller
    }
    return result;
  }

  std::optional<SyncSyntax> sync() {
    if (at_end()) return std::nullopt;
    try {
      SyncSyntax s;
      s.where = here();
      s.channel = ExprShared(postfix_expression());
      if (accept("!")) {
        s.direction = '!';
      } else if (accept("?")) {
        s.direction = '?';
      } else if (!at_end()) {
        fail("expected '!' or '?' after the channel");
      }
      if (!at_end()) fail("expected the end of the synchronisation after '!' or '?'");
      return s;
    } catch (const ParseFailure&) {
      return std::nullopt;
    }
  }

  std::vector<SelectSyntax> selects() {
    std::vector<SelectSyntax> result;
    if (at_end()) return result;
    try {
      do {
        SelectSyntax s;
        s.where = here();
        s.name = identifier("a select variable name");
        expect(":", "':' after the select variable");
        s.type = type("a type (int[lo,hi] or a typedef) for the select variable");
        result.push_back(std::move(s));
      } while (accept(","));
      if (!at_end()) fail("expected ',' or the end of the select list");
    } catch (const ParseFailure&) {
    }
    return result;
  }

  QuerySyntax query() {
    QuerySyntax q;
    q.where = here();
    try {
      allow_deadlock_ = true;
      query_body(q);
    } catch (const ParseFailure&) {
      q.kind = QuerySyntaxKind::unsupported;
      q.refused_kind.clear();
      q.p = q.q = nullptr;
    }
    return q;
  }

 private:
  // ---- token helpers ------------------------------------------------------
  const Token& peek(std::size_t k = 0) const {
    std::size_t i = pos_ + k;
    return i < tokens_.size() ? tokens_[i] : tokens_.back();
  }
  const Token& next() {
    const Token& t = peek();
    if (pos_ + 1 < tokens_.size()) ++pos_;
    return t;
  }
  bool at(std::string_view s) const { return peek().is(s); }
  bool accept(std::string_view s) {
    if (!at(s)) return false;
    next();
    return true;
  }
  SourceLocation location_of(const Token& t) const {
    SourceLocation l = origin_;
    l.line = t.line;
    l.column = t.column;
    return l;
  }
  SourceLocation here() const { return location_of(peek()); }
  static std::string describe(const Token& t) {
    if (t.kind == TokenKind::end) return "the end of the text";
    return "'" + std::string(t.text) + "'";
  }
  [[noreturn]] void fail(const std::string& expected) {
    diag_.error(here(), expected + ", found " + describe(peek()));
    throw ParseFailure{};
  }
  void expect(std::string_view s, const std::string& what) {
    if (!accept(s)) fail("expected " + what);
  }
  std::string identifier(const std::string& what) {
    const Token& t = peek();
    if (t.kind != TokenKind::identifier) fail("expected " + what);
    if (is_reserved_word(t.text)) fail("expected " + what + " (keywords cannot be used as names)");
    next();
    return std::string(t.text);
  }
  // Skips to just after the next ';' at brace depth 0, or after a closing '}'
  // that ends the current block.
  void recover() {
    int depth = 0;
    while (!at_end()) {
      const Token& t = next();
      if (t.is("{")) ++depth;
      if (t.is("}")) {
        if (depth <= 1) return;
        --depth;
      }
      if (t.is(";") && depth == 0) return;
    }
  }
  bool is_type_name(std::string_view s) const {
    return types_.count(s) > 0 || (new_types_ && new_types_->count(s) > 0) || local_types_.count(s) > 0;
  }
  bool starts_type(std::size_t k = 0) const {
    const Token& t = peek(k);
    if (t.kind != TokenKind::identifier) return false;
    static constexpr std::array<std::string_view, 15> words = {
        "const", "meta", "urgent", "broadcast", "hybrid", "int",    "bool",   "clock",
        "chan",  "void", "double", "string",    "scalar", "struct", "typedef"};
    for (auto w : words)
      if (t.text == w) return true;
    return is_type_name(t.text);
  }

  // Nesting (models/nesting.hpp): every recursive parse of a child that is not
  // the left operand of an operator chain is one level deeper; so is every
  // postfix operator of a chain (`a[0][0]...`), whose base walkers recurse into.
  class Nest {
   public:
    explicit Nest(Parser& parser, int levels = 1) : parser_(parser) { deeper(levels); }
    ~Nest() { parser_.depth_ -= levels_; }
    Nest(const Nest&) = delete;
    Nest& operator=(const Nest&) = delete;
    void deeper(int levels = 1) {
      if (parser_.depth_ + levels > max_nesting_depth) {
        parser_.diag_.error(parser_.here(),
                            nesting_too_deep_message("parentheses, operators, initialisers or statements"));
        parser_.too_deep_ = true;
        throw ParseFailure{};
      }
      parser_.depth_ += levels;
      levels_ += levels;
    }

   private:
    Parser& parser_;
    int levels_ = 0;
  };
  template <class Parse>
  auto nested(Parse parse) {
    Nest level(*this);
    return parse();
  }

  // ---- types ----------------------------------------------------------------
  TypeSyntaxPtr type(const std::string& what) {
    Nest level(*this);
    auto t = std::make_shared<TypeSyntax>();
    t->where = here();
    for (;;) {
      if (accept("const"))
        t->is_const = true;
      else if (accept("meta"))
        t->is_meta = true;
      else if (accept("urgent"))
        t->is_urgent = true;
      else if (accept("broadcast"))
        t->is_broadcast = true;
      else if (accept("hybrid"))
        t->is_hybrid = true;
      else
        break;
    }
    const Token& b = peek();
    if (accept("int")) {
      t->base = TypeSyntax::Base::int_;
      if (accept("[")) {
        t->lower = ExprShared(expression());
        expect(",", "',' between the bounds of int[lo,hi]");
        t->upper = ExprShared(expression());
        expect("]", "']' after the upper bound of int[lo,hi]");
      }
    } else if (accept("bool")) {
      t->base = TypeSyntax::Base::bool_;
    } else if (accept("clock")) {
      t->base = TypeSyntax::Base::clock;
    } else if (accept("chan")) {
      t->base = TypeSyntax::Base::chan;
    } else if (accept("void")) {
      t->base = TypeSyntax::Base::void_;
    } else if (accept("double")) {
      t->base = TypeSyntax::Base::double_;
    } else if (accept("string")) {
      t->base = TypeSyntax::Base::string_;
    } else if (accept("scalar")) {
      t->base = TypeSyntax::Base::scalar;
      expect("[", "'[' after scalar");
      t->scalar_size = ExprShared(expression());
      expect("]", "']' after the size of scalar[n]");
    } else if (accept("struct")) {
      t->base = TypeSyntax::Base::struct_;
      expect("{", "'{' after struct");
      while (!accept("}")) {
        if (at_end()) fail("expected '}' to close the struct");
        TypeSyntaxPtr ft = type("a field type");
        do {
          FieldSyntax f;
          f.type = ft;
          f.where = here();
          f.name = identifier("a field name");
          f.dimensions = dimensions();
          t->fields.push_back(std::move(f));
        } while (accept(","));
        expect(";", "';' after a struct field");
      }
    } else if (b.kind == TokenKind::identifier && is_type_name(b.text)) {
      t->base = TypeSyntax::Base::named;
      t->name = std::string(b.text);
      next();
    } else if (t->is_urgent || t->is_broadcast) {
      fail("expected 'chan' after urgent/broadcast");
    } else {
      fail("expected " + what);
    }
    return t;
  }

  std::vector<ArrayDimension> dimensions() {
    std::vector<ArrayDimension> dims;
    Nest chain(*this, 0);
    while (at("[")) {
      chain.deeper();
      next();
      ArrayDimension d;
      if (starts_type()) {
        d.index_type = type("an array size or a range type");
      } else {
        d.size = ExprShared(expression());
      }
      expect("]", "']' after the array size");
      dims.push_back(std::move(d));
    }
    return dims;
  }

  Initialiser initialiser() {
    Nest level(*this);
    Initialiser init;
    init.where = here();
    if (accept("{")) {
      init.is_list = true;
      if (!at("}")) {
        do {
          if (at("}")) break;  // trailing comma
          Initialiser element;
          if (peek().kind == TokenKind::identifier && peek(1).is(":")) {
            std::string field = std::string(next().text);
            next();
            element = initialiser();
            element.field = field;
          } else {
            element = initialiser();
          }
          init.elements.push_back(std::move(element));
        } while (accept(","));
      }
      expect("}", "',' or '}' in the initialiser list");
    } else {
      init.expression = ExprShared(assignment_expression());
    }
    return init;
  }

  std::vector<ParameterSyntax> parameter_list(TokenKind /*terminator*/) {
    std::vector<ParameterSyntax> params;
    do {
      ParameterSyntax p;
      p.where = here();
      p.type = type("a parameter type");
      if (accept("&")) p.by_reference = true;
      p.name = identifier("a parameter name");
      p.dimensions = dimensions();
      params.push_back(std::move(p));
    } while (accept(","));
    return params;
  }

  void declaration(DeclarationContext context, std::vector<Declaration>& out) {
    const Token& t = peek();
    if (accept(";")) return;
    if (t.is("typedef")) {
      next();
      auto td = std::make_shared<TypedefSyntax>();
      td->where = here();
      td->type = type("a type after typedef");
      do {
        auto one = std::make_shared<TypedefSyntax>(*td);
        one->where = here();
        one->name = identifier("a name for the typedef");
        one->dimensions = dimensions();
        if (new_types_) new_types_->insert(one->name);
        Declaration d;
        d.kind = Declaration::Kind::typedef_;
        d.typedef_ = one;
        out.push_back(std::move(d));
      } while (accept(","));
      expect(";", "';' after the typedef");
      return;
    }
    if (t.is("chan") && peek(1).is("priority")) {
      auto cp = std::make_shared<ChannelPrioritySyntax>();
      cp->where = here();
      next();
      next();
      cp->levels.emplace_back();
      for (;;) {
        if (accept("default")) {
          cp->levels.back().push_back(nullptr);
        } else {
          cp->levels.back().emplace_back(postfix_expression());
        }
        if (accept(",")) continue;
        if (accept("<")) {
          cp->levels.emplace_back();
          continue;
        }
        break;
      }
      expect(";", "',', '<' or ';' in the channel priority declaration");
      Declaration d;
      d.kind = Declaration::Kind::channel_priority;
      d.channel_priority = cp;
      out.push_back(std::move(d));
      return;
    }
    if (t.kind == TokenKind::identifier && peek(1).is("{") &&
        (t.is("progress") || t.is("gantt") || t.is("before_update") || t.is("after_update"))) {
      auto v = std::make_shared<VerbatimSyntax>();
      v->where = here();
      v->kind = std::string(t.text);
      next();
      std::size_t begin = peek().offset;
      int depth = 0;
      std::size_t end = begin;
      for (;;) {
        if (at_end()) fail("expected '}' to close the " + v->kind + " block");
        const Token& x = next();
        if (x.is("{")) ++depth;
        if (x.is("}") && --depth == 0) {
          end = x.offset + 1;
          break;
        }
      }
      v->text = std::string(source_.substr(begin, end - begin));
      Declaration d;
      d.kind = Declaration::Kind::verbatim;
      d.verbatim = v;
      out.push_back(std::move(d));
      return;
    }
    if (t.is("import")) fail("expected a declaration ('import' of external functions is not supported)");
    if (context == DeclarationContext::system && t.is("system")) {
      auto s = std::make_shared<SystemLineSyntax>();
      s->where = here();
      s->begin = peek().offset;
      next();
      s->levels.emplace_back();
      for (;;) {
        SystemName n;
        n.where = here();
        n.name = identifier("a process or template name in the system line");
        s->levels.back().push_back(std::move(n));
        if (accept(",")) continue;
        if (accept("<")) {
          s->levels.emplace_back();
          continue;
        }
        break;
      }
      expect(";", "',', '<' or ';' in the system line");
      s->end = previous_end();
      Declaration d;
      d.kind = Declaration::Kind::system_line;
      d.system_line = s;
      out.push_back(std::move(d));
      return;
    }
    if (context == DeclarationContext::system && t.kind == TokenKind::identifier && !starts_type() &&
        (peek(1).is("=") || peek(1).is(":=") || peek(1).is("("))) {
      auto inst = std::make_shared<InstantiationSyntax>();
      inst->where = here();
      inst->begin = peek().offset;
      inst->name = identifier("a process name");
      if (accept("(")) {
        if (!at(")")) inst->parameters = parameter_list(TokenKind::punctuator);
        expect(")", "')' after the parameters of the instantiation");
      }
      if (!accept("=") && !accept(":=")) fail("expected '=' in the instantiation");
      inst->template_name = identifier("a template name");
      expect("(", "'(' after the template name");
      if (!at(")")) {
        do {
          inst->arguments.emplace_back(assignment_expression());
        } while (accept(","));
      }
      expect(")", "',' or ')' after the arguments");
      expect(";", "';' after the instantiation");
      inst->end = previous_end();
      Declaration d;
      d.kind = Declaration::Kind::instantiation;
      d.instantiation = inst;
      out.push_back(std::move(d));
      return;
    }
    if (!starts_type()) {
      if (t.kind == TokenKind::identifier && !is_reserved_word(t.text) &&
          peek(1).kind == TokenKind::identifier)
        fail("expected a declaration ('" + std::string(t.text) + "' is not a type)");
      fail("expected a declaration");
    }
    TypeSyntaxPtr ty = type("a type");
    SourceLocation name_where = here();
    std::string name = identifier("a name after the type");
    if (at("(")) {
      auto f = std::make_shared<FunctionSyntax>();
      f->where = name_where;
      f->return_type = ty;
      f->name = name;
      next();
      if (!at(")")) f->parameters = parameter_list(TokenKind::punctuator);
      expect(")", "',' or ')' after the function parameters");
      if (!at("{")) fail("expected '{' to start the body of function '" + name + "'");
      f->body = block();
      Declaration d;
      d.kind = Declaration::Kind::function;
      d.function = f;
      out.push_back(std::move(d));
      return;
    }
    Declaration d;
    d.kind = Declaration::Kind::variables;
    variable_declarators(ty, name, name_where, d.variables);
    out.push_back(std::move(d));
  }

  void variable_declarators(const TypeSyntaxPtr& ty, std::string first_name, SourceLocation first_where,
                            std::vector<VariableSyntax>& out) {
    bool first = true;
    do {
      VariableSyntax v;
      v.type = ty;
      if (first) {
        v.name = std::move(first_name);
        v.where = first_where;
        first = false;
      } else {
        v.where = here();
        v.name = identifier("a variable name");
      }
      v.dimensions = dimensions();
      if (accept("=") || accept(":=")) v.initialiser = initialiser();
      out.push_back(std::move(v));
    } while (accept(","));
    expect(";", "';' after the declaration of '" + out.back().name + "'");
  }

  // ---- statements -----------------------------------------------------------
  StatementPtr block() {
    Nest level(*this);
    auto s = std::make_shared<Statement>();
    s->kind = Statement::Kind::block;
    s->where = here();
    expect("{", "'{'");
    std::set<std::string, std::less<>> saved = local_types_;
    while (!accept("}")) {
      if (at_end()) fail("expected '}' to close the block");
      std::size_t start = pos_;
      try {
        s->body.push_back(statement_or_declaration());
      } catch (const ParseFailure&) {
        if (too_deep_) throw;
        recover_statement();
      }
      if (pos_ == start) ++pos_;
    }
    local_types_ = saved;
    return s;
  }
  void recover_statement() {
    int depth = 0;
    while (!at_end()) {
      if (at("}") && depth == 0) return;  // leave the block's '}' for the block
      const Token& t = next();
      if (t.is("{")) ++depth;
      if (t.is("}")) --depth;
      if (t.is(";") && depth == 0) return;
    }
  }
  StatementPtr statement_or_declaration() {
    if (starts_type() && !(peek().is("typedef"))) {
      auto s = std::make_shared<Statement>();
      s->kind = Statement::Kind::variables;
      s->where = here();
      TypeSyntaxPtr ty = type("a type");
      SourceLocation w = here();
      std::string name = identifier("a variable name");
      variable_declarators(ty, name, w, s->variables);
      return s;
    }
    if (at("typedef")) fail("expected a statement (local typedefs are not supported)");
    return statement();
  }
  StatementPtr statement() {
    Nest level(*this);
    auto s = std::make_shared<Statement>();
    s->where = here();
    if (at("{")) return block();
    if (accept(";")) {
      s->kind = Statement::Kind::empty;
      return s;
    }
    if (accept("if")) {
      s->kind = Statement::Kind::if_;
      expect("(", "'(' after if");
      s->expression = ExprShared(expression());
      expect(")", "')' after the condition");
      s->then_branch = statement();
      if (accept("else")) s->else_branch = statement();
      return s;
    }
    if (accept("while")) {
      s->kind = Statement::Kind::while_;
      expect("(", "'(' after while");
      s->expression = ExprShared(expression());
      expect(")", "')' after the condition");
      s->then_branch = statement();
      return s;
    }
    if (accept("do")) {
      s->kind = Statement::Kind::do_while;
      s->then_branch = statement();
      expect("while", "'while' after the body of do");
      expect("(", "'(' after while");
      s->expression = ExprShared(expression());
      expect(")", "')' after the condition");
      expect(";", "';' after do-while");
      return s;
    }
    if (accept("for")) {
      expect("(", "'(' after for");
      if (peek().kind == TokenKind::identifier && peek(1).is(":")) {
        s->kind = Statement::Kind::ranged_for;
        s->variable = identifier("a loop variable");
        next();
        s->range = type("a range type after ':'");
        expect(")", "')' after the range of the for loop");
        s->then_branch = statement();
        return s;
      }
      s->kind = Statement::Kind::for_;
      if (!at(";")) s->init = ExprShared(comma_expression());
      expect(";", "';' after the initialisation of the for loop");
      if (!at(";")) s->expression = ExprShared(expression());
      expect(";", "';' after the condition of the for loop");
      if (!at(")")) s->step = ExprShared(comma_expression());
      expect(")", "')' after the step of the for loop");
      s->then_branch = statement();
      return s;
    }
    if (accept("return")) {
      s->kind = Statement::Kind::return_;
      if (!at(";")) s->expression = ExprShared(expression());
      expect(";", "';' after return");
      return s;
    }
    if (accept("break")) {
      s->kind = Statement::Kind::break_;
      expect(";", "';' after break");
      return s;
    }
    if (accept("continue")) {
      s->kind = Statement::Kind::continue_;
      expect(";", "';' after continue");
      return s;
    }
    if (accept("assert")) {
      s->kind = Statement::Kind::assert_;
      s->expression = ExprShared(expression());
      expect(";", "';' after assert");
      return s;
    }
    s->kind = Statement::Kind::expression;
    s->expression = ExprShared(comma_expression());
    expect(";", "';' after the expression statement");
    return s;
  }

  // ---- expressions -----------------------------------------------------------
  ExprPtr make(ExprKind kind, const Token& at_token) {
    auto e = std::make_unique<Expr>();
    e->kind = kind;
    e->where = location_of(at_token);
    e->begin = at_token.offset;
    e->end = at_token.offset + at_token.text.size();
    return e;
  }
  ExprPtr binary(const Token& op, Operator kind, ExprPtr a, ExprPtr b) {
    auto e = make(ExprKind::binary, op);
    e->op = kind;
    e->begin = a->begin;
    e->end = b->end;
    e->operands.reserve(2);  // one allocation, not a second to grow
    e->operands.push_back(std::move(a));
    e->operands.push_back(std::move(b));
    return e;
  }
  void close(Expr& e) { e.end = std::max(e.end, previous_end()); }
  std::size_t previous_end() const {
    if (pos_ == 0) return 0;
    const Token& t = tokens_[pos_ - 1];
    return t.offset + t.text.size();
  }

  ExprPtr comma_expression() {
    ExprPtr e = expression();
    while (at(",")) {
      const Token& op = next();
      e = binary(op, Operator::comma, std::move(e), nested([&] { return expression(); }));
    }
    return e;
  }

  // Lowest level: imply, or, and, not (the word operators bind more loosely
  // than assignment, as in UPPAAL).
  ExprPtr expression() { return imply_expression(); }
  ExprPtr imply_expression() {
    ExprPtr e = or_word_expression();
    if (at("imply")) {
      const Token& op = next();
      e = binary(op, Operator::imply, std::move(e), nested([&] { return imply_expression(); }));
    }
    return e;
  }
  ExprPtr or_word_expression() {
    ExprPtr e = and_word_expression();
    while (at("or")) {
      const Token& op = next();
      e = binary(op, Operator::logical_or, std::move(e), nested([&] { return and_word_expression(); }));
    }
    return e;
  }
  ExprPtr and_word_expression() {
    ExprPtr e = not_word_expression();
    while (at("and")) {
      const Token& op = next();
      e = binary(op, Operator::logical_and, std::move(e), nested([&] { return not_word_expression(); }));
    }
    return e;
  }
  ExprPtr not_word_expression() {
    if (at("not")) {
      const Token& op = next();
      auto e = make(ExprKind::unary, op);
      e->op = Operator::logical_not;
      e->operands.push_back(nested([&] { return not_word_expression(); }));
      close(*e);
      return e;
    }
    return assignment_expression();
  }
  ExprPtr assignment_expression() {
    ExprPtr lhs = ternary_expression();
    static constexpr std::array<Operator, 11> ops = {Operator::assign,
                                                     Operator::add_assign,
                                                     Operator::subtract_assign,
                                                     Operator::multiply_assign,
                                                     Operator::divide_assign,
                                                     Operator::modulo_assign,
                                                     Operator::and_assign,
                                                     Operator::or_assign,
                                                     Operator::xor_assign,
                                                     Operator::shift_left_assign,
                                                     Operator::shift_right_assign};
    for (Operator o : ops) {
      if (at(spelling(o)) || (o == Operator::assign && at(":="))) {
        const Token& op = next();
        auto e = make(ExprKind::assignment, op);
        e->op = o;
        e->begin = lhs->begin;
        e->operands.reserve(2);
        e->operands.push_back(std::move(lhs));
        e->operands.push_back(nested([&] { return assignment_expression(); }));
        close(*e);
        return e;
      }
    }
    return lhs;
  }
  ExprPtr ternary_expression() {
    ExprPtr c = binary_level(0);
    if (at("?")) {
      const Token& op = next();
      auto e = make(ExprKind::ternary, op);
      e->begin = c->begin;
      e->operands.reserve(3);
      e->operands.push_back(std::move(c));
      e->operands.push_back(nested([&] { return assignment_expression(); }));
      expect(":", "':' in the conditional expression");
      e->operands.push_back(nested([&] { return assignment_expression(); }));
      close(*e);
      return e;
    }
    return c;
  }
  // C precedence, loosest first. Precedence climbing: one frame per nested
  // operand, not one per precedence level (eleven frames for every operand
  // overflowed a sanitizer build's stack within the nesting limit).
  ExprPtr binary_level(int min_level) {
    static const std::vector<std::vector<Operator>> levels = {
        {Operator::logical_or},
        {Operator::logical_and},
        {Operator::bit_or},
        {Operator::bit_xor},
        {Operator::bit_and},
        {Operator::equal, Operator::not_equal},
        {Operator::less, Operator::less_equal, Operator::greater_equal, Operator::greater},
        {Operator::minimum, Operator::maximum},
        {Operator::shift_left, Operator::shift_right},
        {Operator::add, Operator::subtract},
        {Operator::multiply, Operator::divide, Operator::modulo}};
    ExprPtr e = unary_expression();
    for (;;) {
      // Every binary operator of `levels` is a punctuator: skip the table for
      // the identifiers, numbers and ends that follow most operands.
      if (peek().kind != TokenKind::punctuator) return e;
      int level = -1;
      Operator kind = Operator::none;
      for (int l = static_cast<int>(levels.size()) - 1; l >= min_level && level < 0; --l)
        for (Operator o : levels[static_cast<std::size_t>(l)])
          if (at(spelling(o))) {
            level = l;
            kind = o;
            break;
          }
      if (level < 0) return e;
      const Token& op = next();
      // The right operand binds tighter than `level`: left associative.
      e = binary(op, kind, std::move(e), nested([&] { return binary_level(level + 1); }));
    }
  }
  ExprPtr unary_expression() {
    const Token& t = peek();
    if (t.is("-") || t.is("+") || t.is("!") || t.is("~")) {
      next();
      auto e = make(ExprKind::unary, t);
      e->op = t.is("-")   ? Operator::negate
              : t.is("+") ? Operator::unary_plus
              : t.is("!") ? Operator::logical_not
                          : Operator::bit_not;
      e->operands.push_back(nested([&] { return unary_expression(); }));
      close(*e);
      return e;
    }
    if (t.is("++") || t.is("--")) {
      next();
      auto e = make(ExprKind::increment, t);
      e->op = t.is("++") ? Operator::increment : Operator::decrement;
      e->postfix = false;
      e->operands.push_back(nested([&] { return unary_expression(); }));
      close(*e);
      return e;
    }
    if (t.is("not")) return not_word_expression();
    return postfix_expression();
  }
  ExprPtr postfix_expression() {
    ExprPtr e = primary_expression();
    Nest chain(*this, 0);
    for (;;) {
      const Token& t = peek();
      if (t.is("[") || t.is("(") || t.is(".") || t.is("++") || t.is("--") || t.is("'")) chain.deeper();
      if (t.is("[")) {
        next();
        auto x = make(ExprKind::index, t);
        x->begin = e->begin;
        x->operands.reserve(2);
        x->operands.push_back(std::move(e));
        x->operands.push_back(nested([&] { return expression(); }));
        expect("]", "']' after the index");
        close(*x);
        e = std::move(x);
      } else if (t.is("(")) {
        next();
        auto x = make(ExprKind::call, t);
        x->begin = e->begin;
        x->operands.push_back(std::move(e));
        if (!at(")")) {
          do {
            x->operands.push_back(nested([&] { return expression(); }));
          } while (accept(","));
        }
        expect(")", "',' or ')' after the arguments");
        close(*x);
        e = std::move(x);
      } else if (t.is(".")) {
        next();
        auto x = make(ExprKind::member, t);
        x->begin = e->begin;
        const Token& n = peek();
        // Any word, keywords included: locations of old models may be named like keywords.
        if (n.kind != TokenKind::identifier) fail("expected a field, variable or location name after '.'");
        next();
        x->name = std::string(n.text);
        x->operands.push_back(std::move(e));
        close(*x);
        e = std::move(x);
      } else if (t.is("++") || t.is("--")) {
        next();
        auto x = make(ExprKind::increment, t);
        x->op = t.is("++") ? Operator::increment : Operator::decrement;
        x->postfix = true;
        x->begin = e->begin;
        x->operands.push_back(std::move(e));
        close(*x);
        e = std::move(x);
      } else if (t.is("'")) {
        next();
        auto x = make(ExprKind::prime, t);
        x->begin = e->begin;
        x->operands.push_back(std::move(e));
        close(*x);
        e = std::move(x);
      } else {
        return e;
      }
    }
  }
  ExprPtr primary_expression() {
    const Token& t = peek();
    if (t.kind == TokenKind::integer) {
      next();
      auto e = make(ExprKind::integer, t);
      e->value = t.value;
      return e;
    }
    if (t.kind == TokenKind::real) {
      next();
      auto e = make(ExprKind::real, t);
      e->name = std::string(t.text);
      return e;
    }
    if (t.kind == TokenKind::string) {
      next();
      auto e = make(ExprKind::string, t);
      e->name = std::string(t.text);
      return e;
    }
    if (t.is("(")) {
      const std::size_t open = t.offset;
      Nest level(*this);  // at the parenthesis
      next();
      ExprPtr e = expression();
      expect(")", "')'");
      // The span takes in the parentheses, so that an enclosing expression's text stays balanced.
      e->begin = open;
      close(*e);
      return e;
    }
    if (t.is("true") || t.is("false")) {
      next();
      auto e = make(ExprKind::boolean, t);
      e->value = t.is("true") ? 1 : 0;
      return e;
    }
    if (t.is("forall") || t.is("exists") || t.is("sum")) {
      next();
      auto e = make(ExprKind::quantifier, t);
      e->op = t.is("forall") ? Operator::forall : t.is("exists") ? Operator::exists : Operator::sum;
      expect("(", "'(' after " + std::string(t.text));
      e->name = identifier("a bound variable name");
      expect(":", "':' after the bound variable");
      e->bound_type = type("a range type");
      expect(")", "')' after the range");
      e->operands.push_back(nested([&] { return expression(); }));
      close(*e);
      return e;
    }
    if (allow_deadlock_ && t.is("deadlock")) {
      next();
      return make(ExprKind::deadlock, t);
    }
    if (t.kind == TokenKind::identifier) {
      if (is_reserved_word(t.text))
        fail("expected an expression ('" + std::string(t.text) + "' is a keyword)");
      next();
      auto e = make(ExprKind::identifier, t);
      e->name = std::string(t.text);
      return e;
    }
    fail("expected an expression");
  }

  // ---- queries ------------------------------------------------------------------
  void refuse(QuerySyntax& q, std::string kind, std::string message = "") {
    q.kind = QuerySyntaxKind::unsupported;
    q.refused_kind = std::move(kind);
    q.refusal = std::move(message);
  }
  void query_body(QuerySyntax& q) {
    if (at_end()) fail("expected a query");
    const Token& t = peek();
    if (t.is("strategy")) return refuse(q, "strategy");
    if (t.is("saveStrategy") || t.is("loadStrategy")) return refuse(q, std::string(t.text));
    if (t.is("simulate") || t.is("sup") || t.is("inf") || t.is("bounds") || t.is("Pr") || t.is("minE") ||
        t.is("maxE") || t.is("minPr") || t.is("maxPr") || t.is("simulation") || t.is("refinement") ||
        t.is("specification") || t.is("consistency") || t.is("implementation"))
      return refuse(q, std::string(t.text));
    if (t.is("control_t")) return time_optimal_query(q);
    if (t.is("{"))
      return refuse(
          q, "{ ... } control:", "partial-observation queries ({o1, ...} control:) are not supported yet");
    if (t.is("control")) {
      next();
      expect(":", "':' after control");
      control_query(q);
      return;
    }
    if (t.is("E") && peek(1).is("<>")) {
      next();
      next();
      if (at("control")) return cooperative_query(q);
      q.kind = QuerySyntaxKind::E_reach;
      q.p = ExprShared(expression());
      return finish_query(q);
    }
    if (t.is("E") && peek(1).is("[") && peek(2).is("]")) {
      next(), next(), next();
      q.kind = QuerySyntaxKind::E_always;
      q.p = ExprShared(expression());
      return finish_query(q);
    }
    if (t.is("E") && peek(1).is("[")) return refuse(q, "E[...] (statistical expectation)");
    if (t.is("A") && peek(1).is("<>")) {
      next(), next();
      q.kind = QuerySyntaxKind::A_eventually;
      q.p = ExprShared(expression());
      return finish_query(q);
    }
    if (t.is("A") && peek(1).is("[") && peek(2).is("]")) {
      next(), next(), next();
      q.kind = QuerySyntaxKind::A_safety;
      q.p = ExprShared(expression());
      return finish_query(q);
    }
    if (t.is("A") && peek(1).is("[")) {
      // A[ p U q ] is TIGA-only: the caller refuses it without control:.
      next(), next();
      until_query(q, false);
      return;
    }
    ExprPtr p = expression();
    if (accept("-->")) {
      q.kind = QuerySyntaxKind::leads_to;
      q.p = ExprShared(std::move(p));
      q.q = ExprShared(expression());
      return finish_query(q);
    }
    if (at_end())
      fail("expected a query quantifier (E<>, A[], E[], A<>, '-->' or control:) before the formula");
    fail("expected '-->' or the end of the query");
  }
  void control_query(QuerySyntax& q) {
    if (at("A") && peek(1).is("<>")) {
      next(), next();
      q.kind = QuerySyntaxKind::control_reach;
      q.p = ExprShared(expression());
      return finish_query(q);
    }
    if (at("A") && peek(1).is("[") && peek(2).is("]")) {
      next(), next(), next();
      if (at("A") && peek(1).is("<>")) {  // control: A[] A<> q
        next(), next();
        q.kind = QuerySyntaxKind::control_buchi;
        q.q = ExprShared(expression());
        return finish_query(q);
      }
      if (const std::size_t split = buchi_conjunction(); split != 0) return buchi_with_stay(q, split);
      q.kind = QuerySyntaxKind::control_safety;
      q.p = ExprShared(expression());
      return finish_query(q);
    }
    if (at("A") && peek(1).is("[")) {
      next(), next();
      until_query(q, true);
      return;
    }
    if (at("E") && (peek(1).is("<>") || peek(1).is("["))) return refuse(q, "control: E<> / E[]");
    fail("expected A<>, A[] or A[ p U q ] / A[ p W q ] after control:");
  }
  // control_t*(u, g): A<> q, control_t*(u): ..., control_t*: ..., also with A[ p U q ].
  void time_optimal_query(QuerySyntax& q) {
    next();
    expect("*", "'*' after control_t");
    if (accept("(")) {
      q.time_bound = ExprShared(expression());
      if (accept(",")) q.time_heuristic = ExprShared(expression());
      expect(")", "')' to close control_t*(u, g)");
    }
    expect(":", "':' after control_t*");
    if (!(at("A") && (peek(1).is("<>") || (peek(1).is("[") && !peek(2).is("]")))))
      fail("expected A<> q or A[ p U q ] after control_t*: (time-optimal reachability)");
    control_query(q);
    if (q.kind == QuerySyntaxKind::control_weak_until)
      fail("expected A<> q or A[ p U q ] after control_t*: (A[ p W q ] is not a reachability objective)");
    if (q.kind == QuerySyntaxKind::control_reach) {
      q.q = std::move(q.p);
      q.p = nullptr;
    }
    if (q.kind == QuerySyntaxKind::control_reach || q.kind == QuerySyntaxKind::control_until)
      q.kind = QuerySyntaxKind::control_time_optimal;
  }
  // At "( p && A<> q )": the position of that '&&' (or 'and'), else 0.
  std::size_t buchi_conjunction() const {
    if (!at("(")) return 0;
    int depth = 0;
    for (std::size_t i = pos_; i + 2 < tokens_.size(); ++i) {
      const Token& t = tokens_[i];
      if (t.is("(") || t.is("[")) ++depth;
      if (t.is(")") || t.is("]")) {
        if (--depth == 0) return 0;
      }
      if (depth == 1 && (t.is("&&") || t.is("and")) && tokens_[i + 1].is("A") && tokens_[i + 2].is("<>"))
        return i;
    }
    return 0;
  }
  // control: A[] (p && A<> q), with the '&&' at `split`: p is parsed as if the
  // text ended there.
  void buchi_with_stay(QuerySyntax& q, std::size_t split) {
    next();  // '('
    const Token conjunction = tokens_[split];
    tokens_[split].kind = TokenKind::end;
    try {
      q.p = ExprShared(expression());
    } catch (const ParseFailure&) {
      tokens_[split] = conjunction;
      throw;
    }
    tokens_[split] = conjunction;
    if (pos_ != split) fail("expected '&&' before A<> in A[] (p && A<> q)");
    next(), next(), next();  // '&&' 'A' '<>'
    q.kind = QuerySyntaxKind::control_buchi;
    q.q = ExprShared(expression());
    expect(")", "')' to close A[] (p && A<> q)");
    finish_query(q);
  }
  static constexpr const char* cooperative_safety_refusal =
      "cooperative safety and Büchi queries (E<> control: A[] ..., E<> control: A[ p W q ]) are not "
      "supported "
      "yet";
  // E<> control: A<> q / A[ p U q ]: the environment helps the controller.
  void cooperative_query(QuerySyntax& q) {
    next();
    expect(":", "':' after control");
    if (at("A") && peek(1).is("[") && peek(2).is("]"))
      return refuse(q, "E<> control: A[]", cooperative_safety_refusal);
    control_query(q);
    if (q.kind == QuerySyntaxKind::control_reach)
      q.kind = QuerySyntaxKind::cooperative_reach;
    else if (q.kind == QuerySyntaxKind::control_until)
      q.kind = QuerySyntaxKind::cooperative_until;
    else if (q.kind == QuerySyntaxKind::control_weak_until)
      refuse(q, "E<> control: A[ p W q ]", cooperative_safety_refusal);
  }
  void until_query(QuerySyntax& q, bool control) {
    ExprPtr p = expression();
    bool weak = false;
    if (accept("U")) {
    } else if (accept("W")) {
      weak = true;
    } else if (at("R")) {
      return refuse(q, "A[ p R q ]");
    } else {
      fail("expected 'U' or 'W' in A[ p U q ]");
    }
    ExprPtr r = expression();
    expect("]", "']' to close A[ p U q ]");
    if (!control) return refuse(q, weak ? "A[ p W q ] without control:" : "A[ p U q ] without control:");
    q.kind = weak ? QuerySyntaxKind::control_weak_until : QuerySyntaxKind::control_until;
    q.p = ExprShared(std::move(p));
    q.q = ExprShared(std::move(r));
    finish_query(q);
  }
  void finish_query(QuerySyntax& q) {
    if (at("under")) return refuse(q, "under (a query under a named strategy)");
    if (!at_end()) fail("expected the end of the query");
  }

  std::string_view source_;
  SourceLocation origin_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  const TypeNames& types_;
  TypeNames* new_types_;
  std::set<std::string, std::less<>> local_types_;
  Diagnostics& diag_;
  bool allow_deadlock_ = false;
  int depth_ = 0;
  bool too_deep_ = false;
};

}  // namespace

std::vector<Declaration> parse_declarations(const Text& text, DeclarationContext context,
                                            TypeNames& type_names, Diagnostics& diagnostics) {
  TypeNames none;
  Parser p(text, none, diagnostics, &type_names);
  return p.declarations(context);
}

std::vector<ParameterSyntax> parse_parameters(const Text& text, const TypeNames& type_names,
                                              Diagnostics& diagnostics) {
  Parser p(text, type_names, diagnostics);
  return p.parameters_until_end();
}

ExprShared parse_expression(const Text& text, const TypeNames& type_names, Diagnostics& diagnostics) {
  Parser p(text, type_names, diagnostics);
  return p.single_expression();
}

std::vector<ExprShared> parse_update(const Text& text, const TypeNames& type_names,
                                     Diagnostics& diagnostics) {
  Parser p(text, type_names, diagnostics);
  auto list = p.expression_list();
  if (list.size() == 1 && !list[0]) list.clear();
  return list;
}

std::optional<SyncSyntax> parse_sync(const Text& text, const TypeNames& type_names,
                                     Diagnostics& diagnostics) {
  Parser p(text, type_names, diagnostics);
  return p.sync();
}

std::vector<SelectSyntax> parse_select(const Text& text, const TypeNames& type_names,
                                       Diagnostics& diagnostics) {
  Parser p(text, type_names, diagnostics);
  return p.selects();
}

QuerySyntax parse_query(const Text& text, const TypeNames& type_names, Diagnostics& diagnostics) {
  Parser p(text, type_names, diagnostics);
  return p.query();
}

}  // namespace gotiga::models::language
