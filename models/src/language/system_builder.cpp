// check_network: parse every declaration and label, bind template parameters,
// build the processes of the system line, and check unused templates too.
#include <map>
#include <string_view>
#include <unordered_map>

#include "gotiga/models/language/lexer.hpp"
#include "language/compiler.hpp"
#include "language/relocation.hpp"

namespace gotiga::models::language {

namespace {

struct EdgeSyntax {
  std::vector<SelectSyntax> select;
  ExprShared guard;
  std::optional<SyncSyntax> sync;
  std::vector<ExprShared> update;
};

struct TemplateSyntax {
  TypeNames type_names;
  std::vector<ParameterSyntax> parameters;
  std::vector<Declaration> declarations;
  std::vector<ExprShared> invariants;  // per location
  std::vector<EdgeSyntax> edges;
};

// The labels of one template parsed so far, by kind and text: a repeated text
// gets a copy of the first tree with its own positions instead of a new parse.
// Only texts whose first parse was clean are reused, so every parse diagnostic
// is still reported once per label, at that label.
class LabelParses {
 public:
  explicit LabelParses(Diagnostics& diagnostics) : diag_(diagnostics) {}

  ExprShared expression(const Text& label, const TypeNames& type_names) {
    return reuse_or_parse<ExprShared>(expressions_, label,
                                      [&] { return parse_expression(label, type_names, diag_); });
  }
  std::vector<ExprShared> update(const Text& label, const TypeNames& type_names) {
    return reuse_or_parse<std::vector<ExprShared>>(updates_, label,
                                                   [&] { return parse_update(label, type_names, diag_); });
  }

 private:
  template <class Syntax>
  struct First {
    const Text* label = nullptr;
    Syntax syntax;
  };

  static std::optional<ExprShared> moved(const ExprShared& tree, const Text& from, const Text& to) {
    if (!tree) return ExprShared();
    ExprPtr copy = relocated(*tree, from.origin, to.origin);
    if (!copy) return std::nullopt;
    return ExprShared(std::move(copy));
  }
  static std::optional<std::vector<ExprShared>> moved(const std::vector<ExprShared>& trees, const Text& from,
                                                      const Text& to) {
    std::vector<ExprShared> copies;
    copies.reserve(trees.size());
    for (const ExprShared& tree : trees) {
      auto copy = moved(tree, from, to);
      if (!copy) return std::nullopt;
      copies.push_back(std::move(*copy));
    }
    return copies;
  }

  template <class Syntax, class Parse>
  Syntax reuse_or_parse(std::unordered_map<std::string_view, First<Syntax>>& firsts, const Text& label,
                        Parse parse) {
    auto it = firsts.find(label.text);
    if (it != firsts.end()) {
      if (auto copy = moved(it->second.syntax, *it->second.label, label)) return std::move(*copy);
      return parse();
    }
    std::size_t before = diag_.all().size();
    Syntax syntax = parse();
    if (diag_.all().size() == before) firsts.emplace(label.text, First<Syntax>{&label, syntax});
    return syntax;
  }

  Diagnostics& diag_;
  std::unordered_map<std::string_view, First<ExprShared>> expressions_;
  std::unordered_map<std::string_view, First<std::vector<ExprShared>>> updates_;
};

// A parameter value for one process: either an expression evaluated in
// `scope`, or (unused templates) a generic stand-in.
struct Argument {
  const Expr* expression = nullptr;
  Scope* scope = nullptr;
};

class SystemBuilder {
 public:
  SystemBuilder(const Network& network, CheckedSystem& sys, Diagnostics& diag)
      : net_(network), sys_(sys), diag_(diag), c_(sys, diag) {}

