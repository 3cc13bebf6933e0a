#pragma once
// Syntax trees of UPPAAL's declaration, label and query language, as the
// parser (parser.hpp) builds them. Names are not resolved here; the checker
// (checked_system.hpp) gives them meaning per process instance.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gotiga/models/diagnostics.hpp"

namespace gotiga::models::language {

struct TypeSyntax;
using TypeSyntaxPtr = std::shared_ptr<const TypeSyntax>;

// The operators of the language. operator_syntax() gives each its UPPAAL
// spelling and precedence; the parser, the printer (printer.hpp), the checker
// and the compiler all go through it, so no module compares operator text.
enum class Operator : std::uint8_t {
  none,
  // unary (ExprKind::unary)
  negate,
  unary_plus,
  logical_not,  // also the word `not`
  bit_not,
  // binary (ExprKind::binary)
  comma,
  imply,
  logical_or,   // also the word `or`
  logical_and,  // also the word `and`
  bit_or,
  bit_xor,
  bit_and,
  equal,
  not_equal,
  less,
  less_equal,
  greater_equal,
  greater,
  minimum,  // <?
  maximum,  // >?
  shift_left,
  shift_right,
  add,
  subtract,
  multiply,
  divide,
  modulo,
  // assignment (ExprKind::assignment; `:=` is `=`)
  assign,
  add_assign,
  subtract_assign,
  multiply_assign,
  divide_assign,
  modulo_assign,
  and_assign,
  or_assign,
  xor_assign,
  shift_left_assign,
  shift_right_assign,
  // ExprKind::increment (prefix or postfix: Expr::postfix)
  increment,
  decrement,
  // ExprKind::quantifier
  forall,
  exists,
  sum,
};

// Precedence levels, loosest first, as UPPAAL's parser binds them. The word
// operators `or`/`and`/`not` parse looser than assignment but are stored as
// `||`/`&&`/`!`, which print at their symbol's level.
enum class Precedence : std::uint8_t {
  comma = 1,
  imply,       // right associative
  assignment,  // right associative
  ternary,     // right associative
  logical_or,
  logical_and,
  bit_or,
  bit_xor,
  bit_and,
  equality,
  relation,
  min_max,
  shift,
  additive,
  multiplicative,
  unary,
  postfix,  // calls, indexing, members, postfix ++/--, prime
  primary,  // literals, names, quantifiers (their body is parenthesised)
};

struct OperatorSyntax {
  std::string_view spelling;  // UPPAAL's spelling ("&&", "imply", "<?", "forall")
  Precedence precedence;
};

[[nodiscard]] const OperatorSyntax& operator_syntax(Operator op);
[[nodiscard]] inline std::string_view spelling(Operator op) {
  return operator_syntax(op).spelling;
}
[[nodiscard]] inline Precedence precedence(Operator op) {
  return operator_syntax(op).precedence;
}

// <, <=, ==, !=, >=, >.
[[nodiscard]] bool is_comparison(Operator op);
// The comparison true exactly when `op` is false (< ↔ >=, == ↔ !=).
[[nodiscard]] Operator negated_comparison(Operator op);
// The comparison with its operands swapped (< ↔ >, <= ↔ >=, == and != stay).
[[nodiscard]] Operator mirrored_comparison(Operator op);
// The arithmetic of a compound assignment (`+=` → `+`); `assign` → none.
[[nodiscard]] Operator compound_operation(Operator op);

enum class ExprKind {
  integer,     // value
  real,        // text in `name` (double literal: an unanalysed construct)
  boolean,     // value 0/1
  string,      // text in `name`
  identifier,  // name
  unary,       // op: negate, unary_plus, logical_not, bit_not; operands[0]
  binary,      // op: comma .. modulo
  ternary,     // operands: condition, then, else
  assignment,  // op: assign .. shift_right_assign
  increment,   // op: increment or decrement; postfix flag
  call,        // operands[0] = callee, then the arguments
  index,       // operands: base, index
  member,      // operands[0] = base; name = field / location / variable
  quantifier,  // op: forall, exists, sum; name = bound variable; bound_type; operands[0] = body
  prime,       // operands[0]' (clock rate in invariants: `x' == e`)
  deadlock,    // the `deadlock` predicate (queries only)
};

struct Expr {
  ExprKind kind = ExprKind::integer;
  Operator op = Operator::none;
  std::string name;
  std::int64_t value = 0;
  bool postfix = false;
  std::vector<std::unique_ptr<Expr>> operands;
  TypeSyntaxPtr bound_type;  // quantifier
  SourceLocation where;      // of the operator / first token
  std::size_t begin = 0;     // byte range in the source text
  std::size_t end = 0;

