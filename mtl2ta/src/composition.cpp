#include "gotiga/mtl2ta/composition.hpp"

#include <map>
#include <set>

#include "gotiga/models/declaration_edit.hpp"
#include "gotiga/models/label_edit.hpp"
#include "gotiga/models/language/expression_builder.hpp"
#include "gotiga/models/language/printer.hpp"
#include "gotiga/models/text.hpp"

namespace gotiga::mtl2ta {

namespace {

struct LocationRef {
  std::string process, location, template_name, variable;
};

}  // namespace

CompositionReport compose_observers(models::Network& plant, ObserverSet observers,
                                    models::Diagnostics& diagnostics, const CompositionOptions& options) {
  CompositionReport report;
  if (observers.observers.empty()) return report;
  models::SourceLocation where;
  where.file = plant.source_file;
  const std::string& prefix = observers.names.prefix;
  const std::string turn = observers.names.turn_variable(), step = observers.names.step_channel();

  // Names beginning with the prefix belong to the observers (protocol, verdicts, their locals).
  for (const models::NameToken& n : models::name_tokens(plant.declarations.text))
    if (n.name.size() > prefix.size() && n.name.starts_with(prefix)) {
      diagnostics.error(where, "the plant declares '" + std::string(n.name) + "': names beginning with " +
                                   prefix + " are reserved for the observers");
      return report;
    }
  std::vector<bool> is_plant(plant.templates.size(), options.plant_templates.empty());
  for (std::size_t t : options.plant_templates)
    if (t < is_plant.size()) is_plant[t] = true;

  // Location atoms {P.l}: find them in the observers' guards and updates.
  models::Diagnostics system_errors;  // the plant's own check reports them
  const models::SystemSection section = models::read_system_section(plant, system_errors);
  std::map<std::string, LocationRef> refs;  // "P.l" → ref
  for (const Observer& o : observers.observers)
    for (const auto& e : o.automaton.edges)
      for (const std::string* text : {&e.guard.text, &e.assignment.text})
        for (const models::MemberReference& m : models::member_references(*text)) {
          const std::string& p = m.base;
          const std::string& l = m.member;
          std::string key = p + "." + l;
          if (refs.count(key)) continue;
          std::string tname = section.template_of(p);
          const models::Template* t = plant.find_template(tname);
          if (!t) {
            diagnostics.error(where, "the constraint atom '" + key + "' names no process or template '" + p +
                                         "' of the plant");
            continue;
          }
          if (!t->find_location_by_name(l)) {
            diagnostics.error(where, "the constraint atom '" + key + "': template " + tname +
                                         " has no location named '" + l + "'");
            continue;
          }
          int count = 0;
          for (const auto& i : section.instantiations) count += i->template_name == tname;
          if (count > 1 || (count == 1 && !section.instantiation(p))) {
            diagnostics.error(where, "the constraint atom '" + key + "': template " + tname +
                                         " has several instances; name the process of a template that is "
                                         "instantiated once");
            continue;
          }
          refs[key] = LocationRef{p, l, tname, prefix + "at_" + p + "_" + l};
        }
  if (diagnostics.has_errors()) return report;

  std::string decl = "\n" + observers.declarations();
  for (const auto& [key, r] : refs) {
    const models::Template* t = plant.find_template(r.template_name);
    const models::Location* l = t->find_location_by_name(r.location);
    decl += "bool " + r.variable + " = " + (t->initial == l->id ? "true" : "false") + ";  // " + key + "\n";
    report.location_trackers.push_back(r.variable);
  }

  // Instrument the plant's edges: a plant step waits for the observers' turn and hands it to them.
  namespace lang = models::language;
  const std::string turn_is_the_plants =
      lang::print(*lang::comparison(lang::Operator::equal, lang::identifier(turn), lang::integer(0)));
  const std::string hand_over = lang::print(*lang::assignment(lang::identifier(turn), lang::integer(1)));
  for (std::size_t ti = 0; ti < plant.templates.size(); ++ti) {
    if (!is_plant[ti]) continue;
    models::Template& t = plant.templates[ti];
    std::vector<const LocationRef*> tracked;
    for (const auto& [key, r] : refs)
      if (r.template_name == t.name.text) tracked.push_back(&r);
    std::map<std::string, std::string> finishes;  // earlier split location -> the step's target
    for (const SplitLocation& s : options.earlier_splits)
      if (s.template_index == ti) finishes[s.location] = s.target;
    std::vector<models::Edge> added;
    int split = 0;
    for (models::Edge& e : t.edges) {
      if (finishes.count(e.source)) continue;  // the second half of an observed step
      ++report.edges_instrumented;
      models::conjoin_guard(e.guard, turn_is_the_plants);
      const auto finished = finishes.find(e.target);
      const std::string& target = finished == finishes.end() ? e.target : finished->second;
      for (const LocationRef* r : tracked) {
        const models::Location* l = t.find_location_by_name(r->location);
        models::append_update(e.assignment, lang::print(*lang::assignment(lang::identifier(r->variable),
                                                                          lang::boolean(target == l->id))));
      }
      std::string sync = models::trimmed(e.synchronisation.text);
      if (sync.empty()) {
        e.synchronisation.text = step + "!";
        e.synchronisation.modified = true;
        models::append_update(e.assignment, hand_over);
      } else if (sync.back() == '!') {
        models::Location mid;
        mid.id = prefix + "split_" + t.name.text + "_" + std::to_string(++split);
        mid.internal_name = mid.id;
        mid.committed = true;
        mid.comment = "observer step after a synchronising edge";
        // The target's invariant, so that the first half is enabled exactly
        // where the whole edge is (an edge whose target invariant fails
        // after its update is not enabled; no time passes in between).
        if (const models::Location* to = t.find_location_by_id(e.target)) mid.invariant = to->invariant;
        t.locations.push_back(mid);
        models::Edge second;
        second.id = mid.id + "_e";
        second.source = mid.id;
        second.target = e.target;
        second.synchronisation.text = step + "!";
        second.controllable = false;  // forced, like the observers' chains
        added.push_back(second);
        report.split_locations.push_back({ti, mid.id, target});
        e.target = mid.id;
        models::append_update(e.assignment, hand_over);
        ++report.edges_split;
      }
    }
    t.edges.insert(t.edges.end(), added.begin(), added.end());
  }

  // Location references in the observers → tracker variables.
  for (Observer& o : observers.observers)
    for (auto& e : o.automaton.edges)
      for (models::Text* text : {&e.guard, &e.assignment})
        for (const auto& [key, r] : refs)
          text->text = models::with_member_replaced(text->text, r.process, r.location, r.variable);

  plant.declarations.text += decl;
  plant.declarations.modified = true;
  std::vector<std::string> names;
  for (const Observer& o : observers.observers) {
    plant.templates.push_back(o.automaton);
    names.push_back(o.template_name);
  }
  // Append the observer processes to the system line.
  if (!section.system_line) {
    diagnostics.error(where, "the plant has no 'system' line to add the observer processes to");
    return report;
  }
  if (section.has_priorities())
    diagnostics.warning(
        where, "the plant's system line uses priorities; the observers join its last priority class");
  models::add_processes(plant.system, section, names);
  return report;
}

// The goal conjoins "no violation" although the left side of the until says
// it already: TIGA's `A[ p U q ]` is strict, the state where `q` first holds
// need not satisfy `p`. The observers judge a plant step in the state after
// it, so without the conjunct a step that both finishes the program and
// violates a constraint (the last position of the word) would win.
std::string synthesis_query(const ObserverSet& observers, const std::string& final_predicate) {
  const std::string error = observers.error_predicate();
  std::string goal = final_predicate + " && " + observers.settled_predicate();
  if (!observers.observers.empty()) goal += " && !(" + error + ")";
  return "control: A[ !(" + error + ") U (" + goal + ") ]";
}

}  // namespace gotiga::mtl2ta