  void build() {
    sys_.network = &net_;
    sys_.clocks.push_back({"0", -1, false, {}});
    auto& sc = c_.scopes();
    Scope* builtins = sc.make(nullptr);
    add_builtins(*builtins, sc.type_names);
    sc.global = sc.make(builtins);
    c_.source_text = net_.declarations.text;
    auto globals = parse_declarations(net_.declarations, DeclarationContext::global, sc.type_names, diag_);
    c_.declare_all(globals, *sc.global);

    templates_.resize(net_.templates.size());
    for (std::size_t t = 0; t < net_.templates.size(); ++t) parse_template(t);

    sc.system = sc.make(sc.global);
    TypeNames system_types = sc.type_names;
    std::vector<Declaration> system_decls;
    if (!net_.instantiation.text.empty()) {
      auto d = parse_declarations(net_.instantiation, DeclarationContext::system, system_types, diag_);
      c_.source_text = net_.instantiation.text;
      c_.declare_all(d, *sc.system);
      system_decls.insert(system_decls.end(), d.begin(), d.end());
    }
    {
      auto d = parse_declarations(net_.system, DeclarationContext::system, system_types, diag_);
      c_.source_text = net_.system.text;
      c_.declare_all(d, *sc.system);
      system_decls.insert(system_decls.end(), d.begin(), d.end());
    }
    sc.type_names = system_types;
    build_processes(system_decls);
    check_unused_templates();
  }

 private:
  void add_builtins(Scope& s, TypeNames& names) {
    auto constant = [&](const char* n, std::int64_t v) {
      Symbol sym;
      sym.kind = Symbol::Kind::constant;
      sym.name = n;
      sym.type = with_qualifiers(make_integer(INT32_MIN, INT32_MAX), true, false);
      sym.value = v;
      s.symbols[n] = sym;
    };
    constant("INT8_MIN", -128);
    constant("INT8_MAX", 127);
    constant("UINT8_MAX", 255);
    constant("INT16_MIN", -32768);
    constant("INT16_MAX", 32767);
    constant("UINT16_MAX", 65535);
    constant("INT32_MIN", INT32_MIN);
    constant("INT32_MAX", INT32_MAX);
    auto type = [&](const char* n, std::int32_t lo, std::int32_t hi) {
      Symbol sym;
      sym.kind = Symbol::Kind::type;
      sym.name = n;
      sym.type = make_integer(lo, hi);
      s.symbols[n] = sym;
      names.insert(n);
    };
    type("int8_t", -128, 127);
    type("uint8_t", 0, 255);
    type("int16_t", -32768, 32767);
    type("uint16_t", 0, 65535);
    type("int32_t", INT32_MIN, INT32_MAX);
  }

  void check_name(const Text& where, const std::string& name, const char* what) {
    if (is_reserved_word(name)) {
      diag_.error(where.origin,
                  std::string(what) + " name '" + name + "' is a keyword of the declaration language");
    } else if (is_query_keyword(name)) {
      // Compatibility rule (see parser.hpp): accepted, since UPPAAL-TIGA 0.17
      // had no such keyword; UPPAAL 5 rejects the file.
      diag_.warning(where.origin, std::string(what) + " name '" + name +
                                      "' is a keyword of the UPPAAL 4.1+/5 query language; accepted as in "
                                      "UPPAAL-TIGA 0.17, but UPPAAL 5 will reject it (rename it for export)");
    }
  }

  void parse_template(std::size_t t) {
    const Template& tm = net_.templates[t];
    TemplateSyntax& ts = templates_[t];
    ts.type_names = c_.scopes().type_names;
    check_name(tm.name, tm.name.text, "template");
    check_template_name_is_new(t);
    ts.parameters = parse_parameters(tm.parameters, ts.type_names, diag_);
    ts.declarations =
        parse_declarations(tm.declarations, DeclarationContext::template_local, ts.type_names, diag_);
    ts.invariants.reserve(tm.locations.size());
    ts.edges.reserve(tm.edges.size());
    LabelParses parses(diag_);
    for (const Location& l : tm.locations) {
      if (l.name) check_name(*l.name, l.name->text, "location");
      ts.invariants.push_back(parses.expression(l.invariant, ts.type_names));
    }
    for (const Edge& e : tm.edges) {
      EdgeSyntax es;
      es.select = parse_select(e.select, ts.type_names, diag_);
      es.guard = parses.expression(e.guard, ts.type_names);
      es.sync = parse_sync(e.synchronisation, ts.type_names, diag_);
      es.update = parses.update(e.assignment, ts.type_names);
      ts.edges.push_back(std::move(es));
    }
  }

