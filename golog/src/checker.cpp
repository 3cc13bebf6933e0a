#include "gotiga/golog/checker.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <unordered_map>

#include "gotiga/golog/parser.hpp"
#include "gotiga/models/file_io.hpp"
#include "gotiga/models/nesting.hpp"
#include "gotiga/models/spelling.hpp"
#include "gotiga/models/uppaal_names.hpp"

namespace gotiga::golog {

namespace {

using syntax::Expr;
using syntax::ExprKind;
using syntax::Loc;
using syntax::Name;
using syntax::Stmt;
using syntax::StmtKind;

// Grounding creates at most this many formula and program nodes; inlining and
// quantifier expansion can grow exponentially, so stop with a clear error.
constexpr std::size_t grounding_budget = 4'000'000;

// A name UPPAAL would not accept for a generated declaration: a word of the
// shared list, or one golog keeps out besides: the old XTA words deadline and
// rate, TIGA's controller, and the property language's A, E, M, max and min.
bool reserved_in_uppaal(const std::string& name) {
  static const std::set<std::string> also = {"A", "E", "M", "controller", "deadline", "max", "min", "rate"};
  return models::is_uppaal_reserved_word(name) || also.count(name) > 0;
}

bool is_clock_name(const std::string& s) {
  if (s.size() < 2 || s[0] != 'c') return false;
  for (std::size_t i = 1; i < s.size(); ++i)
    if (s[i] < '0' || s[i] > '9') return false;
  return true;
}

struct ScopeEntry {
  std::string name;
  DomainId domain;
};
using Scope = std::vector<ScopeEntry>;

struct EnvEntry {
  std::string name;
  int object;
};
using Env = std::vector<EnvEntry>;

class Checker {
 public:
  Checker(const syntax::File& file, models::Diagnostics& d) : file_(file), diags_(d) {
    result_.file = file.file;
    result_.theory = std::make_shared<Theory>();
    for (const auto& f : file_.functions) functions_by_name_.emplace(f.name.text, &f);
    for (const auto& p : file_.procedures) procedures_by_name_.emplace(p.name.text, &p);
  }

  CheckedProgram run() {
    TheoryBuilder builder(*result_.theory);
    declare_names();
    if (diags_.has_errors()) return std::move(result_);
    for (const auto& d : file_.domains) {
      Domain dom{d.name.text, {}, d.name.where};
      for (const auto& o : d.objects) dom.objects.push_back(o.text);
      builder.add_domain(std::move(dom));
    }
    declare_fluents(builder);
    declare_actions(builder);
    if (diags_.has_errors()) return std::move(result_);
    check_functions();
    check_action_bodies();
    check_procedures();
    const syntax::ProcedureDecl* main = find_procedure("main");
    if (!main) {
      diags_.error(Loc{file_.file, 1, 1, {}}, "no `procedure main()`: expected the program's entry point");
    } else if (!main->params.empty()) {
      diags_.error(main->name.where, "`procedure main` must have no parameters");
    }
    if (diags_.has_errors()) return std::move(result_);
    set_initial_state(builder);
    ground_actions(builder);
    if (diags_.has_errors()) return std::move(result_);
    Env env;
    result_.main = ground_stmt(*main->body, env);
    result_.main_where = main->name.where;
    return std::move(result_);
  }

 private:
  Theory& theory() { return *result_.theory; }
  FormulaPool& pool() { return result_.theory->formulas(); }

  void spend(std::size_t n = 1) {
    used_ += n;
    if (used_ > grounding_budget)
      throw models::ResourceLimit(
          "grounding the program needs more than " + std::to_string(grounding_budget) +
          " formula/program nodes (inlined procedures, picks and quantifiers multiply); "
          "simplify the program or shrink the domains");
  }

  // ---------------------------------------------------------------- names
  void declare(const Name& n, const std::string& what) {
    if (reserved_in_uppaal(n.text)) {
      diags_.error(n.where, "the name `" + n.text + "` is reserved in UPPAAL: rename the " + what);
      return;
    }
    if (is_clock_name(n.text)) {
      diags_.error(n.where,
                   "the name `" + n.text + "` is reserved for the PTA's duration clocks: rename the " + what);
      return;
    }
    if (n.text == "program_action" || n.text == "program_final" || n.text == "Program" ||
        n.text.rfind("ACT_", 0) == 0 || n.text.rfind("Perf_", 0) == 0 || n.text == "Perf") {
      diags_.error(n.where,
                   "the name `" + n.text + "` is reserved for the PTA's globals: rename the " + what);
      return;
    }
    auto [it, fresh] = names_.emplace(n.text, std::make_pair(what, n.where));
    if (!fresh)
      diags_.error(n.where, "`" + n.text + "` is already declared as " + it->second.first + " at " +
                                it->second.second.to_string() +
                                " (one namespace for domains, objects, fluents, "
                                "functions, actions and procedures)");
  }

  void declare_names() {
    for (const auto& d : file_.domains) {
      declare(d.name, "domain");
      if (d.objects.empty())
        diags_.error(d.name.where, "domain `" + d.name.text + "` is empty: expected at least one object");
      for (const auto& o : d.objects) declare(o, "object of domain " + d.name.text);
    }
    for (const auto& f : file_.fluents) declare(f.name, "fluent");
    for (const auto& f : file_.functions) declare(f.name, "function");
    for (const auto& a : file_.actions) declare(a.name, "action");
    for (const auto& p : file_.procedures) declare(p.name, "procedure");
  }

