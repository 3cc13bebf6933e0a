#pragma once
// The checked, instantiated system: what the solver, the exporters' checks and
// `gotiga check` consume. Built from a structural models::Network by parsing
// and type-checking every declaration and label (UPPAAL's language), binding
// template parameters and flattening all storage:
//   * integer/bool variables (globals, per-process locals, array elements,
//     struct fields) each get one slot of an int32 state vector with a range;
//   * clocks are numbered 1..n (0 is the reference clock);
//   * channels are numbered (arrays flattened) with their kind;
//   * every expression is compiled to bytecode (bytecode.hpp) evaluated by
//     language::Evaluator (evaluator.hpp).
// Constants are folded at compile time. `meta` variables get state slots too
// (marked `meta`): the solver must leave them out of state identity.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gotiga/models/diagnostics.hpp"
#include "gotiga/models/document.hpp"
#include "gotiga/models/language/bytecode.hpp"

namespace gotiga::models::language {

// A compiled expression: code in Program::code from `entry` to an Op::end.
struct Expression {
  std::int32_t entry = -1;               // -1: no expression (e.g. an absent guard = true)
  std::int32_t frame_size = 0;           // slots for quantifier variables
  std::optional<std::int64_t> constant;  // set when the value is known at compile time
  SourceLocation where;
  std::string text;  // source text, for messages

  [[nodiscard]] bool valid() const { return entry >= 0; }
};

// xi - xj ≺ bound  (i or j may be 0, the reference clock). The clocks are
// expressions because clock arrays may be indexed by variables (`time[tid]`);
// almost always they are constants (`clock.constant`).
struct ClockConstraint {
  Expression left;      // evaluates to a clock index (1..n, or 0)
  Expression right;     // evaluates to a clock index
  bool strict = false;  // '<' if true, '<=' otherwise
  Expression bound;     // integer expression over the discrete state
  SourceLocation where;
};

// A clock constraint evaluated in a discrete state.
struct ClockBound {
  std::int32_t i = 0;
  std::int32_t j = 0;
  std::int32_t bound = 0;
  bool strict = false;
  friend bool operator==(const ClockBound&, const ClockBound&) = default;
};

// A boolean formula in negation normal form whose leaves are discrete
// expressions, clock constraints or the `deadlock` predicate. Used for guards,
// invariants and query predicates.
struct ConstraintNode {
  enum class Kind {
    constant_true,
    constant_false,
    discrete,
    clock,
    conjunction,
    disjunction,
    deadlock,
    not_deadlock
  };
  Kind kind = Kind::constant_true;
  Expression discrete;                 // Kind::discrete: a bool expression over state/locations/bindings
  ClockConstraint clock;               // Kind::clock
  std::vector<std::int32_t> children;  // conjunction / disjunction
};

struct Constraint {
  std::vector<ConstraintNode> nodes;
  std::int32_t root = -1;  // -1: true (no constraint)
  bool has_clocks = false;
  bool has_deadlock = false;
  // In every discrete state the formula reduces to a conjunction of clock
  // constraints (every disjunction has at most one operand that mentions clocks).
  bool state_conjunctive = true;
  // Fast path, set when the formula is `discrete && c1 && ... && cn`
  // (the usual guard/invariant): `discrete` (may be invalid = true) and `clocks`.
  bool simple = true;
  Expression discrete;
  std::vector<ClockConstraint> clocks;
  SourceLocation where;
  std::string text;

