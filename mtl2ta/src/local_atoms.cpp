#include "gotiga/mtl2ta/local_atoms.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <set>

#include "gotiga/models/declaration_edit.hpp"
#include "gotiga/models/language/parser.hpp"
#include "gotiga/models/spelling.hpp"

namespace gotiga::mtl2ta {

namespace {

namespace lang = models::language;

bool identifier_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

// The byte range of the top-level declaration statement of `name` in a
// declarations text (from after the previous top-level ';' or '}' to its
// ';'), or none. `function` is set when `name` is followed by '('.
struct Statement {
  std::size_t begin = 0, end = 0;
  bool function = false;
};
std::optional<Statement> declaration_statement(std::string_view text, std::string_view name) {
  int braces = 0, parens = 0;
  std::size_t start = 0;
  std::optional<Statement> found;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 2, "//") == 0) {
      i = text.find('\n', i);
      if (i == std::string_view::npos) break;
      continue;
    }
    if (text.compare(i, 2, "/*") == 0) {
      i = text.find("*/", i + 2);
      if (i == std::string_view::npos) break;
      ++i;
      continue;
    }
    const char c = text[i];
    if (c == '{') ++braces;
    if (c == '}' && braces > 0 && --braces == 0 && !found) start = i + 1;
    if (c == '(') ++parens;
    if (c == ')' && parens > 0) --parens;
    if (c == ';' && braces == 0 && parens == 0) {
      if (found) {
        found->end = i + 1;
        return found;
      }
      start = i + 1;
    }
    if (!found && braces == 0 && parens == 0 && identifier_char(c) &&
        (i == 0 || !identifier_char(text[i - 1]))) {
      std::size_t j = i;
      while (j < text.size() && identifier_char(text[j])) ++j;
      const bool member = i > 0 && text[i - 1] == '.';
      if (!member && text.substr(i, j - i) == name) {
        std::size_t k = j;
        while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k]))) ++k;
        found = Statement{start, 0, k < text.size() && text[k] == '('};
        if (found->function) return found;
      }
      i = j - 1;
    }
  }
  return std::nullopt;
}

std::vector<std::string> names_declared(const std::string& text, lang::DeclarationContext context) {
  models::Text t;
  t.text = text;
  lang::TypeNames types;
  std::vector<std::string> names;
  for (const auto& d : models::declared_names(t, context, types)) names.push_back(d.name);
  return names;
}

// Every name written anywhere in the network: a fresh name must be none of them.
std::set<std::string> names_in(const models::Network& n) {
  std::set<std::string> names;
  const auto add = [&](const models::Text& t) {
    for (const auto& token : models::name_tokens(t.text)) names.emplace(token.name);
  };
  add(n.declarations);
  add(n.system);
  for (const auto& t : n.templates) {
    names.insert(t.name.text);
    add(t.parameters);
    add(t.declarations);
    for (const auto& l : t.locations) add(l.invariant);
    for (const auto& e : t.edges)
      for (const models::Text* x : {&e.select, &e.guard, &e.synchronisation, &e.assignment}) add(*x);
  }
  return names;
}

// Parameter names of a template: the last name of each comma-separated
// parameter, array sizes left out (`const int N, int &v[3]`: N, v).
std::set<std::string> parameter_names(const models::Template& t) {
  std::string text;
  int brackets = 0;
  for (const char c : t.parameters.text) {
    if (c == '[') ++brackets;
    if (brackets == 0) text += c;
    if (c == ']' && brackets > 0) --brackets;
  }
  std::set<std::string> names;
  std::size_t from = 0;
  while (from <= text.size()) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    const auto tokens = models::name_tokens(std::string_view(text).substr(from, comma - from));
    if (!tokens.empty()) names.emplace(tokens.back().name);
    from = comma + 1;
  }
  return names;
}

void rename_in_template(models::Template& t, const std::string& from, const std::string& to) {
  models::rename(t.declarations, from, to);
  for (auto& l : t.locations) models::rename(l.invariant, from, to);
  for (auto& e : t.edges)
    for (models::Text* x : {&e.select, &e.guard, &e.synchronisation, &e.assignment})
      models::rename(*x, from, to);
}

class Mover {
 public:
  Mover(models::Network& plant, models::Diagnostics& diagnostics)
      : plant_(plant), diagnostics_(diagnostics), taken_(names_in(plant)) {
    models::Diagnostics ignored;  // the plant's own check reports them
    section_ = models::read_system_section(plant, ignored);
    for (const auto& p : section_.processes()) processes_.push_back(p);
    for (const auto& name : names_declared(plant.declarations.text, lang::DeclarationContext::global))
      globals_.insert(name);
  }