  std::optional<DomainId> domain_of_type(const Name& type) {
    if (type.text == "symbol") {
      diags_.error(type.where,
                   "parameter type `symbol` is not supported: declare a `symbol domain` and use its name");
      return std::nullopt;
    }
    if (type.text == "bool" || type.text == "number" || type.text == "string") {
      diags_.error(type.where, "parameter type `" + type.text +
                                   "` is not supported: parameters range over symbol domains");
      return std::nullopt;
    }
    auto d = theory().find_domain(type.text);
    if (!d) diags_.error(type.where, "unknown type `" + type.text + "`: expected a domain name");
    return d;
  }

  // Checks a binder's variable name; variables may not look like objects.
  void check_variable_name(const Name& n) {
    if (theory().find_object(n.text))
      diags_.error(n.where, "variable `" + n.text + "` has the name of an object: rename the variable");
  }

  std::optional<std::vector<DomainId>> param_domains(const std::vector<syntax::Param>& ps, Scope* scope) {
    std::vector<DomainId> ds;
    // Parameters of fluents and actions become array dimensions in the PTA.
    if (ps.size() > static_cast<std::size_t>(models::max_nesting_depth)) {
      diags_.error(ps[models::max_nesting_depth].name.where,
                   "more than " + std::to_string(models::max_nesting_depth) + " parameters");
      return std::nullopt;
    }
    bool ok = true;
    std::set<std::string> seen;
    for (const auto& p : ps) {
      auto d = domain_of_type(p.type);
      check_variable_name(p.name);
      if (!seen.insert(p.name.text).second) {
        diags_.error(p.name.where, "parameter `" + p.name.text + "` appears twice");
        ok = false;
      }
      if (!d) {
        ok = false;
        continue;
      }
      ds.push_back(*d);
      if (scope) scope->push_back({p.name.text, *d});
    }
    if (!ok) return std::nullopt;
    return ds;
  }

  void declare_fluents(TheoryBuilder& b) {
    for (const auto& f : file_.fluents) {
      auto ds = param_domains(f.params, nullptr);
      if (!ds) continue;
      Fluent fl;
      fl.name = f.name.text;
      fl.params = *ds;
      for (const auto& p : f.params) fl.param_names.push_back(p.name.text);
      fl.rigid = f.rigid;
      fl.where = f.name.where;
      b.add_fluent(std::move(fl));
    }
  }

  void declare_actions(TheoryBuilder& b) {
    for (const auto& a : file_.actions) {
      auto ds = param_domains(a.params, nullptr);
      if (!ds) continue;
      ActionSchema s;
      s.name = a.name.text;
      s.kind = a.instant ? ActionKind::instant : ActionKind::durative;
      s.params = *ds;
      for (const auto& p : a.params) s.param_names.push_back(p.name.text);
      s.where = a.name.where;
      if (a.instant && a.has_start_effects)
        diags_.error(a.start_effects_where, "instant action `" + a.name.text +
                                                "` cannot have `start_effect:` (it has no "
                                                "start and end): use `effect:`");
      if (a.duration) {
        if (a.instant)
          diags_.error(a.duration_where, "instant action `" + a.name.text + "` cannot have a duration");
        else if (a.duration->first > a.duration->second)
          diags_.error(a.duration_where, "empty duration [" + std::to_string(a.duration->first) + ", " +
                                             std::to_string(a.duration->second) +
                                             "]: expected lower <= upper");
        else
          s.duration = Duration{a.duration->first, a.duration->second};
      }
      b.add_action(std::move(s));
    }
  }
  // " (did you mean `x`?)" when `name` is a misspelt fluent or function, action, or procedure
  // (the kinds asked for); candidates in declaration order, so that ties are stable.
  [[nodiscard]] std::string did_you_mean(const std::string& name, bool fluents, bool actions,
                                         bool procedures) {
    std::vector<std::string_view> known;
    if (fluents) {
      for (const auto& f : theory().fluents()) known.push_back(f.name);
      for (const auto& f : file_.functions) known.push_back(f.name.text);
    }
    if (actions)
      for (const auto& a : theory().actions()) known.push_back(a.name);
    if (procedures)
      for (const auto& p : file_.procedures) known.push_back(p.name.text);
    const auto close = models::closest_name(name, known);
    return close ? " (did you mean `" + *close + "`?)" : "";
  }

  const syntax::FunctionDecl* find_function(const std::string& n) const {
    auto it = functions_by_name_.find(n);
    return it == functions_by_name_.end() ? nullptr : it->second;
  }
  const syntax::ProcedureDecl* find_procedure(const std::string& n) const {
    auto it = procedures_by_name_.find(n);
    return it == procedures_by_name_.end() ? nullptr : it->second;
  }

  // ---------------------------------------------------------------- checking formulas
  std::optional<DomainId> term_domain(const Name& n, const Scope& scope) {
    for (auto it = scope.rbegin(); it != scope.rend(); ++it)
      if (it->name == n.text) return it->domain;
    if (auto o = theory().find_object(n.text)) return o->domain;
    diags_.error(n.where, "unknown name `" + n.text + "`: expected an object or a variable in scope");
    return std::nullopt;
  }