  // UPPAAL keeps templates and globals in one name space (libutap:
  // $Duplicate_definition), so a template may not reuse a global's or another
  // template's name; otherwise lookups would silently pick one of them.
  void check_template_name_is_new(std::size_t t) {
    const Template& tm = net_.templates[t];
    if (const Symbol* global = c_.scopes().global->find_local(tm.name.text)) {
      std::string previous = global->where.to_string();
      diag_.error(tm.name.origin, "template name '" + tm.name.text +
                                      "' is already declared in the global declarations" +
                                      (previous.empty() ? std::string() : " (at " + previous + ")"));
    }
    for (std::size_t s = 0; s < t; ++s)
      if (net_.templates[s].name.text == tm.name.text)
        diag_.error(tm.name.origin, "template '" + tm.name.text + "' is defined twice (template " +
                                        std::to_string(s + 1) + " has the same name)");
  }

  std::int32_t template_index(const std::string& name) const {
    for (std::size_t t = 0; t < net_.templates.size(); ++t)
      if (net_.templates[t].name.text == name) return static_cast<std::int32_t>(t);
    return -1;
  }

  void build_processes(const std::vector<Declaration>& decls) {
    auto& sc = c_.scopes();
    std::map<std::string, const InstantiationSyntax*> instantiations;
    const SystemLineSyntax* line = nullptr;
    for (const Declaration& d : decls) {
      if (d.kind == Declaration::Kind::instantiation) {
        const auto& i = *d.instantiation;
        if (instantiations.count(i.name))
          diag_.error(i.where, "process '" + i.name + "' is instantiated twice");
        instantiations[i.name] = &i;
      }
      if (d.kind == Declaration::Kind::system_line) {
        if (line) diag_.error(d.system_line->where, "a second system line");
        line = d.system_line.get();
      }
    }
    if (!line) {
      diag_.error(net_.system.origin, "expected a system line ('system P, Q;') in the system declarations");
      return;
    }
    std::set<std::string> listed;
    sys_.has_process_priorities = line->levels.size() > 1;
    if (sys_.has_process_priorities) c_.unanalysed("process priorities in the system line", line->where);
    for (std::size_t level = 0; level < line->levels.size(); ++level) {
      for (const SystemName& n : line->levels[level]) {
        if (!listed.insert(n.name).second) {
          diag_.error(n.where, "'" + n.name + "' appears twice in the system line");
          continue;
        }
        try {
          instantiate(n, instantiations, static_cast<std::int32_t>(level));
        } catch (const CompileError&) {
        }
      }
    }
    (void)sc;
  }