  [[nodiscard]] bool is_true() const { return root < 0; }
};

struct Variable {
  std::string name;  // "len", "Gate.list[3]", "buffer[1].element[0]"
  std::int32_t lower = 0;
  std::int32_t upper = 0;
  std::int32_t initial = 0;
  bool is_bool = false;
  bool meta = false;          // not part of the state identity
  std::int32_t process = -1;  // owning process, -1 for globals
  SourceLocation where;
};

struct Clock {
  std::string name;  // "x", "Train(0).x", "time[2]"; index 0 is the reference "0"
  std::int32_t process = -1;
  bool hybrid = false;  // `hybrid clock` (SMC): an unanalysed construct
  SourceLocation where;
};

struct Channel {
  std::string name;  // "appr[3]", "flash[1][0]"
  bool broadcast = false;
  bool urgent = false;
  std::optional<std::int32_t> priority;  // level from `chan priority`, if any (higher = more urgent)
  SourceLocation where;
};

struct Selection {
  std::string name;
  std::int32_t lower = 0;
  std::int32_t upper = 0;
  std::int32_t binding = 0;  // index in the edge's binding vector
};

struct Synchronisation {
  enum class Direction { none, send, receive };
  Direction direction = Direction::none;
  Expression channel;  // evaluates to a channel index (may depend on bindings/state)
};

// One step of an update, executed in order.
struct UpdateStep {
  enum class Kind { discrete, clock_reset };
  Kind kind = Kind::discrete;
  Expression expression;  // discrete: executed for its side effects
  Expression clock;       // clock_reset: the clock index
  Expression value;       // clock_reset: the new value (integer, usually 0)
};

struct Update {
  std::vector<UpdateStep> steps;
  bool resets_clocks = false;
  bool empty() const { return steps.empty(); }
};

struct CheckedLocation {
  std::string name;  // internal name (anonymous: "_id5")
  bool urgent = false;
  bool committed = false;
  Constraint invariant;
  const Location* document = nullptr;
};

struct CheckedEdge {
  std::int32_t source = 0;  // location indices within the process
  std::int32_t target = 0;
  std::vector<Selection> selections;
  std::int32_t binding_count = 0;
  Constraint guard;
  Synchronisation sync;
  Update update;
  bool controllable = true;
  const Edge* document = nullptr;
  std::int32_t document_index = 0;  // index in Template::edges
};

struct Process {
  std::string name;                  // "Gate", "Train(3)", "Black(1)"
  std::int32_t template_index = -1;  // in Network::templates
  std::string template_name;
  std::vector<std::int64_t> arguments;  // values of the free parameters that were enumerated
  std::int32_t priority = 0;            // from the system line (`A < B`: B higher); 0 without priorities
  std::int32_t initial_location = 0;
  std::vector<CheckedLocation> locations;  // same order as Template::locations
  std::vector<CheckedEdge> edges;          // same order as Template::edges (branchpoint edges excluded)
};

// A construct read and kept but outside the analysed subset (stopwatch rates,
// hybrid clocks, doubles, SMC labels, gantt/progress, priorities, ...).
struct UnanalysedConstruct {
  std::string construct;  // "stopwatch rate x'", "hybrid clock", "gantt block", ...
  SourceLocation where;
};

struct SystemSummary {
  std::size_t templates = 0;
  std::size_t processes = 0;
  std::size_t clocks = 0;     // without the reference clock
  std::size_t variables = 0;  // state vector size
  std::size_t channels = 0;
  std::size_t locations = 0;  // over all processes
  std::size_t edges = 0;      // over all processes
  std::size_t queries = 0;
  std::size_t unanalysed = 0;

  [[nodiscard]] std::string to_string() const;  // one line per item, for `gotiga check`
};

namespace detail {
struct Scopes;  // symbol tables kept to compile queries and predicates later
}

struct CheckedSystem {
  const Network* network = nullptr;
  Program program;
  std::vector<Variable> variables;  // the state vector layout
  std::vector<Clock> clocks;        // [0] is the reference clock
  std::vector<Channel> channels;
  std::vector<Process> processes;
  bool has_process_priorities = false;
  bool has_channel_priorities = false;
  std::vector<UnanalysedConstruct> unanalysed;
  std::vector<std::string> verbatim_blocks;  // progress { } / gantt { } text, kept
  std::shared_ptr<detail::Scopes> scopes;