  bool check_args(const std::string& what, const Loc& where, const std::vector<Name>& args,
                  const std::vector<DomainId>& params, const Scope& scope) {
    if (args.size() != params.size()) {
      diags_.error(where, what + " takes " + std::to_string(params.size()) + " argument(s), " +
                              std::to_string(args.size()) + " given");
      return false;
    }
    bool ok = true;
    for (std::size_t i = 0; i < args.size(); ++i) {
      auto d = term_domain(args[i], scope);
      if (!d) {
        ok = false;
      } else if (*d != params[i]) {
        diags_.error(args[i].where, "argument " + std::to_string(i + 1) + " of " + what + " must be a " +
                                        theory().domains()[params[i]].name + ", `" + args[i].text +
                                        "` is a " + theory().domains()[*d].name);
        ok = false;
      }
    }
    return ok;
  }

  void check_expr(const Expr& e, Scope& scope) {
    switch (e.kind) {
      case ExprKind::truth:
      case ExprKind::falsity:
        return;
      case ExprKind::name: {
        if (auto f = theory().find_fluent(e.name.text)) {
          check_args("fluent `" + e.name.text + "`", e.where, {}, theory().fluents()[*f].params, scope);
          return;
        }
        if (const auto* fn = find_function(e.name.text)) {
          if (!fn->params.empty())
            diags_.error(e.where, "function `" + e.name.text + "` takes " +
                                      std::to_string(fn->params.size()) + " argument(s), 0 given");
          return;
        }
        bool is_term = theory().find_object(e.name.text).has_value();
        for (const auto& s : scope) is_term = is_term || s.name == e.name.text;
        if (is_term)
          diags_.error(e.where, "`" + e.name.text +
                                    "` is an object or variable, not a formula: expected a "
                                    "comparison such as `" +
                                    e.name.text + " == x`");
        else
          diags_.error(e.where, "unknown name `" + e.name.text +
                                    "`: expected a fluent, a function or a formula" +
                                    did_you_mean(e.name.text, true, false, false));
        return;
      }
      case ExprKind::call: {
        if (auto f = theory().find_fluent(e.name.text)) {
          check_args("fluent `" + e.name.text + "`", e.where, e.args, theory().fluents()[*f].params, scope);
          return;
        }
        if (const auto* fn = find_function(e.name.text)) {
          auto it = function_params_.find(fn);
          if (it != function_params_.end())
            check_args("function `" + e.name.text + "`", e.where, e.args, it->second, scope);
          if (current_function_) function_calls_[current_function_].insert(fn);
          return;
        }
        if (theory().find_action(e.name.text)) {
          diags_.error(e.where, "`" + e.name.text + "` is an action, not a formula: write `Perf(" +
                                    e.name.text + "(..))` to ask whether it is running");
          return;
        }
        diags_.error(e.where, "unknown fluent or function `" + e.name.text + "`" +
                                  did_you_mean(e.name.text, true, false, false));
        return;
      }
      case ExprKind::perf: {
        auto a = theory().find_action(e.name.text);
        if (!a) {
          diags_.error(e.name.where, "unknown action `" + e.name.text + "` in `Perf(...)`" +
                                         did_you_mean(e.name.text, false, true, false));
          return;
        }
        const ActionSchema& s = theory().actions()[*a];
        if (s.kind == ActionKind::instant) {
          diags_.error(e.name.where, "`Perf(" + e.name.text + "(..))`: `" + e.name.text +
                                         "` is an instant action and is never running");
          return;
        }
        check_args("action `" + e.name.text + "`", e.where, e.args, s.params, scope);
        return;
      }
      case ExprKind::term_eq:
      case ExprKind::term_neq: {
        auto a = term_domain(e.args[0], scope);
        auto b = term_domain(e.args[1], scope);
        if (a && b && *a != *b)
          diags_.error(e.where, "comparison of `" + e.args[0].text + "` (a " + theory().domains()[*a].name +
                                    ") with `" + e.args[1].text + "` (a " + theory().domains()[*b].name +
                                    "): expected the same domain");
        return;
      }
      case ExprKind::exists:
      case ExprKind::forall: {
        auto d = domain_of_type(e.bound->type);
        check_variable_name(e.bound->name);
        if (!d) return;
        scope.push_back({e.bound->name.text, *d});
        check_expr(*e.children[0], scope);
        scope.pop_back();
        return;
      }
      case ExprKind::conjunction:
      case ExprKind::disjunction: {
        // `a & b & ...` is a left-deep tree as long as the chain: walk its spine in a loop.
        std::vector<const Expr*> operands;
        const Expr* n = &e;
        for (; n->kind == ExprKind::conjunction || n->kind == ExprKind::disjunction; n = n->children[0].get())
          operands.push_back(n->children[1].get());
        check_expr(*n, scope);
        for (auto it = operands.rbegin(); it != operands.rend(); ++it) check_expr(**it, scope);
        return;
      }
      default:
        for (const auto& c : e.children) check_expr(*c, scope);
        return;
    }
  }

