#include "gotiga/mtl2ta/grounding.hpp"

#include <map>
#include <set>

#include "gotiga/models/spelling.hpp"

namespace gotiga::mtl2ta {

namespace {

using Binding = std::map<std::string, std::string>;  // variable → object

struct Grounder {
  const Vocabulary& vocabulary;
  models::Diagnostics& diags;
  bool ok = true;

  // Quantifiers ground their body once per object: an error in it is
  // reported once, for the first object, not once per grounded instance.
  std::set<std::string> reported;  // positions

  void error(const models::SourceLocation& where, std::string message) {
    ok = false;
    if (where.line > 0 && !reported.insert(where.to_string()).second) return;
    diags.error(where, std::move(message));
  }

  // " (did you mean 'x'?)" when `name` is a misspelling of one of `names`.
  static std::string did_you_mean(const std::string& name, const std::vector<std::string>& names) {
    const auto close = models::closest_name(name, std::vector<std::string_view>(names.begin(), names.end()));
    return close ? " (did you mean '" + *close + "'?)" : "";
  }

  // The names of `signatures`.
  static std::vector<std::string> names_of(const std::vector<Signature>& signatures) {
    std::vector<std::string> names;
    for (const auto& s : signatures) names.push_back(s.name);
    return names;
  }

  // What occ(..) may name: instant actions, and s_a / e_a of durative ones.
  std::vector<std::string> occurrence_names() const {
    std::vector<std::string> names = names_of(vocabulary.instant_actions);
    for (const char* prefix : {"s_", "e_"})
      for (const auto& s : vocabulary.durative_actions) names.push_back(prefix + s.name);
    return names;
  }

  // Resolves `t` (no arguments) to an object; checks it is in `domain`.
  std::optional<std::string> object(const Term& t, const std::string& domain, const Binding& b,
                                    const std::string& context) {
    if (!t.args.empty()) {
      error(t.where, "expected an object or a variable as argument of " + context + ", found the term '" +
                         t.name + "(...)'");
      return std::nullopt;
    }
    std::string name = t.name;
    if (auto it = b.find(name); it != b.end()) name = it->second;
    const Domain* d = vocabulary.domain_of_object(name);
    if (!d) {
      error(t.where, "'" + t.name + "' is neither a bound variable nor an object of the program's domains");
      return std::nullopt;
    }
    if (d->name != domain) {
      error(t.where,
            "'" + name + "' is an object of domain " + d->name + ", but " + context + " expects " + domain);
      return std::nullopt;
    }
    return name;
  }

  bool arguments(const std::vector<Term>& given, const Signature& sig, const Binding& b,
                 const std::string& context, const models::SourceLocation& where, std::vector<Term>& out) {
    if (given.size() != sig.parameter_domains.size()) {
      error(where, context + " takes " + std::to_string(sig.parameter_domains.size()) + " argument(s), " +
                       std::to_string(given.size()) + " given");
      return false;
    }
    for (std::size_t i = 0; i < given.size(); ++i) {
      auto o = object(given[i], sig.parameter_domains[i], b, context);
      if (!o) return false;
      out.push_back(Term{*o, {}, given[i].where});
    }
    return true;
  }

  // `Perf(a(..))` or `occ(a(..))`: the single argument is an action term.
  std::optional<Atom> action_atom(const Atom& a, const Binding& b) {
    Atom r;
    r.where = a.where;
    bool perf = a.name == "Perf";
    r.kind = perf ? AtomKind::perf : AtomKind::occurrence;
    if (a.args.size() != 1) {
      error(a.where, "expected exactly one action as the argument of " + a.name + ", as in " + a.name +
                         (perf ? "(pick(o1))" : "(s_pick(o1))"));
      return std::nullopt;
    }
    const Term& act = a.args[0];
    r.name = act.name;
    const Signature* sig = nullptr;
    if (perf) {
      sig = vocabulary.find_durative_action(act.name);
      if (!sig) {
        error(act.where, "'" + act.name + "' is not a durative action of the program (Perf needs one)" +
                             did_you_mean(act.name, names_of(vocabulary.durative_actions)));
        return std::nullopt;
      }
    } else {
      sig = vocabulary.find_instant_action(act.name);
      if (!sig && act.name.size() > 2 && (act.name.rfind("s_", 0) == 0 || act.name.rfind("e_", 0) == 0))
        sig = vocabulary.find_durative_action(act.name.substr(2));
      if (!sig) {
        error(act.where, "'" + act.name +
                             "' is not an action of the program (occ names an instant action, or the start "
                             "s_a / end e_a of a durative action a)" +
                             did_you_mean(act.name, occurrence_names()));
        return std::nullopt;
      }
    }
    if (!arguments(act.args, *sig, b, "action " + act.name, act.where, r.args)) return std::nullopt;
    return r;
  }

