#include "gotiga/synthesis/game.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <set>

#include "gotiga/golog/checker.hpp"
#include "gotiga/golog/pta.hpp"
#include "gotiga/importers/uppaal_xml.hpp"
#include "gotiga/models/declaration_edit.hpp"
#include "gotiga/models/label_edit.hpp"
#include "gotiga/models/language/parser.hpp"
#include "gotiga/models/spelling.hpp"
#include "gotiga/models/stopwatch.hpp"
#include "gotiga/models/text.hpp"
#include "gotiga/mtl2ta/grounding.hpp"
#include "gotiga/mtl2ta/local_atoms.hpp"
#include "gotiga/mtl2ta/parser.hpp"
#include "gotiga/solver/semantics/zone_graph.hpp"
#include "gotiga/synthesis/recheck.hpp"
#include "gotiga/synthesis/vocabulary.hpp"

namespace gotiga::synthesis {

namespace lang = models::language;

struct Game::Parts {
  Inputs inputs;
  std::optional<golog::CheckedProgram> program;
  std::optional<golog::Unfolding> unfolding;
  std::vector<mtl2ta::Constraint> constraints;
  mtl2ta::ObserverOptions observer_options;
  mtl2ta::ObserverSet observers;
  ObligationChoice obligation_choice;
  mtl2ta::CompositionReport composition;
  models::Network network;
  std::vector<TemplateOrigin> template_origins;
  std::vector<std::string> platform_globals;
  // The program's and platforms' templates as they were before the
  // composition instrumented them (what `part` draws), with their origins.
  std::vector<models::Template> input_templates;
  std::vector<TemplateOrigin> input_origins;
  std::string query;
  // Points into `network`: Parts never moves (Game holds it on the heap).
  lang::CheckedSystem system;
  lang::CheckedQuery objective;
  BuildTimes times;
};

Game::Game(std::unique_ptr<Parts> parts) : parts_(std::move(parts)) {}
Game::Game(Game&&) noexcept = default;
Game& Game::operator=(Game&&) noexcept = default;
Game::~Game() = default;

const Inputs& Game::inputs() const {
  return parts_->inputs;
}
const golog::CheckedProgram* Game::program() const {
  return parts_->program ? &*parts_->program : nullptr;
}
const golog::Unfolding* Game::unfolding() const {
  return parts_->unfolding ? &*parts_->unfolding : nullptr;
}
const std::vector<mtl2ta::Constraint>& Game::constraints() const {
  return parts_->constraints;
}
const mtl2ta::ObserverOptions& Game::observer_options() const {
  return parts_->observer_options;
}
const mtl2ta::ObserverSet& Game::observers() const {
  return parts_->observers;
}
const ObligationChoice& Game::obligation_choice() const {
  return parts_->obligation_choice;
}
const mtl2ta::CompositionReport& Game::composition() const {
  return parts_->composition;
}
const models::Network& Game::network() const {
  return parts_->network;
}
const std::vector<TemplateOrigin>& Game::template_origins() const {
  return parts_->template_origins;
}
const std::vector<std::string>& Game::platform_globals() const {
  return parts_->platform_globals;
}
const std::string& Game::query() const {
  return parts_->query;
}
const lang::CheckedSystem& Game::system() const {
  return parts_->system;
}
lang::CheckedSystem& Game::system() {
  return parts_->system;
}
const lang::CheckedQuery& Game::objective() const {
  return parts_->objective;
}
const BuildTimes& Game::times() const {
  return parts_->times;
}

namespace {

// "a[3]" -> "a", "Train(0).x" stays (locals are not globals anyway).
std::string base_name(const std::string& name) {
  return name.substr(0, name.find('['));
}

// Splits a platform's system declarations into what comes before and after
// the `system` line (instantiations, declarations; verbatim) and the
// processes it lists.
struct SystemParts {
  std::string declarations;
  std::vector<std::string> processes;
};

SystemParts split_system(const models::Network& platform, const std::string& file,
                         models::Diagnostics& diagnostics) {
  SystemParts parts;
  models::Diagnostics ignored;  // the platform has been checked already
  const models::SystemSection section = models::read_system_section(platform, ignored);
  if (!section.system_line) {
    diagnostics.error(platform.system.origin.file.empty() ? models::SourceLocation{file, 0, 0, "/nta/system"}
                                                          : platform.system.origin,
                      "the platform has no 'system' line naming its processes");
    return parts;
  }
  parts.declarations = models::trimmed(models::without_system_line(platform.system, section));
  if (section.has_priorities())
    diagnostics.error(platform.system.origin,
                      "the platform's system line uses process priorities ('<'), which timed games do not "
                      "support");
  parts.processes = section.processes();
  return parts;
}

// Clock constants the zones cannot represent (solver::check_clock_constants),
// at their positions in the platform's file.
void check_clock_constants(const lang::CheckedSystem& platform, models::Diagnostics& diagnostics) {
  auto check = [&](const auto& labels) {
    try {
      solver::check_clock_constants(labels);
    } catch (const solver::ModelError& e) {
      diagnostics.error(e.where(), e.what());
    }
  };
  for (const auto& process : platform.processes) {
    for (const auto& l : process.locations) check(l.invariant);
    for (const auto& e : process.edges) {
      check(e.guard);
      check(e.update);
    }
  }
}

// What the observers cannot read in an atom's expression `e`, for the
// message; "" if nothing. They are other templates, so `P.x` must be a
// location of P (tracked by a global the composition adds, which needs P's
// template to have no other instance), not a name local to P's template.
std::string unreadable_in_atom(const lang::Expr& e, const lang::CheckedSystem& plant) {
  if (e.kind == lang::ExprKind::member && !e.operands.empty() && e.operands[0]) {
    const lang::Expr& base = *e.operands[0];
    std::string process = base.kind == lang::ExprKind::identifier ? base.name : "";
    if (base.kind == lang::ExprKind::call && !base.operands.empty() && base.operands[0] &&
        base.operands[0]->kind == lang::ExprKind::identifier)
      process = base.operands[0]->name;  // P(1).x
    for (const auto& p : plant.processes) {
      if (p.name != process && p.name.rfind(process + "(", 0) != 0) continue;
      bool location = false;
      for (const auto& l : p.locations) location = location || l.name == e.name;
      if (!location)
        return "reads '" + process + "." + e.name +
               "', a name local to its template, which the observers cannot see; atoms may read global "
               "variables and clocks and test locations {P.l}";
      std::string instances;
      for (const auto& other : plant.processes)
        if (other.template_index == p.template_index)
          instances += (instances.empty() ? "" : ", ") + other.name;
      if (instances != p.name)
        return "tests a location of " + process + ", whose template " + p.template_name +
               " has several instances (" + instances + "); location atoms need a template instantiated once";
      break;
    }
  }
  for (const auto& o : e.operands)
    if (o)
      if (std::string found = unreadable_in_atom(*o, plant); !found.empty()) return found;
  return "";
}

// Where `name` is declared, for messages.
models::SourceLocation or_element(const models::SourceLocation& where, const std::string& file,
                                  const std::string& element) {
  return where.file.empty() ? models::SourceLocation{file, 0, 0, element} : where;
}

// The prefixes of the names gotiga generates: the game's observers, the
// re-check's fresh observers, the controller. No input may use them.
const std::vector<std::string>& reserved_prefixes() {
  static const std::vector<std::string> prefixes = {
      mtl2ta::ObserverNames{}.prefix, mtl2ta::ObserverNames{}.template_prefix, fresh_observer_names.prefix,
      fresh_observer_names.template_prefix, "gotiga_"};
  return prefixes;
}

void refuse_reserved(const std::string& name, const std::string& what, const models::SourceLocation& where,
                     models::Diagnostics& diagnostics) {
  for (const std::string& prefix : reserved_prefixes())
    if (name.rfind(prefix, 0) == 0) {
      diagnostics.error(where, what + " '" + name + "' begins with " + prefix +
                                   ", which is reserved for the names gotiga generates (observers obs_/Obs_, "
                                   "their re-check chk_/Chk_, the controller gotiga_)");
      return;
    }
}

// Every name of a platform that begins with a reserved prefix: globals,
// templates, their parameters and local declarations, locations.
void check_reserved_names(const models::Network& platform, const std::vector<models::DeclaredName>& globals,
                          lang::TypeNames& types, const std::string& file, models::Diagnostics& diagnostics) {
  for (const auto& g : globals) refuse_reserved(g.name, "the name", g.where, diagnostics);
  for (const auto& t : platform.templates) {
    refuse_reserved(t.name.text, "template", or_element(t.name.origin, file, "/nta/template"), diagnostics);
    models::Diagnostics ignored;
    for (const auto& p : lang::parse_parameters(t.parameters, types, ignored))
      refuse_reserved(p.name, "the parameter", p.where, diagnostics);
    lang::TypeNames local_types = types;
    for (const auto& d :
         models::declared_names(t.declarations, lang::DeclarationContext::template_local, local_types))
      refuse_reserved(d.name, "the name", d.where, diagnostics);
    for (const auto& l : t.locations) {
      const models::SourceLocation at = or_element(l.origin, file, "/nta/template/location");
      refuse_reserved(l.id, "the location id", at, diagnostics);
      if (l.name)
        refuse_reserved(l.name->text, "the location", or_element(l.name->origin, file, ""), diagnostics);
    }
  }
}

// Renames a template (and the references to it in `system`) if its name is taken.
void rename_template(models::Template& t, std::string& system, const std::string& new_name) {
  system = models::renamed(system, t.name.text, new_name);
  t.name.text = new_name;
  t.name.modified = true;
}

std::string fresh_name(const std::string& wanted, const std::set<std::string>& taken) {
  for (int k = 2;; ++k) {
    std::string candidate = wanted + "_" + std::to_string(k);
    if (!taken.count(candidate)) return candidate;
  }
}

// Adds one platform model to the plant. `names` holds every template and
// process name already used; `globals` the global names already declared.
void add_platform(models::Network& plant, std::vector<TemplateOrigin>& origins,
                  std::vector<std::string>& platform_globals, std::vector<models::Template>& input_templates,
                  std::vector<TemplateOrigin>& input_origins, std::vector<std::string>& processes,
                  std::string& system_declarations, std::set<std::string>& names,
                  std::map<std::string, std::string>& globals, const std::string& file, bool with_program,
                  models::Diagnostics& diagnostics) {
  models::Diagnostics local;
  models::Network platform = importers::read_uppaal_xml_file(file, local);
  if (!local.has_errors()) {
    // Each platform is a UPPAAL model of its own: check it alone first, so
    // that its errors point into its own file.
    lang::CheckedSystem alone = lang::check_network(platform, local);
    if (!local.has_errors()) {
      for (const auto& v : alone.variables)
        if (v.process < 0 && !v.meta) {
          const std::string name = base_name(v.name);
          if (std::find(platform_globals.begin(), platform_globals.end(), name) == platform_globals.end())
            platform_globals.push_back(name);
        }
      check_clock_constants(alone, local);
      // Global names must be distinct across the inputs (they share one
      // declaration scope); each clash is reported at this platform's declaration.
      lang::TypeNames types;
      std::vector<models::DeclaredName> declared =
          models::declared_names(platform.declarations, lang::DeclarationContext::global, types);
      for (const auto& d : models::declared_names(platform.system, lang::DeclarationContext::system, types))
        declared.push_back(d);
      check_reserved_names(platform, declared, types, file, local);
      std::set<std::string> own;  // (the platform alone has no duplicates)
      for (const auto& d : declared) {
        if (!own.insert(d.name).second) continue;
        const models::SourceLocation at = or_element(d.where, file, "/nta/declaration");
        if (names.count(d.name))
          local.error(at, "the platform declares '" + d.name +
                              "', which is the name of a template or process of an earlier input");
        auto [it, inserted] = globals.emplace(d.name, file);
        if (!inserted)
          local.error(
              at, "the platform declares '" + d.name + "', which " +
                      (it->second.empty() ? std::string("the program") : it->second) +
                      " declares too (global names must be distinct across the inputs" +
                      (it->second.empty() ? "; the program's are listed in docs/program-interface.md" : "") +
                      ")");
      }
    }
  }
  SystemParts parts;
  if (!local.has_errors()) parts = split_system(platform, file, local);
  diagnostics.merge(local);
  if (local.has_errors()) return;

  // Template names: the later input gives way. Templates share the global
  // scope with the earlier inputs' globals too (UPPAAL refuses a template
  // named like a global variable).
  std::set<std::string> taken = names;
  for (const auto& [name, owner] : globals)
    if (owner != file) taken.insert(name);
  for (models::Template& t : platform.templates) {
    if (!taken.count(t.name.text)) continue;
    const std::string renamed = fresh_name(t.name.text, taken);
    taken.insert(renamed);
    diagnostics.warning(
        t.name.origin.file.empty() ? models::SourceLocation{file, 0, 0, "/nta/template"} : t.name.origin,
        "template '" + t.name.text + "' of " + file + " is renamed '" + renamed +
            "': the name is taken by an earlier input");
    for (auto& p : parts.processes)
      if (p == t.name.text) p = renamed;
    rename_template(t, parts.declarations, renamed);
  }
  for (const auto& t : platform.templates) names.insert(t.name.text);
  for (const auto& p : parts.processes) {
    if (std::count(processes.begin(), processes.end(), p) > 0) {
      diagnostics.error(models::SourceLocation{file, 0, 0, "/nta/system"},
                        "process '" + p + "' of " + file + " has the name of a process of an earlier input");
      continue;
    }
    processes.push_back(p);
    names.insert(p);
  }
  for (const auto& t : platform.templates) {
    input_templates.push_back(t);
    input_origins.push_back(TemplateOrigin::platform);
  }
  if (with_program)
    // program_action is the action of the last *program* step
    // (docs/program-interface.md): a platform step is none.
    for (auto& t : platform.templates)
      for (auto& e : t.edges) models::append_update(e.assignment, "program_action = ACT_NONE");

  if (!models::trimmed(platform.declarations.text).empty())
    plant.declarations.text += "\n// ---- platform " + file + "\n" + platform.declarations.text + "\n";
  if (!parts.declarations.empty())
    system_declarations += "// ---- platform " + file + "\n" + parts.declarations + "\n";
  for (auto& t : platform.templates) {
    plant.templates.push_back(std::move(t));
    origins.push_back(TemplateOrigin::platform);
  }
}

// Identifier atoms of the constraints that are not fluents must be platform
// globals; a misspelt one is told the fluent or global it is closest to.
void check_identifier_atoms(const std::vector<mtl2ta::Constraint>& constraints,
                            const std::map<std::string, std::string>& globals,
                            const mtl2ta::Vocabulary& vocabulary, bool with_program,
                            models::Diagnostics& diagnostics) {
  std::vector<std::string_view> known;
  for (const auto& f : vocabulary.fluents) known.push_back(f.name);
  for (const auto& [name, file] : globals)
    if (!file.empty()) known.push_back(name);
  for (const auto& c : constraints)
    for (const auto& a : mtl2ta::atoms_of(*c.formula)) {
      if (a.kind != mtl2ta::AtomKind::identifier) continue;
      auto it = globals.find(a.name);
      if (it == globals.end() || it->second.empty()) {
        const auto close = models::closest_name(a.name, known);
        diagnostics.error(a.where, "'" + a.name + "' is neither " +
                                       std::string(with_program ? "a fluent of the program nor " : "") +
                                       "a global variable of a platform" +
                                       (close ? " (did you mean '" + *close + "'?)" : ""));
      }
    }
}

// Expression atoms `{...}` are UPPAAL predicates over the plant's globals,
// clocks and locations `P.l`, identifier atoms platform globals; each is
// compiled here once, with its position in the .mtl file. Template-local
// names (`Battery.b`) are refused: the observers, being other templates,
// cannot read them; so is a clock as an identifier atom (a clock is no
// proposition).
void check_plant_atoms(const std::vector<mtl2ta::Constraint>& constraints, lang::CheckedSystem& plant,
                       models::Diagnostics& diagnostics) {
  std::set<std::pair<int, int>> seen;  // line, column
  for (const auto& c : constraints)
    for (const auto& a : mtl2ta::atoms_of(*c.formula)) {
      const bool expression = a.kind == mtl2ta::AtomKind::expression;
      if ((!expression && a.kind != mtl2ta::AtomKind::identifier) ||
          !seen.insert({a.where.line, a.where.column}).second)
        continue;
      models::Text text;
      text.text = expression ? a.text : a.name;
      text.origin = expression ? a.text_where : a.where;
      models::Diagnostics local;
      const lang::Constraint compiled = lang::compile_predicate(plant, text, local);
      if (!local.has_errors() && !expression && compiled.has_clocks)
        local.error(a.where, "'" + a.name + "' is a clock, not a proposition: compare it in braces, as in {" +
                                 a.name + " > 3}");
      if (!local.has_errors() && expression) {
        const lang::ExprShared syntax = lang::parse_expression(text, {}, local);
        if (syntax) {
          if (const std::string problem = unreadable_in_atom(*syntax, plant); !problem.empty())
            local.error(a.where, "the atom '{" + a.text + "}' " + problem);
        }
      }
      if (!local.has_errors()) {
        try {
          solver::check_clock_constants(compiled);
        } catch (const solver::ModelError& e) {
          local.error(e.where(), e.what());
        }
      }
      diagnostics.merge(local);
    }
}

}  // namespace

models::Network Game::part(TemplateOrigin origin) const {
  const Parts& g = *parts_;
  models::Network n;
  n.format = g.network.format;
  n.declarations = g.network.declarations;
  std::vector<std::string> list;
  auto add = [&](const models::Template& t) {
    n.templates.push_back(t);
    list.push_back(t.name.text);
  };
  if (origin == TemplateOrigin::observer) {
    for (const auto& o : g.observers.observers) add(o.automaton);
  } else {
    for (std::size_t i = 0; i < g.input_templates.size(); ++i)
      if (g.input_origins[i] == origin) add(g.input_templates[i]);
  }
  n.system.text = list.empty() ? "" : models::system_line_text({list}) + "\n";
  return n;
}

Game build_game(const Inputs& inputs, models::Diagnostics& diagnostics) {
  if (inputs.program_file.empty() && inputs.platform_files.empty())
    throw models::InputError({}, "nothing to synthesise: neither a program nor a platform is given");
  if (!inputs.program_file.empty() && !inputs.goal.empty())
    throw models::InputError({},
                             "a goal is for synthesis without a program; with a program the goal is that "
                             "the program finishes (program_final)");
  auto game = std::make_unique<Game::Parts>();
  game->inputs = inputs;
  models::Diagnostics local;
  const bool with_program = !inputs.program_file.empty();

  // 1. The program automaton.
  auto start = std::chrono::steady_clock::now();
  models::Network& plant = game->network;
  plant.format = models::FormatVersion::flat_1_6;
  std::set<std::string> names;
  std::map<std::string, std::string> globals;  // name -> platform file ("" for the program)
  std::vector<std::string> processes;
  std::string system_declarations;
  if (with_program) {
    game->program = golog::load_program_file(inputs.program_file, local);
    golog::UnfoldOptions options;
    options.max_locations = inputs.max_program_locations;
    golog::PtaOptions pta_options;
    pta_options.ends_first_at_the_bound = true;
    golog::PtaResult pta = golog::translate(*game->program, options, local, pta_options);
    local.throw_if_errors();
    game->unfolding = std::move(pta.unfolding);
    {
      // Every name the program generates (fluents, objects, domains, ACT_*,
      // program_action, ...; docs/program-interface.md) is taken.
      lang::TypeNames types;
      for (const auto& d :
           models::declared_names(pta.network.declarations, lang::DeclarationContext::global, types))
        globals.emplace(d.name, "");
    }
    plant.declarations = pta.network.declarations;
    for (auto& t : pta.network.templates) {
      names.insert(t.name.text);
      game->input_templates.push_back(t);
      game->input_origins.push_back(TemplateOrigin::program);
      plant.templates.push_back(std::move(t));
      game->template_origins.push_back(TemplateOrigin::program);
    }
    processes.push_back("Program");
  }
  game->times.unfold = models::seconds_since(start);

  // 2. The platform models.
  start = std::chrono::steady_clock::now();
  for (const auto& file : inputs.platform_files)
    add_platform(plant, game->template_origins, game->platform_globals, game->input_templates,
                 game->input_origins, processes, system_declarations, names, globals, file, with_program,
                 local);
  local.throw_if_errors();

  plant.system.text = system_declarations + models::system_line_text({processes}) + "\n";
  plant.system.modified = true;

  // 3. The constraints, ground over the program's domains. Their
  // expression atoms are compiled against the plant (program and
  // platforms), so that their errors point into the .mtl file.
  if (!inputs.constraints_file.empty()) {
    mtl2ta::Vocabulary vocabulary;
    if (game->program) vocabulary = mtl_vocabulary(*game->program->theory);
    auto parsed = mtl2ta::parse_constraint_file(inputs.constraints_file, local);
    if (!local.has_errors()) game->constraints = mtl2ta::ground_all(parsed, vocabulary, local);
    // {Arm.x > 3}: the template-local names atoms read become globals
    // (after an error there, the identifier atoms are still checked).
    models::Diagnostics atom_locals;
    if (!local.has_errors()) mtl2ta::move_atom_locals(plant, game->constraints, atom_locals);
    if (!local.has_errors())
      check_identifier_atoms(game->constraints, globals, vocabulary, with_program, local);
    local.merge(atom_locals);
    if (!local.has_errors()) {
      // Checked before the composition changes the network it points into.
      lang::CheckedSystem alone = lang::check_network(plant, local);
      if (!local.has_errors()) check_plant_atoms(game->constraints, alone, local);
      for (std::size_t c = 1; c < alone.clocks.size(); ++c)
        if (alone.clocks[c].process < 0)
          game->observer_options.plant_clocks.insert(base_name(alone.clocks[c].name));
    }
    if (!local.has_errors()) {
      if (inputs.obligations > 0) {
        game->observer_options.obligations = inputs.obligations;
        game->obligation_choice =
            given_obligations(game->constraints, game->observer_options, inputs.obligations);
      } else {
        game->obligation_choice = choose_obligations(plant, game->constraints, game->observer_options,
                                                     inputs.obligations_cap, inputs.obligation_search_states);
        for (const auto& c : game->obligation_choice.constraints)
          game->observer_options.constraint_obligations[c.name] = c.obligations;
      }
    }
    if (!local.has_errors())
      game->observers = mtl2ta::compile_observers(game->constraints, local, game->observer_options);
    local.throw_if_errors();
  }

  // 4. Observers see every plant step (docs/observers.md).
  const std::size_t before = plant.templates.size();
  game->composition = mtl2ta::compose_observers(plant, game->observers, local);
  local.throw_if_errors();
  for (std::size_t i = before; i < plant.templates.size(); ++i)
    game->template_origins.push_back(TemplateOrigin::observer);

  // 5. The objective.
  if (with_program)
    game->query = mtl2ta::synthesis_query(game->observers, "program_final");
  else if (!inputs.goal.empty())
    game->query = mtl2ta::synthesis_query(game->observers, "(" + inputs.goal + ")");
  else
    game->query = "control: A[] !(" + game->observers.error_predicate() + ")";
  if (!inputs.objective_override.empty()) game->query = inputs.objective_override;
  models::Query q;
  q.formula.text = game->query;
  q.formula.origin =
      models::SourceLocation{inputs.goal.empty() ? "<objective>" : inputs.goal_origin, 0, 0, {}};
  q.comment.text = with_program ? "gotiga synth: no constraint is violated until the program has finished "
                                  "and no observer has an obligation pending"
                   : inputs.goal.empty() ? "gotiga synth: no constraint is ever violated"
                                         : "gotiga synth: no constraint is violated until the goal holds";
  plant.queries = {q};
  plant.had_queries_element = true;
  plant.source_file = "<synthesis game>";
  game->times.compose = models::seconds_since(start);

  // 6. Type-check the whole game; the goal on its own first, so that its
  // errors point into it rather than into the generated objective.
  game->system = lang::check_network(plant, local);
  if (!local.has_errors() && !inputs.goal.empty()) {
    models::Text goal;
    goal.text = inputs.goal;
    goal.origin = models::SourceLocation{inputs.goal_origin, 1, 1, {}};
    const lang::Constraint compiled = lang::compile_predicate(game->system, goal, local);
    if (!local.has_errors()) {
      try {
        solver::check_clock_constants(compiled);
      } catch (const solver::ModelError& e) {
        local.error(e.where(), e.what());
      }
    }
  }
  if (!local.has_errors()) {
    auto queries = lang::check_queries(game->system, plant.queries, local);
    if (!local.has_errors()) game->objective = std::move(queries.at(0));
  }
  local.throw_if_errors();
  diagnostics.merge(local);
  return Game(std::move(game));
}

}  // namespace gotiga::synthesis