  void check_functions() {
    for (const auto& f : file_.functions) {
      auto ds = param_domains(f.params, nullptr);
      if (ds) function_params_[&f] = *ds;
    }
    for (const auto& f : file_.functions) {
      auto it = function_params_.find(&f);
      if (it == function_params_.end()) continue;
      Scope scope;
      for (std::size_t i = 0; i < f.params.size(); ++i)
        scope.push_back({f.params[i].name.text, it->second[i]});
      current_function_ = &f;
      function_calls_[&f];
      check_expr(*f.body, scope);
      current_function_ = nullptr;
    }
    // Macros are expanded, so they may not be recursive.
    if (const auto* f = first_on_a_cycle(file_.functions, function_calls_))
      diags_.error(f->name.where, "function `" + f->name.text +
                                      "` is recursive: bool functions are macros and must "
                                      "not call themselves (directly or indirectly)");
  }

  // The first declaration (in the order of `decls`) found on a cycle of the
  // call graph `calls`, by a depth-first search with an explicit stack (a
  // chain of thousands of calls is no recursion here).
  template <class Decl>
  static const Decl* first_on_a_cycle(const std::vector<Decl>& decls,
                                      std::map<const Decl*, std::set<const Decl*>>& calls) {
    enum class Mark { unvisited, active, done };
    std::map<const Decl*, Mark> mark;
    for (const Decl& root : decls) {
      if (mark[&root] != Mark::unvisited) continue;
      using Frame = std::pair<const Decl*, typename std::set<const Decl*>::const_iterator>;
      std::vector<Frame> stack;
      mark[&root] = Mark::active;
      stack.emplace_back(&root, calls[&root].cbegin());
      while (!stack.empty()) {
        auto& [d, next] = stack.back();
        if (next == calls[d].cend()) {
          mark[d] = Mark::done;
          stack.pop_back();
          continue;
        }
        const Decl* callee = *next++;
        Mark& m = mark[callee];
        if (m == Mark::active) return callee;
        if (m == Mark::done) continue;
        m = Mark::active;
        stack.emplace_back(callee, calls[callee].cbegin());
      }
    }
    return nullptr;
  }

  void check_effects(const syntax::ActionDecl& a, const std::vector<syntax::EffectDecl>& effects,
                     Scope& scope) {
    for (const auto& e : effects) {
      std::size_t depth = scope.size();
      bool ok = true;
      for (const auto& p : e.forall) {
        auto d = domain_of_type(p.type);
        check_variable_name(p.name);
        if (!d) {
          ok = false;
          break;
        }
        scope.push_back({p.name.text, *d});
      }
      if (ok) {
        if (e.condition) check_expr(*e.condition, scope);
        auto f = theory().find_fluent(e.fluent.text);
        if (!f) {
          diags_.error(e.fluent.where,
                       "unknown fluent `" + e.fluent.text + "` in an effect of action `" + a.name.text + "`");
        } else if (theory().fluents()[*f].rigid) {
          diags_.error(e.fluent.where, "fluent `" + e.fluent.text + "` is rigid: no action may change it");
        } else {
          check_args("fluent `" + e.fluent.text + "`", e.fluent.where, e.args, theory().fluents()[*f].params,
                     scope);
        }
      }
      scope.resize(depth);
    }
  }

  void check_action_bodies() {
    for (const auto& a : file_.actions) {
      if (!theory().find_action(a.name.text)) continue;
      Scope scope;
      const ActionSchema& s = theory().actions()[*theory().find_action(a.name.text)];
      for (std::size_t i = 0; i < s.params.size(); ++i) scope.push_back({a.params[i].name.text, s.params[i]});
      if (a.precondition) check_expr(*a.precondition, scope);
      check_effects(a, a.start_effects, scope);
      check_effects(a, a.effects, scope);
    }
  }

  // ---------------------------------------------------------------- checking statements
  void check_stmt(const Stmt& s, Scope& scope, const syntax::ProcedureDecl& in) {
    switch (s.kind) {
      case StmtKind::sequence:
      case StmtKind::choose:
      case StmtKind::concurrent:
      case StmtKind::star:
        for (const auto& c : s.body) check_stmt(*c, scope, in);
        return;
      case StmtKind::pick: {
        auto d = domain_of_type(s.variable->type);
        check_variable_name(s.variable->name);
        if (!d) return;
        if (s.in) {
          for (const auto& o : *s.in) {
            auto obj = theory().find_object(o.text);
            if (!obj)
              diags_.error(o.where, "unknown object `" + o.text + "` in `pick (... in {..})`");
            else if (obj->domain != *d)
              diags_.error(o.where,
                           "object `" + o.text + "` is not in domain " + theory().domains()[*d].name);
          }
        }
        scope.push_back({s.variable->name.text, *d});
        check_stmt(*s.body[0], scope, in);
        scope.pop_back();
        return;
      }
      case StmtKind::while_loop:
      case StmtKind::if_then:
        check_expr(*s.condition, scope);
        for (const auto& c : s.body) check_stmt(*c, scope, in);
        return;
      case StmtKind::test:
        check_expr(*s.condition, scope);
        return;
      case StmtKind::start:
      case StmtKind::end: {
        const char* word = s.kind == StmtKind::start ? "start" : "end";
        auto a = theory().find_action(s.callee.text);
        if (!a) {
          diags_.error(s.callee.where, std::string("unknown action `") + s.callee.text + "` in `" + word +
                                           "(...)`" + did_you_mean(s.callee.text, false, true, false));
          return;
        }
        const ActionSchema& schema = theory().actions()[*a];
        if (schema.kind == ActionKind::instant) {
          diags_.error(s.callee.where, std::string("`") + word + "(" + s.callee.text + "(..))`: `" +
                                           s.callee.text + "` is an instant action: call it as `" +
                                           s.callee.text + "(..);`");
          return;
        }
        check_args("action `" + s.callee.text + "`", s.callee.where, s.args, schema.params, scope);
        return;
      }
      case StmtKind::call: {
        if (auto a = theory().find_action(s.callee.text)) {
          check_args("action `" + s.callee.text + "`", s.callee.where, s.args, theory().actions()[*a].params,
                     scope);
          return;
        }
        if (const auto* p = find_procedure(s.callee.text)) {
          auto it = procedure_params_.find(p);
          if (it != procedure_params_.end())
            check_args("procedure `" + s.callee.text + "`", s.callee.where, s.args, it->second, scope);
          procedure_calls_[&in].insert(p);
          return;
        }
        if (theory().find_fluent(s.callee.text)) {
          diags_.error(s.callee.where, "`" + s.callee.text +
                                           "` is a fluent, not an action or procedure: fluents change "
                                           "only through action effects");
          return;
        }
        diags_.error(s.callee.where, "unknown action or procedure `" + s.callee.text + "`" +
                                         did_you_mean(s.callee.text, false, true, true));
        return;
      }
    }
  }