  void instantiate(const SystemName& n,
                   const std::map<std::string, const InstantiationSyntax*>& instantiations,
                   std::int32_t priority) {
    auto& sc = c_.scopes();
    const InstantiationSyntax* inst = nullptr;
    auto it = instantiations.find(n.name);
    std::int32_t t = -1;
    std::vector<ParameterSyntax> free;
    std::vector<const Expr*> arguments;
    std::vector<ExprPtr> implicit;  // arguments of an implicit instantiation `system T;`
    if (it != instantiations.end()) {
      inst = it->second;
      t = template_index(inst->template_name);
      if (t < 0) c_.error(inst->where, "unknown template '" + inst->template_name + "'");
      free = inst->parameters;
      for (const auto& a : inst->arguments) arguments.push_back(a.get());
    } else {
      t = template_index(n.name);
      if (t < 0) c_.error(n.where, "'" + n.name + "' is neither a template nor an instantiated process");
      free = templates_[static_cast<std::size_t>(t)].parameters;
      for (const auto& p : free) {
        auto e = std::make_unique<Expr>();
        e->kind = ExprKind::identifier;
        e->name = p.name;
        e->where = p.where;
        arguments.push_back(e.get());
        implicit.push_back(std::move(e));
      }
    }
    const TemplateSyntax& ts = templates_[static_cast<std::size_t>(t)];
    const SourceLocation& where = inst ? inst->where : n.where;
    if (arguments.size() != ts.parameters.size())
      c_.error(where, "template '" + net_.templates[static_cast<std::size_t>(t)].name.text + "' takes " +
                          std::to_string(ts.parameters.size()) + " argument(s), found " +
                          std::to_string(arguments.size()));
    // Ranges of the free parameters (auto-instantiation).
    std::vector<std::pair<std::int32_t, std::int32_t>> ranges;
    for (const ParameterSyntax& p : free) {
      c_.source_text = inst ? net_.system.text : net_.templates[static_cast<std::size_t>(t)].parameters.text;
      TypePtr ty = c_.apply_dimensions(c_.resolve_type(*p.type, *sc.system), p.dimensions, *sc.system);
      if (p.by_reference || !ty->is_value())
        c_.error(p.where, "cannot instantiate '" + n.name + "' automatically: parameter '" + p.name +
                              "' must be a bounded integer or scalar passed by value (give arguments with "
                              "'P = T(...);')");
      if (static_cast<std::int64_t>(ty->upper) - ty->lower > 10000)
        c_.error(p.where, "cannot instantiate '" + n.name + "' automatically: parameter '" + p.name +
                              "' has the unbounded range " + ty->describe());
      ranges.emplace_back(ty->lower, ty->upper);
    }
    std::int64_t count = 1;
    for (auto [lo, hi] : ranges) count *= (hi - lo + 1);
    if (count > 100000) c_.error(where, "too many processes from '" + n.name + "'");
    Symbol group;
    group.name = n.name;
    group.where = n.where;
    group.template_index = t;
    group.parameter_ranges = ranges;
    group.kind = free.empty() ? Symbol::Kind::process : Symbol::Kind::group;
    std::vector<std::int64_t> tuple(ranges.size());
    for (std::size_t k = 0; k < ranges.size(); ++k) tuple[k] = ranges[k].first;
    for (std::int64_t i = 0; i < count; ++i) {
      Scope* args = sc.make(sc.system);
      std::string name = n.name;
      if (!free.empty()) {
        name += "(";
        for (std::size_t k = 0; k < tuple.size(); ++k) {
          if (k) name += ",";
          name += std::to_string(tuple[k]);
          Symbol s;
          s.kind = Symbol::Kind::constant;
          s.name = free[k].name;
          s.type = with_qualifiers(make_integer(ranges[k].first, ranges[k].second), true, false);
          s.value = tuple[k];
          s.where = free[k].where;
          args->symbols[s.name] = s;
        }
        name += ")";
      }
      std::vector<Argument> bound;
      for (const Expr* a : arguments) bound.push_back({a, args});
      std::int32_t p = instantiate_process(t, name, bound, priority, inst ? &net_.system.text : nullptr);
      sys_.processes[static_cast<std::size_t>(p)].arguments = tuple;
      group.processes.push_back(p);
      if (group.kind == Symbol::Kind::process) group.index = p;
      for (std::size_t k = tuple.size(); k-- > 0;) {
        if (++tuple[k] <= ranges[k].second) break;
        tuple[k] = ranges[k].first;
      }
    }
    if (sc.system->find_local(n.name)) {
      diag_.error(n.where, "process name '" + n.name + "' clashes with a declaration of the same name");
    } else {
      sc.system->symbols[n.name] = group;
    }
  }