  // The global that `process.member` reads, "" if the reference stays as
  // written (a location, a field of a global), or nullopt after an error.
  // `where`: the reference's position, `member_where`: its member's.
  std::optional<std::string> global_for(const std::string& process, const std::string& member,
                                        const models::SourceLocation& where,
                                        const models::SourceLocation& member_where) {
    const std::string key = process + "." + member;
    if (const auto it = moved_.find(key); it != moved_.end()) return it->second;
    if (globals_.count(process)) return std::string();
    bool known = false;
    for (const auto& p : processes_) known = known || p == process;
    if (!known) {
      std::vector<std::string_view> candidates(processes_.begin(), processes_.end());
      const auto close = models::closest_name(process, candidates);
      diagnostics_.error(where, "the atom reads '" + key + "', but the plant has no process named '" +
                                    process + "'" + (close ? " (did you mean '" + *close + "'?)" : ""));
      return std::nullopt;
    }
    const std::string template_name = section_.template_of(process);
    models::Template* t = nullptr;
    for (auto& candidate : plant_.templates)
      if (candidate.name.text == template_name) t = &candidate;
    if (!t) return std::string();  // the plant's own check reports it
    if (t->find_location_by_name(member)) return std::string();
    const std::vector<std::string> locals =
        names_declared(t->declarations.text, lang::DeclarationContext::template_local);
    bool declared = false;
    for (const auto& l : locals) declared = declared || l == member;
    if (!declared) {
      std::vector<std::string_view> candidates;
      for (const auto& l : t->locations)
        if (l.name) candidates.push_back(l.name->text);
      for (const auto& l : locals) candidates.push_back(l);
      const auto close = models::closest_name(member, candidates);
      diagnostics_.error(member_where, "the atom reads '" + key + "', but template " + template_name +
                                           " of process " + process +
                                           " has no location, variable or clock named '" + member + "'" +
                                           (close ? " (did you mean '" + *close + "'?)" : ""));
      return std::nullopt;
    }
    int instances = 0;
    for (const auto& i : section_.instantiations) instances += i->template_name == template_name;
    if (instances > 1 || (instances == 1 && !section_.instantiation(process))) {
      diagnostics_.error(where, "the atom reads '" + key + "', local to template " + template_name +
                                    ", which has several instances; atoms may read the locals of a "
                                    "template instantiated once");
      return std::nullopt;
    }
    const auto statement = declaration_statement(t->declarations.text, member);
    if (!statement || statement->function) {
      diagnostics_.error(where, "the atom reads '" + key + "', which is " +
                                    (statement ? "a function" : "not a variable or clock") + " of template " +
                                    template_name + "; atoms may read its variables and clocks");
      return std::nullopt;
    }
    const std::string text = t->declarations.text.substr(statement->begin, statement->end - statement->begin);
    const std::vector<std::string> names = names_declared(text, lang::DeclarationContext::template_local);
    // The declaration moves to the global scope: it must not need the template's parameters or other locals.
    const std::set<std::string> parameters = parameter_names(*t);
    const std::set<std::string> own(names.begin(), names.end());
    for (const auto& token : models::name_tokens(text)) {
      const std::string n(token.name);
      if (token.is_member || own.count(n)) continue;
      bool local = parameters.count(n) > 0;
      for (const auto& l : locals) local = local || l == n;
      if (local) {
        diagnostics_.error(where,
                           "the atom reads '" + key + "', whose declaration in template " + template_name +
                               " uses '" + n + "', " + (parameters.count(n) ? "a parameter" : "a local") +
                               " of the template; only a declaration that reads globals can be read by "
                               "an atom");
        return std::nullopt;
      }
    }
    // Every name the statement declares moves with it (`clock x, y;`).
    std::string moved = text;
    t->declarations.text.erase(statement->begin, statement->end - statement->begin);
    t->declarations.modified = true;
    for (const auto& n : names) {
      std::string global = process + "_" + n;
      for (int k = 2; taken_.count(global); ++k) global = process + "_" + n + "_" + std::to_string(k);
      taken_.insert(global);
      moved = models::renamed(moved, n, global);
      rename_in_template(*t, n, global);
      moved_[process + "." + n] = global;
      result_.push_back({process, n, global});
      for (auto& q : plant_.queries) {
        q.formula.text = models::with_member_replaced(q.formula.text, process, n, global);
        q.formula.modified = true;
      }
    }
    plant_.declarations.text += "\n// moved from template " + template_name + " (process " + process +
                                "): read by a constraint atom\n" + moved + "\n";
    plant_.declarations.modified = true;
    return moved_[key];
  }

  std::vector<MovedLocal> result_;

 private:
  models::Network& plant_;
  models::Diagnostics& diagnostics_;
  std::set<std::string> taken_;
  models::SystemSection section_;
  std::vector<std::string> processes_;
  std::set<std::string> globals_;
  std::map<std::string, std::string> moved_;  // "P.m" -> global
};

FormulaPtr rewritten(const FormulaPtr& f, Mover& mover) {
  if (f->op == Op::atom) {
    if (f->atom.kind != AtomKind::expression) return f;
    std::string text = f->atom.text;
    bool changed = false;
    for (const auto& m : models::member_references(f->atom.text)) {
      const models::SourceLocation where = f->atom.text_where.advanced(f->atom.text, m.begin);
      const models::SourceLocation member_where =
          f->atom.text_where.advanced(f->atom.text, m.end - m.member.size());
      const std::optional<std::string> global = mover.global_for(m.base, m.member, where, member_where);
      if (!global || global->empty()) continue;
      text = models::with_member_replaced(text, m.base, m.member, *global);
      changed = true;
    }
    if (!changed) return f;
    auto copy = std::make_shared<Formula>(*f);
    copy->atom.text = text;
    return copy;
  }
  std::vector<FormulaPtr> operands;
  bool changed = false;
  for (const auto& o : f->operands) {
    operands.push_back(rewritten(o, mover));
    changed = changed || operands.back() != o;
  }
  if (!changed) return f;
  auto copy = std::make_shared<Formula>(*f);
  copy->operands = std::move(operands);
  return copy;
}

}  // namespace

std::vector<MovedLocal> move_atom_locals(models::Network& plant, std::vector<Constraint>& constraints,
                                         models::Diagnostics& diagnostics) {
  Mover mover(plant, diagnostics);
  for (auto& c : constraints) c.formula = rewritten(c.formula, mover);
  return mover.result_;
}

}  // namespace gotiga::mtl2ta