  void check_procedures() {
    for (const auto& p : file_.procedures) {
      auto ds = param_domains(p.params, nullptr);
      if (ds) procedure_params_[&p] = *ds;
    }
    for (const auto& p : file_.procedures) {
      auto it = procedure_params_.find(&p);
      if (it == procedure_params_.end()) continue;
      Scope scope;
      for (std::size_t i = 0; i < p.params.size(); ++i)
        scope.push_back({p.params[i].name.text, it->second[i]});
      procedure_calls_[&p];
      check_stmt(*p.body, scope, p);
    }
    // Procedures are inlined: the call graph must be acyclic (recursion would make the PTA infinite).
    if (const auto* p = first_on_a_cycle(file_.procedures, procedure_calls_))
      diags_.error(p->name.where, "procedure `" + p->name.text +
                                      "` is recursive: procedures are inlined, so the call "
                                      "graph must be acyclic (use `while` or `star` for repetition)");
  }

  // ---------------------------------------------------------------- initial state
  void set_initial_state(TheoryBuilder& b) {
    Valuation v(theory().atom_count());
    for (const auto& f : file_.fluents) {
      auto fid = theory().find_fluent(f.name.text);
      if (!fid) continue;
      const Fluent& fl = theory().fluents()[*fid];
      std::map<std::size_t, std::pair<bool, Loc>> set;  // tuple index -> (value, where)
      for (const auto& iv : f.initially) {
        if (iv.args.size() != fl.params.size()) {
          diags_.error(iv.where, "initial value of `" + fl.name + "` needs " +
                                     std::to_string(fl.params.size()) + " argument(s), " +
                                     std::to_string(iv.args.size()) + " given");
          continue;
        }
        // Each argument: a constant of the parameter's domain, or the parameter's own name ("all").
        std::vector<std::vector<int>> choices(fl.params.size());
        bool ok = true;
        for (std::size_t i = 0; i < iv.args.size(); ++i) {
          const Name& a = iv.args[i];
          const Domain& dom = theory().domains()[fl.params[i]];
          if (auto o = theory().find_object(a.text)) {
            if (o->domain != fl.params[i]) {
              diags_.error(a.where, "argument " + std::to_string(i + 1) + " of `" + fl.name + "` must be a " +
                                        dom.name + ", `" + a.text + "` is a " +
                                        theory().domains()[o->domain].name);
              ok = false;
            } else {
              choices[i].push_back(o->index);
            }
          } else if (a.text == fl.param_names[i]) {
            for (std::size_t k = 0; k < dom.objects.size(); ++k) choices[i].push_back(static_cast<int>(k));
          } else {
            diags_.error(a.where, "unknown object `" + a.text + "` in the initial value of `" + fl.name +
                                      "`: expected an object of " + dom.name + " or the parameter name `" +
                                      fl.param_names[i] + "` (meaning every object)");
            ok = false;
          }
        }
        if (!ok) continue;
        // Every combination of the choices.
        std::vector<int> args(fl.params.size());
        std::function<void(std::size_t)> each = [&](std::size_t i) {
          if (i == args.size()) {
            std::size_t t = theory().tuple_index(fl.params, args);
            auto [it, fresh] = set.emplace(t, std::make_pair(iv.value, iv.where));
            if (!fresh && it->second.first != iv.value) {
              Loc first = it->second.second;
              std::string atom = fl.name + "(";
              for (std::size_t k = 0; k < args.size(); ++k)
                atom += (k ? "," : "") + theory().domains()[fl.params[k]].objects[args[k]];
              atom += ")";
              diags_.error(iv.where, "non-determinate initial state: `" + atom + "` is set to " +
                                         (iv.value ? "true" : "false") + " here and to " +
                                         (it->second.first ? "true" : "false") + " at " + first.to_string() +
                                         " (the initial state must fix every atom exactly once)");
            }
            return;
          }
          for (int c : choices[i]) {
            args[i] = c;
            each(i + 1);
          }
        };
        each(0);
      }
      for (const auto& [t, value] : set) {
        if (fl.rigid)
          b.fluent(*fid).rigid_values[t] = value.first;
        else
          v.set(fl.first_atom + static_cast<AtomIndex>(t), value.first);
      }
    }
    b.set_initial(std::move(v));
  }