  std::optional<Atom> atom(const Atom& a, const Binding& b) {
    if (a.kind == AtomKind::expression) return a;
    if (a.name == "Perf" || a.name == "occ") return action_atom(a, b);
    Atom r;
    r.where = a.where;
    r.name = a.name;
    if (const Signature* sig = vocabulary.find_fluent(a.name)) {
      r.kind = AtomKind::fluent;
      if (!arguments(a.args, *sig, b, "fluent " + a.name, a.where, r.args)) return std::nullopt;
      return r;
    }
    if (!a.args.empty()) {
      error(a.where, "'" + a.name + "' is not a fluent of the program" +
                         did_you_mean(a.name, names_of(vocabulary.fluents)));
      return std::nullopt;
    }
    if (b.count(a.name) || vocabulary.domain_of_object(a.name)) {
      error(a.where, "'" + a.name +
                         "' is an object, not a formula (expected a fluent, Perf(..), occ(..), a "
                         "platform boolean or {expression})");
      return std::nullopt;
    }
    r.kind = AtomKind::identifier;  // a platform global boolean; checked against the network later
    return r;
  }

  FormulaPtr run(const FormulaPtr& f, const Binding& b) {
    switch (f->op) {
      case Op::atom: {
        auto a = atom(f->atom, b);
        if (!a) return make_constant(false);
        return make_atom(std::move(*a));
      }
      case Op::exists:
      case Op::forall: {
        const Domain* d = vocabulary.find_domain(f->domain);
        if (!d) {
          error(f->where, "unknown domain '" + f->domain +
                              "' in the quantifier (the program's domains: " + domain_list() + ")");
          return make_constant(false);
        }
        bool is_exists = f->op == Op::exists;
        std::vector<FormulaPtr> instances;
        for (const std::string& o : d->objects) {
          Binding inner = b;
          inner[f->variable] = o;
          instances.push_back(run(f->operands[0], inner));
        }
        if (instances.empty()) return make_constant(!is_exists, f->where);
        const std::size_t joints = instances.size() - 1;
        return make_junction(is_exists ? Op::disjunction : Op::conjunction, std::move(instances),
                             std::vector<models::SourceLocation>(joints, f->where));
      }
      default: {
        auto copy = std::make_shared<Formula>(*f);
        for (auto& o : copy->operands) o = run(o, b);
        return copy;
      }
    }
  }

  std::string domain_list() const {
    std::string s;
    for (const Domain& d : vocabulary.domains) s += (s.empty() ? "" : ", ") + d.name;
    return s.empty() ? "none" : s;
  }
};

void collect_atoms(const Formula& f, std::vector<Atom>& out, std::set<std::string>& seen) {
  if (f.op == Op::atom && seen.insert(f.atom.key()).second) out.push_back(f.atom);
  for (const auto& o : f.operands) collect_atoms(*o, out, seen);
}

}  // namespace

FormulaPtr ground(const FormulaPtr& formula, const Vocabulary& vocabulary, models::Diagnostics& diagnostics) {
  Grounder g{vocabulary, diagnostics, true, {}};
  FormulaPtr r = g.run(formula, {});
  return g.ok ? r : nullptr;
}

std::vector<Constraint> ground_all(const std::vector<Constraint>& constraints, const Vocabulary& vocabulary,
                                   models::Diagnostics& diagnostics) {
  std::vector<Constraint> out;
  for (const Constraint& c : constraints) {
    FormulaPtr f = ground(c.formula, vocabulary, diagnostics);
    if (f) out.push_back(Constraint{c.name, f, c.where});
  }
  return out;
}

std::vector<Atom> atoms_of(const Formula& formula) {
  std::vector<Atom> out;
  std::set<std::string> seen;
  collect_atoms(formula, out, seen);
  return out;
}

}  // namespace gotiga::mtl2ta