  // Binds the parameters of template `t` and compiles its declarations and
  // labels into a new process. `arguments[j] == nullptr` (unused templates)
  // binds a generic stand-in.
  std::int32_t instantiate_process(std::int32_t t, const std::string& name,
                                   const std::vector<Argument>& arguments, std::int32_t priority,
                                   const std::string* argument_text) {
    auto& sc = c_.scopes();
    const Template& tm = net_.templates[static_cast<std::size_t>(t)];
    const TemplateSyntax& ts = templates_[static_cast<std::size_t>(t)];
    auto index = static_cast<std::int32_t>(sys_.processes.size());
    Scope& ps = *sc.make(sc.global);
    ps.prefix = name + ".";
    ps.process = index;
    sc.process_scopes.push_back(&ps);
    Process proc;
    proc.name = name;
    proc.template_index = t;
    proc.template_name = tm.name.text;
    proc.priority = priority;
    sys_.processes.push_back(proc);

    for (std::size_t j = 0; j < ts.parameters.size(); ++j) {
      try {
        bind_parameter(ts.parameters[j], j < arguments.size() ? arguments[j] : Argument{}, ps, tm,
                       argument_text);
      } catch (const CompileError&) {
      }
    }
    c_.source_text = tm.declarations.text;
    c_.declare_all(ts.declarations, ps);

    Process& p = sys_.processes[static_cast<std::size_t>(index)];
    p.locations.reserve(tm.locations.size());
    p.edges.reserve(tm.edges.size());
    std::map<std::string, std::int32_t> location_index;
    for (std::size_t l = 0; l < tm.locations.size(); ++l) {
      const Location& loc = tm.locations[l];
      location_index[loc.id] = static_cast<std::int32_t>(l);
      CheckedLocation cl;
      cl.name = loc.internal_name;
      cl.urgent = loc.urgent;
      cl.committed = loc.committed;
      cl.document = &tm.locations[l];
      if (const auto& inv = ts.invariants[l]) {
        c_.source_text = loc.invariant.text;
        try {
          Mode m;
          m.context = "invariant";
          cl.invariant = c_.compile_constraint(*inv, ps, m, false);
          for (const auto& node : cl.invariant.nodes)
            if (node.kind == ConstraintNode::Kind::clock && node.clock.left.constant &&
                *node.clock.left.constant == 0)
              c_.error(
                  node.clock.where,
                  "an invariant may only bound clocks from above (x <= e, x < e); found a lower bound in '" +
                      cl.invariant.text + "'");
        } catch (const CompileError&) {
        }
      }
      if (!loc.exponential_rate.text.empty() &&
          loc.exponential_rate.text.find_first_not_of(" \t\r\n") != std::string::npos)
        c_.unanalysed("exponentialrate label (SMC)", loc.exponential_rate.origin);
      sys_.processes[static_cast<std::size_t>(index)].locations.push_back(std::move(cl));
    }
    auto init = location_index.find(tm.initial);
    if (init == location_index.end()) {
      if (sc.reported.insert("init:" + tm.name.text).second)
        diag_.error(tm.origin, "template '" + tm.name.text + "' has no initial location");
    } else {
      p.initial_location = init->second;
    }
    for (std::size_t k = 0; k < tm.edges.size(); ++k) {
      try {
        compile_edge(tm, ts, k, location_index, ps, index);
      } catch (const CompileError&) {
      }
    }
    return index;
  }