  [[nodiscard]] std::vector<std::int32_t> initial_state() const;
  [[nodiscard]] std::vector<std::int32_t> initial_locations() const;
  [[nodiscard]] std::int32_t clock_count() const {
    return static_cast<std::int32_t>(clocks.size());
  }  // incl. reference
  [[nodiscard]] SystemSummary summary() const;
  [[nodiscard]] const Process* find_process(const std::string& name) const;
  // Index of the location `name` in `process`, or -1.
  [[nodiscard]] std::int32_t find_location(std::int32_t process, const std::string& name) const;
  // "Train(0).Cross, Gate.Occ" style text of a location vector.
  [[nodiscard]] std::string describe_locations(const std::vector<std::int32_t>& locations) const;
  // "len=2 Gate.list[0]=3 ..." for messages.
  [[nodiscard]] std::string describe_state(const std::vector<std::int32_t>& state) const;
  // "(Train(0).Appr, Gate.Free) len=0 ..." : locations, then variables.
  [[nodiscard]] std::string describe_discrete(const std::vector<std::int32_t>& locations,
                                              const std::vector<std::int32_t>& state) const;
  // "P.a -> P.b { guard; sync; update } [i=2]": edge `edge` of process
  // `process` with the values of its selections.
  [[nodiscard]] std::string describe_edge(std::int32_t process, std::int32_t edge,
                                          const std::vector<std::int32_t>& bindings) const;
};

// Locations whose invariant has a strict clock bound (`x < 5`): UPPAAL-TIGA
// refuses `control:` queries on such models.
std::vector<SourceLocation> strict_invariants(const CheckedSystem& system);

// Parses and type-checks every declaration and label of `network` and builds
// the instantiated system. Errors and warnings go to `diagnostics` (all that
// can be found); if diagnostics.has_errors() afterwards the result is partial
// and must not be analysed. The network must outlive the result.
CheckedSystem check_network(const Network& network, Diagnostics& diagnostics);

enum class QueryKind {
  E_reach,             // E<> p
  A_safety,            // A[] p
  E_always,            // E[] p
  A_eventually,        // A<> p
  leads_to,            // p --> q
  control_reach,       // control: A<> p
  control_safety,      // control: A[] p
  control_until,       // control: A[ p U q ]
  control_weak_until,  // control: A[ p W q ]
  cooperative_reach,   // E<> control: A<> p (the environment helps)
  cooperative_until,   // E<> control: A[ p U q ]
  control_buchi,       // control: A[] A<> q, control: A[] (p && A<> q): p always, q infinitely often
  control_time_optimal,  // control_t*(u,g): A<> q / A[ p U q ]: the least time to force q
  unsupported,         // parsed far enough to be named (see CheckedQuery::refusal)
};

[[nodiscard]] const char* query_kind_name(QueryKind kind);
// A timed-game (`control:`) query, solved by `gotiga solve` rather than checked
// (cooperative ones too).
[[nodiscard]] bool is_control_query(QueryKind kind);
// E<> control: ...: a cooperative game, where the environment helps.
[[nodiscard]] bool is_cooperative_query(QueryKind kind);

struct CheckedQuery {
  std::int32_t index = 0;  // position in the input vector
  const Query* document = nullptr;
  std::string formula;  // verbatim text
  std::string comment;
  QueryKind kind = QueryKind::unsupported;
  Constraint p;  // E<>/A[]/E[]/A<>: the predicate; leads_to/until: the left side
  Constraint q;  // leads_to / until: the right side
  // control_time_optimal: control_t*(u, g) (p is true for A<> q). u is a
  // constant (invalid when absent); g is type-checked only (docs/semantics.md).
  Expression time_bound;
  Expression time_heuristic;
  bool uses_deadlock = false;
  std::string refusal;  // kind == unsupported: "query kind 'simulate' is not supported"
  SourceLocation where;
};

// Parses and checks queries against the system. Empty formulas (separators)
// are skipped. Unsupported query kinds produce an entry with kind ==
// unsupported and a warning naming the kind; syntax/type errors are errors.
// Compiling appends code to system.program, hence the non-const reference.
std::vector<CheckedQuery> check_queries(CheckedSystem& system, const std::vector<Query>& queries,
                                        Diagnostics& diagnostics);

// Compiles a state predicate (the language of query predicates: process
// location tests `P.loc`, variables, clock constraints) given as text; for
// front ends that build objectives (golog/mtl2ta). Errors go to diagnostics.
Constraint compile_predicate(CheckedSystem& system, const Text& text, Diagnostics& diagnostics);

// Compiles an integer/bool expression over the system's names (globals,
// system declarations, `P.var`, `P.loc`); with `allow_side_effects` it may
// assign variables and call functions that do (run it with
// Evaluator::execute). For tests, tools and front ends. An invalid
// Expression is returned on error.
Expression compile_expression(CheckedSystem& system, const Text& text, Diagnostics& diagnostics,
                              bool allow_side_effects = false);

}  // namespace gotiga::models::language