  // ---------------------------------------------------------------- grounding
  int lookup(const Env& env, const std::string& n) {
    for (auto it = env.rbegin(); it != env.rend(); ++it)
      if (it->name == n) return it->object;
    return theory().find_object(n)->index;  // checked before grounding
  }
  std::vector<int> lookup_all(const Env& env, const std::vector<Name>& names) {
    std::vector<int> v;
    v.reserve(names.size());
    for (const auto& n : names) v.push_back(lookup(env, n.text));
    return v;
  }

  FormulaId ground_atom(int fluent, const std::vector<int>& args) {
    const Fluent& f = theory().fluents()[fluent];
    if (f.rigid) return theory().rigid_value(fluent, args) ? pool().truth() : pool().falsity();
    return pool().atom(theory().fluent_atom(fluent, args));
  }

  FormulaId ground_function(const syntax::FunctionDecl& fn, std::vector<int> args) {
    Env inner;
    for (std::size_t i = 0; i < fn.params.size(); ++i) inner.push_back({fn.params[i].name.text, args[i]});
    return ground_expr(*fn.body, inner);
  }

  // Inlining procedures and bool functions nests the grounding recursion as
  // deep as the call chain times the nesting of each body; bound it with an
  // error at the innermost statement or formula.
  class GroundingLevel {
   public:
    GroundingLevel(Checker& c, const Loc& where) : c_(c) {
      if (++c_.grounding_depth_ > max_grounding_depth) {
        --c_.grounding_depth_;
        throw models::InputError(where,
                                 "the program nests too deeply once procedures and bool functions are "
                                 "inlined (more than " +
                                     std::to_string(max_grounding_depth) +
                                     " levels of statements, formulas and calls)");
      }
    }
    ~GroundingLevel() { --c_.grounding_depth_; }
    GroundingLevel(const GroundingLevel&) = delete;
    GroundingLevel& operator=(const GroundingLevel&) = delete;

   private:
    Checker& c_;
  };
  static constexpr int max_grounding_depth = 4 * models::max_nesting_depth;

  // A chain `a & b & c ...` (or `|`): one junction of all operands, ground left
  // to right up to the first absorbing one, without recursing along the chain.
  FormulaId ground_junction(const Expr& e, Env& env) {
    std::vector<const Expr*> operands;
    const Expr* n = &e;
    for (; n->kind == e.kind; n = n->children[0].get()) {
      spend();
      operands.push_back(n->children[1].get());
    }
    operands.push_back(n);
    const bool conjunction = e.kind == ExprKind::conjunction;
    const FormulaId absorbing = conjunction ? pool().falsity() : pool().truth();
    std::vector<FormulaId> parts;
    for (auto it = operands.rbegin(); it != operands.rend(); ++it) {
      parts.push_back(ground_expr(**it, env));
      if (parts.back() == absorbing) return absorbing;
    }
    return conjunction ? pool().conjunction(std::move(parts)) : pool().disjunction(std::move(parts));
  }

  FormulaId ground_expr(const Expr& e, Env& env) {
    spend();
    GroundingLevel level(*this, e.where);
    switch (e.kind) {
      case ExprKind::truth:
        return pool().truth();
      case ExprKind::falsity:
        return pool().falsity();
      case ExprKind::name:
        if (auto f = theory().find_fluent(e.name.text)) return ground_atom(*f, {});
        return ground_function(*find_function(e.name.text), {});
      case ExprKind::call:
        if (auto f = theory().find_fluent(e.name.text)) return ground_atom(*f, lookup_all(env, e.args));
        return ground_function(*find_function(e.name.text), lookup_all(env, e.args));
      case ExprKind::perf: {
        int a = *theory().find_action(e.name.text);
        return pool().atom(theory().perf_atom(a, lookup_all(env, e.args)));
      }
      case ExprKind::term_eq:
      case ExprKind::term_neq: {
        bool same = lookup(env, e.args[0].text) == lookup(env, e.args[1].text);
        return (same == (e.kind == ExprKind::term_eq)) ? pool().truth() : pool().falsity();
      }
      case ExprKind::negation:
        return pool().negation(ground_expr(*e.children[0], env));
      case ExprKind::conjunction:
      case ExprKind::disjunction:
        return ground_junction(e, env);
      case ExprKind::implication:
        return pool().implication(ground_expr(*e.children[0], env), ground_expr(*e.children[1], env));
      case ExprKind::equivalence:
        return pool().equivalence(ground_expr(*e.children[0], env), ground_expr(*e.children[1], env));
      case ExprKind::antivalence:
        return pool().negation(
            pool().equivalence(ground_expr(*e.children[0], env), ground_expr(*e.children[1], env)));
      case ExprKind::exists:
      case ExprKind::forall: {
        // Finite domain: the quantifier is an abbreviation for a disjunction/conjunction (Definition 12).
        DomainId d = *theory().find_domain(e.bound->type.text);
        std::vector<FormulaId> parts;
        for (std::size_t i = 0; i < theory().domains()[d].objects.size(); ++i) {
          env.push_back({e.bound->name.text, static_cast<int>(i)});
          parts.push_back(ground_expr(*e.children[0], env));
          env.pop_back();
        }
        return e.kind == ExprKind::exists ? pool().disjunction(std::move(parts))
                                          : pool().conjunction(std::move(parts));
      }
    }
    return pool().falsity();
  }