  void bind_parameter(const ParameterSyntax& param, const Argument& arg, Scope& ps, const Template& tm,
                      const std::string* argument_text) {
    auto& sc = c_.scopes();
    c_.source_text = tm.parameters.text;
    TypePtr ty = c_.apply_dimensions(c_.resolve_type(*param.type, *sc.global), param.dimensions, *sc.global);
    Type::Kind leaf = ty->leaf_kind();
    Symbol s;
    s.name = param.name;
    s.type = ty;
    s.where = param.where;
    if ((leaf == Type::Kind::clock || leaf == Type::Kind::channel) && !param.by_reference)
      c_.error(param.where, "clock and channel parameters must be references ('" + ty->describe() + " &" +
                                param.name + "')");
    if (leaf == Type::Kind::double_ || leaf == Type::Kind::string_) {
      c_.unanalysed(ty->describe() + " parameter '" + param.name + "'", param.where);
      s.kind = Symbol::Kind::unanalysed;
      c_.add_symbol(ps, s);
      return;
    }
    if (!arg.expression) {
      // Generic stand-in for checking an unused template.
      if (leaf == Type::Kind::clock) {
        s.kind = Symbol::Kind::clock;
        s.index = static_cast<std::int32_t>(sys_.clocks.size());
        for (std::int32_t k = 0; k < ty->slots; ++k)
          sys_.clocks.push_back({ps.prefix + param.name, ps.process, false, {}});
      } else if (leaf == Type::Kind::channel) {
        s.kind = Symbol::Kind::channel;
        s.index = static_cast<std::int32_t>(sys_.channels.size());
        for (std::int32_t k = 0; k < ty->slots; ++k)
          sys_.channels.push_back({ps.prefix + param.name, ty->broadcast, ty->urgent, std::nullopt, {}});
      } else if (ty->is_const && ty->is_value() && !param.by_reference) {
        s.kind = Symbol::Kind::constant;
        s.value = (ty->lower <= 0 && ty->upper >= 0) ? 0 : ty->lower;
      } else {
        std::vector<std::int32_t> init;
        struct Walker {
          std::vector<std::int32_t>& out;
          void walk(const Type& type) {
            if (type.is_value())
              out.push_back(type.lower <= 0 && type.upper >= 0 ? 0 : type.lower);
            else if (type.kind == Type::Kind::array)
              for (std::int32_t i = 0; i < type.size; ++i) walk(*type.element);
            else
              for (const auto& f : type.fields) walk(*f.type);
          }
        } w{init};
        w.walk(*ty);
        s.kind = Symbol::Kind::variable;
        s.space = Space::state;
        s.index = c_.allocate_state(ty, ps.prefix + param.name, init, ps.process, param.where);
      }
      c_.add_symbol(ps, s);
      return;
    }
    const Expr& a = *arg.expression;
    c_.source_text = argument_text ? *argument_text : tm.parameters.text;
    FrameBuilder fb;
    FrameBuilder* saved = c_.frame;
    c_.frame = &fb;
    Mode m;
    m.context = "template argument";
    Mode saved_mode = c_.mode;
    c_.mode = m;
    struct Restore {
      Compiler& c;
      FrameBuilder* f;
      Mode m;
      ~Restore() {
        c.frame = f;
        c.mode = m;
      }
    } restore{c_, saved, saved_mode};
    std::string pname = "parameter '" + param.name + "' of template '" + tm.name.text + "'";
    if (param.by_reference) {
      std::int32_t start = c_.pc();
      Operand o = c_.compile(a, *arg.scope);
      const Instruction last = c_.system().program.code.back();
      bool is_static = c_.pc() == o.start + 1 && (last.op == Op::address || last.op == Op::push);
      c_.truncate(start);
      if (!is_static)
        c_.error(a.where, "the argument for " + pname + " must be a variable with constant indices");
      if (leaf == Type::Kind::clock || leaf == Type::Kind::channel) {
        Operand::Kind want = leaf == Type::Kind::clock ? Operand::Kind::clock : Operand::Kind::channel;
        if (o.kind != want || !same_shape(*o.type, *ty) || o.type->leaf_kind() != leaf)
          c_.error(a.where, "expected a " + ty->describe() + " as argument for " + pname);
        s.kind = leaf == Type::Kind::clock ? Symbol::Kind::clock : Symbol::Kind::channel;
        s.index = last.a >> 3;
        if (leaf == Type::Kind::channel) {
          const Type* e = o.type.get();
          while (e->kind == Type::Kind::array) e = e->element.get();
          const Type* pe = ty.get();
          while (pe->kind == Type::Kind::array) pe = pe->element.get();
          if (e->broadcast != pe->broadcast || e->urgent != pe->urgent)
            c_.error(a.where, "channel kind mismatch for " + pname + ": argument is " + e->describe() +
                                  ", parameter is " + pe->describe());
        }
      } else {
        if (o.kind != Operand::Kind::address || !same_shape(*o.type, *ty))
          c_.error(a.where, "expected a variable of type " + ty->describe() + " as argument for " + pname);
        if (!o.assignable && !ty->is_const)
          c_.error(a.where, "the argument for the non-const reference " + pname + " is constant");
        s.kind =
            static_cast<Space>(last.a) == Space::constant ? Symbol::Kind::constant : Symbol::Kind::variable;
        s.space = static_cast<Space>(last.a);
        s.index = last.b;
        if (s.kind == Symbol::Kind::constant && ty->is_value())
          s.value = c_.system().program.constants.at(static_cast<std::size_t>(last.b));
      }
      c_.add_symbol(ps, s);
      return;
    }
    if (!ty->is_value()) c_.error(param.where, "array and struct parameters of templates must be references");
    std::int64_t v = c_.constant_value(a, *arg.scope, "the argument for " + pname);
    if (v < ty->lower || v > ty->upper)
      c_.error(a.where,
               "argument " + std::to_string(v) + " is out of the range " + ty->describe() + " of " + pname);
    if (ty->is_const) {
      s.kind = Symbol::Kind::constant;
      s.value = v;
    } else {
      s.kind = Symbol::Kind::variable;
      s.space = Space::state;
      s.index = c_.allocate_state(ty, ps.prefix + param.name, {static_cast<std::int32_t>(v)}, ps.process,
                                  param.where);
    }
    c_.add_symbol(ps, s);
  }