  Expr() = default;
  Expr(Expr&&) = default;
  Expr& operator=(Expr&&) = default;
  ~Expr();  // iterative: an operator chain is a left-deep tree as long as the chain
};
using ExprPtr = std::unique_ptr<Expr>;
// Trees are shared read-only between the instances of a template.
using ExprShared = std::shared_ptr<const Expr>;

// An array dimension: `[N+1]` (size) or `[id_t]` (indexed by a range type).
struct ArrayDimension {
  ExprShared size;
  TypeSyntaxPtr index_type;
};

struct FieldSyntax {
  TypeSyntaxPtr type;
  std::string name;
  std::vector<ArrayDimension> dimensions;
  SourceLocation where;
};

struct TypeSyntax {
  enum class Base { int_, bool_, clock, chan, void_, double_, string_, scalar, struct_, named };
  Base base = Base::int_;
  bool is_const = false;
  bool is_meta = false;
  bool is_urgent = false;
  bool is_broadcast = false;
  bool is_hybrid = false;
  ExprShared lower;  // int[lower, upper]
  ExprShared upper;
  ExprShared scalar_size;
  std::string name;  // Base::named: a typedef name
  std::vector<FieldSyntax> fields;
  SourceLocation where;
};

struct Initialiser {
  ExprShared expression;  // or, when a list:
  std::vector<Initialiser> elements;
  bool is_list = false;
  std::string field;  // `{ a: 1 }`
  SourceLocation where;
};

struct VariableSyntax {
  TypeSyntaxPtr type;
  std::string name;
  std::vector<ArrayDimension> dimensions;
  std::optional<Initialiser> initialiser;
  SourceLocation where;
};

struct ParameterSyntax {
  TypeSyntaxPtr type;
  bool by_reference = false;
  std::string name;
  std::vector<ArrayDimension> dimensions;
  SourceLocation where;
};

struct Statement;
using StatementPtr = std::shared_ptr<const Statement>;

struct Statement {
  enum class Kind {
    block,
    expression,
    variables,
    if_,
    for_,
    ranged_for,
    while_,
    do_while,
    return_,
    break_,
    continue_,
    assert_,
    empty
  };
  Kind kind = Kind::empty;
  std::vector<StatementPtr> body;         // block
  std::vector<VariableSyntax> variables;  // variables
  ExprShared expression;     // expression, if/while/do condition, return value, assert, for condition
  ExprShared init;           // for
  ExprShared step;           // for
  StatementPtr then_branch;  // if / loop body
  StatementPtr else_branch;
  std::string variable;  // ranged for
  TypeSyntaxPtr range;   // ranged for
  SourceLocation where;
};

struct FunctionSyntax {
  TypeSyntaxPtr return_type;
  std::string name;
  std::vector<ParameterSyntax> parameters;
  StatementPtr body;
  SourceLocation where;
};

struct TypedefSyntax {
  TypeSyntaxPtr type;
  std::string name;
  std::vector<ArrayDimension> dimensions;
  SourceLocation where;
};

// `chan priority a, b[0] < default < c;` : levels low → high.
struct ChannelPrioritySyntax {
  std::vector<std::vector<ExprShared>> levels;  // a null entry is `default`
  SourceLocation where;
};

// `P = T(args);` or `Black(const black_t t) = ColorBoxAbs(blck, bTurn, t);`
struct InstantiationSyntax {
  std::string name;
  std::vector<ParameterSyntax> parameters;
  std::string template_name;
  std::vector<ExprShared> arguments;
  SourceLocation where;
  std::size_t begin = 0;  // byte range in the source text, the ';' included
  std::size_t end = 0;
};

struct SystemName {
  std::string name;
  SourceLocation where;
};
// `system A, B < C;`: groups separated by '<' (right = higher priority).
struct SystemLineSyntax {
  std::vector<std::vector<SystemName>> levels;
  SourceLocation where;
  std::size_t begin = 0;  // byte range in the source text, from `system` to the ';' included
  std::size_t end = 0;
};

// `progress { ... }`, `gantt { ... }`, `before_update { }`, ... kept verbatim.
struct VerbatimSyntax {
  std::string kind;
  std::string text;
  SourceLocation where;
};

struct Declaration {
  enum class Kind { variables, typedef_, function, channel_priority, instantiation, system_line, verbatim };
  Kind kind = Kind::variables;
  std::vector<VariableSyntax> variables;
  std::shared_ptr<const TypedefSyntax> typedef_;
  std::shared_ptr<const FunctionSyntax> function;
  std::shared_ptr<const ChannelPrioritySyntax> channel_priority;
  std::shared_ptr<const InstantiationSyntax> instantiation;
  std::shared_ptr<const SystemLineSyntax> system_line;
  std::shared_ptr<const VerbatimSyntax> verbatim;
};

struct SelectSyntax {
  std::string name;
  TypeSyntaxPtr type;
  SourceLocation where;
};

struct SyncSyntax {
  ExprShared channel;
  char direction = 0;  // '!' or '?' (0: CSP style, no direction)
  SourceLocation where;
};

enum class QuerySyntaxKind {
  E_reach,
  A_safety,
  E_always,
  A_eventually,
  leads_to,
  control_reach,
  control_safety,
  control_until,
  control_weak_until,
  cooperative_reach,  // E<> control: A<> q
  cooperative_until,  // E<> control: A[ p U q ]
  control_buchi,      // control: A[] A<> q (p null), control: A[] (p && A<> q)
  control_time_optimal,  // control_t*(u,g): A<> q (p null) or A[ p U q ]
  unsupported,
};

struct QuerySyntax {
  QuerySyntaxKind kind = QuerySyntaxKind::unsupported;
  ExprShared p;
  ExprShared q;
  std::string refused_kind;  // kind == unsupported: the name of the query kind ("simulate", "Pr", ...)
  std::string refusal;       // kind == unsupported: the whole message, if more than "... is not supported"
  ExprShared time_bound;      // control_t*(u, g): u (null if absent)
  ExprShared time_heuristic;  // control_t*(u, g): g (null if absent)
  SourceLocation where;
};

}  // namespace gotiga::models::language