  void ground_effects(const std::vector<syntax::EffectDecl>& decls, Env& env,
                      std::vector<GroundEffect>& out) {
    for (const auto& e : decls) {
      std::function<void(std::size_t)> each = [&](std::size_t i) {
        if (i == e.forall.size()) {
          FormulaId cond = e.condition ? ground_expr(*e.condition, env) : pool().truth();
          if (cond == pool().falsity()) return;
          int f = *theory().find_fluent(e.fluent.text);
          out.push_back(
              GroundEffect{cond, theory().fluent_atom(f, lookup_all(env, e.args)), e.value, e.where});
          spend();
          return;
        }
        DomainId d = *theory().find_domain(e.forall[i].type.text);
        for (std::size_t k = 0; k < theory().domains()[d].objects.size(); ++k) {
          env.push_back({e.forall[i].name.text, static_cast<int>(k)});
          each(i + 1);
          env.pop_back();
        }
      };
      each(0);
    }
  }

  // Two unconditional effects of one step on the same atom with different values.
  std::optional<models::Diagnostic> static_conflict(StepId s) {
    const Step& st = theory().steps()[s];
    for (std::size_t i = 0; i < st.effects.size(); ++i) {
      for (std::size_t j = i + 1; j < st.effects.size(); ++j) {
        const auto& a = st.effects[i];
        const auto& b = st.effects[j];
        if (a.atom == b.atom && a.value != b.value && a.condition == pool().truth() &&
            b.condition == pool().truth())
          return models::Diagnostic{models::Severity::error, b.where,
                                    "conflicting effects of `" + theory().step_name(s) + "`: `" +
                                        theory().atom_name(a.atom) + "` is set to " +
                                        (b.value ? "true" : "false") + " here and to " +
                                        (a.value ? "true" : "false") + " at " + a.where.to_string()};
      }
    }
    return std::nullopt;
  }

  void ground_actions(TheoryBuilder& b) {
    for (const auto& decl : file_.actions) {
      auto aid = theory().find_action(decl.name.text);
      if (!aid) continue;
      const ActionSchema schema = theory().actions()[*aid];
      std::size_t n = theory().tuple_count(schema.params);
      // A conflict in every ground instance is an error of the action itself; one that only some
      // instances have (e.g. drive(l, l)) is an error only if such a step is taken, which the
      // unfolder checks in each reachable state.
      std::optional<models::Diagnostic> first_conflict;
      std::size_t conflicting = 0;
      auto note_conflict = [&](StepId s) {
        auto c = static_conflict(s);
        if (!c) return false;
        if (!first_conflict) first_conflict = c;
        return true;
      };
      for (std::size_t t = 0; t < n; ++t) {
        std::vector<int> args = theory().tuple(schema.params, t);
        Env env;
        for (std::size_t i = 0; i < args.size(); ++i) env.push_back({decl.params[i].name.text, args[i]});
        FormulaId pre = decl.precondition ? ground_expr(*decl.precondition, env) : pool().truth();
        if (schema.kind == ActionKind::instant) {
          StepId s = theory().step_of(*aid, StepKind::instant, args);
          b.step(s).possible = pre;
          ground_effects(decl.effects, env, b.step(s).effects);
          if (note_conflict(s)) ++conflicting;
        } else {
          AtomIndex perf = theory().perf_atom(*aid, args);
          StepId s = theory().step_of(*aid, StepKind::start, args);
          StepId e = theory().step_of(*aid, StepKind::end, args);
          // Poss(s_a) = precondition & !Perf(a): a ground action does not overlap with itself (as in
          // golog++).
          b.step(s).possible = pool().conjunction(pre, pool().negation(pool().atom(perf)));
          ground_effects(decl.start_effects, env, b.step(s).effects);
          b.step(s).effects.push_back(GroundEffect{pool().truth(), perf, true, decl.name.where});
          b.step(e).possible = pool().atom(perf);
          ground_effects(decl.effects, env, b.step(e).effects);
          b.step(e).effects.push_back(GroundEffect{pool().truth(), perf, false, decl.name.where});
          bool c1 = note_conflict(s);
          bool c2 = note_conflict(e);
          if (c1 || c2) ++conflicting;
        }
      }
      if (n > 0 && conflicting == n) diags_.add(*first_conflict);
    }
  }

  // The action node of `step`, remembering the statement that performs it.
  Program performed(StepId step, const Loc& where) {
    auto& statements = result_.step_statements[step];
    const bool known = std::any_of(statements.begin(), statements.end(), [&](const Loc& l) {
      return l.line == where.line && l.column == where.column && l.file == where.file;
    });
    if (!known) statements.push_back(where);
    return make_action(step);
  }