  void compile_edge(const Template& tm, const TemplateSyntax& ts, std::size_t k,
                    const std::map<std::string, std::int32_t>& location_index, Scope& ps,
                    std::int32_t process) {
    const Edge& e = tm.edges[k];
    const EdgeSyntax& es = ts.edges[k];
    auto src = location_index.find(e.source);
    auto dst = location_index.find(e.target);
    if (src == location_index.end() || dst == location_index.end()) {
      bool branch = false;
      for (const auto& b : tm.branchpoints)
        if (b.id == e.source || b.id == e.target) branch = true;
      if (branch) {
        c_.unanalysed("branchpoint (probabilistic edge)", e.origin);
      } else if (c_.scopes().reported.insert("edge:" + tm.name.text + std::to_string(k)).second) {
        diag_.error(e.origin, "edge refers to an unknown location");
      }
      return;
    }
    CheckedEdge ce;
    ce.source = src->second;
    ce.target = dst->second;
    ce.controllable = e.controllable;
    ce.document = &e;
    ce.document_index = static_cast<std::int32_t>(k);
    if (!e.probability.text.empty() && e.probability.text.find_first_not_of(" \t\r\n") != std::string::npos)
      c_.unanalysed("probability label (SMC)", e.probability.origin);
    Scope& scope = *c_.scopes().make(&ps);
    scope.prefix = ps.prefix;
    scope.process = ps.process;
    bool failed = false;
    c_.source_text = e.select.text;
    for (const SelectSyntax& s : es.select) {
      try {
        TypePtr ty = c_.resolve_type(*s.type, ps);
        if (!ty->is_value())
          c_.error(s.where, "a select variable needs a bounded integer range or scalar type");
        Selection sel;
        sel.name = s.name;
        sel.lower = ty->lower;
        sel.upper = ty->upper;
        sel.binding = ce.binding_count++;
        ce.selections.push_back(sel);
        Symbol sym;
        sym.kind = Symbol::Kind::variable;
        sym.name = s.name;
        sym.type = with_qualifiers(ty, true, false);
        sym.space = Space::binding;
        sym.index = sel.binding;
        sym.where = s.where;
        c_.add_symbol(scope, sym);
      } catch (const CompileError&) {
        failed = true;
      }
    }
    if (es.guard) {
      c_.source_text = e.guard.text;
      try {
        Mode m;
        m.context = "guard";
        ce.guard = c_.compile_constraint(*es.guard, scope, m, false);
      } catch (const CompileError&) {
        failed = true;
      }
    }
    if (es.sync) {
      c_.source_text = e.synchronisation.text;
      try {
        if (es.sync->direction == 0)
          c_.error(es.sync->where,
                   "expected '!' or '?' after the channel (CSP-style synchronisation is not supported)");
        Mode m;
        m.context = "synchronisation";
        ce.sync.channel = c_.compile_channel_root(*es.sync->channel, scope, m);
        ce.sync.direction = es.sync->direction == '!' ? Synchronisation::Direction::send
                                                      : Synchronisation::Direction::receive;
        if (c_.last_channel_type && c_.last_channel_type->urgent && ce.guard.has_clocks)
          c_.warning(es.sync->where,
                     "clock guard on an edge synchronising on an urgent channel (UPPAAL does not "
                     "allow delays to be forced this way; the guard is kept as written)");
      } catch (const CompileError&) {
        failed = true;
      }
    }
    c_.source_text = e.assignment.text;
    for (const ExprShared& u : es.update) {
      if (!u) continue;
      try {
        ce.update.steps.push_back(update_step(*u, scope));
        if (ce.update.steps.back().kind == UpdateStep::Kind::clock_reset) ce.update.resets_clocks = true;
      } catch (const CompileError&) {
        failed = true;
      }
    }
    (void)failed;
    sys_.processes[static_cast<std::size_t>(process)].edges.push_back(std::move(ce));
  }

  UpdateStep update_step(const Expr& u, Scope& scope) {
    UpdateStep step;
    if (u.kind == ExprKind::assignment && c_.mentions_clock(*u.operands[0], scope)) {
      if (u.op != Operator::assign)
        c_.error(u.where, "clocks can only be reset with '=' (found '" + std::string(spelling(u.op)) + "')");
      Mode m;
      m.context = "clock reset";
      step.kind = UpdateStep::Kind::clock_reset;
      step.clock = c_.compile_clock_root(*u.operands[0], scope, m);
      step.value = c_.compile_root(*u.operands[1], scope, m);
      return step;
    }
    Mode m;
    m.side_effects = true;
    m.context = "update";
    step.expression = c_.compile_root(u, scope, m);
    return step;
  }

  void check_unused_templates() {
    auto& sc = c_.scopes();
    std::set<std::int32_t> used;
    for (const auto& p : sys_.processes) used.insert(p.template_index);
    for (std::size_t t = 0; t < net_.templates.size(); ++t) {
      if (used.count(static_cast<std::int32_t>(t))) continue;
      // Check with generic parameters, then roll the storage back.
      auto variables = sys_.variables.size();
      auto ranges = sys_.program.state_ranges.size();
      auto clocks = sys_.clocks.size();
      auto channels = sys_.channels.size();
      auto processes = sys_.processes.size();
      auto scopes = sc.process_scopes.size();
      auto unanalysed = sys_.unanalysed.size();
      const Template& tm = net_.templates[t];
      std::vector<Argument> none(templates_[t].parameters.size());
      try {
        instantiate_process(static_cast<std::int32_t>(t), tm.name.text, none, 0, nullptr);
      } catch (const CompileError&) {
      }
      sys_.variables.resize(variables);
      sys_.program.state_ranges.resize(ranges);
      sys_.clocks.resize(clocks);
      sys_.channels.resize(channels);
      sys_.processes.resize(processes);
      sc.process_scopes.resize(scopes);
      sys_.unanalysed.resize(unanalysed);
      if (!sc.system->find_local(tm.name.text)) {
        Symbol s;
        s.kind = Symbol::Kind::template_;
        s.name = tm.name.text;
        s.template_index = static_cast<std::int32_t>(t);
        sc.system->symbols[s.name] = s;
      }
    }
  }

  const Network& net_;
  CheckedSystem& sys_;
  Diagnostics& diag_;
  Compiler c_;
  std::vector<TemplateSyntax> templates_;
};

}  // namespace

CheckedSystem check_network(const Network& network, Diagnostics& diagnostics) {
  CheckedSystem sys;
  SystemBuilder builder(network, sys, diagnostics);
  builder.build();
  return sys;
}

}  // namespace gotiga::models::language