  Program ground_stmt(const Stmt& s, Env& env) {
    spend();
    GroundingLevel level(*this, s.where);
    switch (s.kind) {
      case StmtKind::sequence:
      case StmtKind::choose:
      case StmtKind::concurrent: {
        std::vector<Program> parts;
        for (const auto& c : s.body) parts.push_back(ground_stmt(*c, env));
        ProgramKind k = s.kind == StmtKind::sequence ? ProgramKind::sequence
                        : s.kind == StmtKind::choose ? ProgramKind::choice
                                                     : ProgramKind::concurrent;
        return make_node(k, std::move(parts));
      }
      case StmtKind::pick: {
        // pi x. delta over a finite domain = the choice among delta[x := n] (Definition 7, rule 5).
        DomainId d = *theory().find_domain(s.variable->type.text);
        std::vector<int> objects;
        if (s.in) {
          for (const auto& o : *s.in) objects.push_back(theory().find_object(o.text)->index);
        } else {
          for (std::size_t i = 0; i < theory().domains()[d].objects.size(); ++i)
            objects.push_back(static_cast<int>(i));
        }
        std::vector<Program> parts;
        for (int o : objects) {
          env.push_back({s.variable->name.text, o});
          parts.push_back(ground_stmt(*s.body[0], env));
          env.pop_back();
        }
        return make_node(ProgramKind::choice, std::move(parts));
      }
      case StmtKind::star:
        return make_node(ProgramKind::star, {ground_stmt(*s.body[0], env)});
      case StmtKind::while_loop: {
        // while (phi) s  =  (phi?; s)*; !phi?
        FormulaId c = ground_expr(*s.condition, env);
        Program body = make_node(ProgramKind::sequence, {make_test(c), ground_stmt(*s.body[0], env)});
        return make_node(ProgramKind::sequence,
                         {make_node(ProgramKind::star, {body}), make_test(pool().negation(c))});
      }
      case StmtKind::if_then: {
        // if (phi) s1 else s2  =  (phi?; s1) | (!phi?; s2)
        FormulaId c = ground_expr(*s.condition, env);
        Program then_part = make_node(ProgramKind::sequence, {make_test(c), ground_stmt(*s.body[0], env)});
        Program else_body = s.body.size() > 1 ? ground_stmt(*s.body[1], env) : make_nil();
        Program else_part = make_node(ProgramKind::sequence, {make_test(pool().negation(c)), else_body});
        return make_node(ProgramKind::choice, {then_part, else_part});
      }
      case StmtKind::test:
        return make_test(ground_expr(*s.condition, env));
      case StmtKind::start:
      case StmtKind::end: {
        int a = *theory().find_action(s.callee.text);
        return performed(theory().step_of(a, s.kind == StmtKind::start ? StepKind::start : StepKind::end,
                                          lookup_all(env, s.args)),
                         s.where);
      }
      case StmtKind::call: {
        if (auto a = theory().find_action(s.callee.text)) {
          auto args = lookup_all(env, s.args);
          if (theory().actions()[*a].kind == ActionKind::instant)
            return performed(theory().step_of(*a, StepKind::instant, args), s.where);
          // A durative call a(x) is start(a(x)); end(a(x)).
          return make_node(ProgramKind::sequence,
                           {performed(theory().step_of(*a, StepKind::start, args), s.where),
                            performed(theory().step_of(*a, StepKind::end, args), s.where)});
        }
        const auto* p = find_procedure(s.callee.text);
        Env inner;
        auto args = lookup_all(env, s.args);
        for (std::size_t i = 0; i < p->params.size(); ++i) inner.push_back({p->params[i].name.text, args[i]});
        return ground_stmt(*p->body, inner);
      }
    }
    return make_nil();
  }

  const syntax::File& file_;
  models::Diagnostics& diags_;
  CheckedProgram result_;
  std::map<std::string, std::pair<std::string, Loc>> names_;
  std::map<const syntax::FunctionDecl*, std::vector<DomainId>> function_params_;
  std::map<const syntax::FunctionDecl*, std::set<const syntax::FunctionDecl*>> function_calls_;
  const syntax::FunctionDecl* current_function_ = nullptr;
  std::map<const syntax::ProcedureDecl*, std::vector<DomainId>> procedure_params_;
  std::map<const syntax::ProcedureDecl*, std::set<const syntax::ProcedureDecl*>> procedure_calls_;
  std::unordered_map<std::string, const syntax::FunctionDecl*> functions_by_name_;  // the first of a name
  std::unordered_map<std::string, const syntax::ProcedureDecl*> procedures_by_name_;
  std::size_t used_ = 0;
  int grounding_depth_ = 0;
};

}  // namespace

CheckedProgram check(const syntax::File& file, models::Diagnostics& diagnostics) {
  return Checker(file, diagnostics).run();
}

CheckedProgram load_program(std::string_view text, const std::string& file,
                            models::Diagnostics& diagnostics) {
  models::Diagnostics local;
  syntax::File parsed = parse(text, file, local);
  if (!local.has_errors()) {
    CheckedProgram checked = check(parsed, local);
    if (!local.has_errors()) {
      diagnostics.merge(local);
      return checked;
    }
  }
  diagnostics.merge(local);
  throw models::InputError(local.all());
}

CheckedProgram load_program_file(const std::string& path, models::Diagnostics& diagnostics) {
  return load_program(models::read_text_file(path, "a Golog program"), path, diagnostics);
}

}  // namespace gotiga::golog
