#include "gotiga/golog/pta.hpp"

#include <functional>

#include "gotiga/models/declaration_edit.hpp"
#include "gotiga/models/label_edit.hpp"

namespace gotiga::golog {

namespace {

std::string dims(const Theory& t, const std::vector<DomainId>& params) {
  std::string s;
  for (DomainId d : params) {
    s += '[';
    s += std::to_string(t.domains()[d].objects.size());
    s += ']';
  }
  return s;
}

// Nested UPPAAL initialiser `{{a, b}, {c, d}}` of the atoms of one array.
std::string initialiser(const Theory& t, const std::vector<DomainId>& params,
                        const std::function<bool(std::size_t)>& value) {
  std::size_t flat = 0;
  std::function<std::string(std::size_t)> level = [&](std::size_t depth) -> std::string {
    if (depth == params.size()) return value(flat++) ? "true" : "false";
    std::string s = "{";
    for (std::size_t i = 0; i < t.domains()[params[depth]].objects.size(); ++i)
      s += (i ? ", " : "") + level(depth + 1);
    return s + "}";
  };
  return level(0);
}

// The upper bounds of the running actions' clocks: "c0 <= 4 && c1 <= 6"
// (`relation` "<="), or strictly below them (`relation` "<").
std::string bounds_of(const Theory& t, const Configuration& c, const char* relation) {
  std::string s;
  for (const auto& slot : c.clocks) {
    const ActionSchema& a = t.actions()[t.atom(slot.perf).owner];
    if (!s.empty()) s += " && ";
    s += 'c';
    s += std::to_string(slot.clock);
    s += ' ';
    s += relation;
    s += ' ';
    s += std::to_string(a.duration->upper);
  }
  return s;
}

}  // namespace

std::string pta_global_declarations(const Theory& t, bool initially_final) {
  std::string s =
      "// Program timed automaton of a Golog program (gotiga golog).\n// Domains: one constant per object.\n";
  for (const Domain& d : t.domains()) {
    s += "typedef int[0," + std::to_string(d.objects.size() - 1) + "] " + d.name + ";\n";
    for (std::size_t i = 0; i < d.objects.size(); ++i)
      s += "const int " + d.objects[i] + " = " + std::to_string(i) + ";\n";
  }
  s += "// Fluents: one bool per ground atom (closed world; rigid fluents are constants).\n";
  for (std::size_t f = 0; f < t.fluents().size(); ++f) {
    const Fluent& fl = t.fluents()[f];
    std::function<bool(std::size_t)> value;
    if (fl.rigid)
      value = [&](std::size_t i) { return static_cast<bool>(fl.rigid_values[i]); };
    else
      value = [&](std::size_t i) { return t.initial().get(fl.first_atom + static_cast<AtomIndex>(i)); };
    s += std::string(fl.rigid ? "const bool " : "bool ") + fl.name + dims(t, fl.params) + " = " +
         initialiser(t, fl.params, value) + ";\n";
  }
  bool any_perf = false;
  for (const ActionSchema& a : t.actions()) {
    if (a.kind != ActionKind::durative) continue;
    if (!any_perf) s += "// Perf(a(..)): the durative action a(..) is running.\n";
    any_perf = true;
    s += "bool Perf_" + a.name + dims(t, a.params) + " = " +
         initialiser(
             t, a.params,
             [&](std::size_t i) { return t.initial().get(a.first_perf_atom + static_cast<AtomIndex>(i)); }) +
         ";\n";
  }
  s += "// Actions: program_action is the action of the last program step (ACT_NONE before the first).\n";
  s += "const int ACT_NONE = 0;\n";
  for (StepId i = 0; i < t.steps().size(); ++i)
    s += "const int " + t.step_constant(i) + " = " + std::to_string(i + 1) + ";  // " + t.step_name(i) + "\n";
  s += "int[0," + std::to_string(t.steps().size()) + "] program_action = ACT_NONE;\n";
  s += "// program_final: the current configuration of the program is final.\n";
  s += std::string("bool program_final = ") + (initially_final ? "true" : "false") + ";\n";
  return s;
}

models::Network build_pta(const CheckedProgram& program, const Unfolding& u, const PtaOptions& pta_options) {
  const Theory& t = *program.theory;
  models::Network net;
  net.declarations.text = pta_global_declarations(t, u.configurations.at(0).final);

  models::Template tpl;
  tpl.name.text = "Program";
  if (u.clocks > 0) {
    std::string decl =
        "// Duration clocks, shared by durative actions that never run at the same time.\nclock ";
    for (int c = 0; c < u.clocks; ++c) decl += (c ? ", c" : "c") + std::to_string(c);
    tpl.declarations.text = decl + ";\n";
  }
  auto location_id = [](std::size_t i) { return "prog_L" + std::to_string(i); };
  tpl.locations.reserve(u.configurations.size());  // models::Edge/Location are large: no regrowth
  tpl.edges.reserve(u.transitions.size());
  for (std::size_t i = 0; i < u.configurations.size(); ++i) {
    const Configuration& c = u.configurations[i];
    models::Location& loc = tpl.locations.emplace_back();
    loc.id = location_id(i);
    loc.name = models::Text{"L" + std::to_string(i), std::nullopt, {}, false};
    loc.internal_name = "L" + std::to_string(i);
    loc.invariant.text = bounds_of(t, c, "<=");
    loc.comment = u.describe(i);
  }
  tpl.initial = location_id(0);

  for (std::size_t k = 0; k < u.transitions.size(); ++k) {
    const Transition& tr = u.transitions[k];
    const Configuration& from = u.configurations[tr.source];
    const Configuration& to = u.configurations[tr.target];
    const Step& st = t.steps()[tr.step];
    models::Edge& e = tpl.edges.emplace_back();
    e.id = "prog_E" + std::to_string(k);
    e.source = location_id(tr.source);
    e.target = location_id(tr.target);
    if (tr.guard_clock) {
      const Duration& d = *t.actions()[st.schema].duration;
      std::string c = "c" + std::to_string(*tr.guard_clock);
      e.guard.text = (d.lower > 0 ? c + " >= " + std::to_string(d.lower) + " && " : "") + c +
                     " <= " + std::to_string(d.upper);
    }
    std::string assign;
    auto add = [&](const std::string& a) { assign += (assign.empty() ? "" : ", ") + a; };
    for (AtomIndex a = 0; a < t.atom_count(); ++a)
      if (from.valuation.get(a) != to.valuation.get(a))
        add(t.uppaal_atom(a) + (to.valuation.get(a) ? " = true" : " = false"));
    add("program_action = " + t.step_constant(tr.step));
    add(std::string("program_final = ") + (to.final ? "true" : "false"));
    if (tr.reset_clock) add("c" + std::to_string(*tr.reset_clock) + " = 0");
    e.assignment.text = assign;
    e.comments.text = t.step_name(tr.step);
    e.controllable = st.kind != StepKind::end;  // the environment decides when an action ends
    if (pta_options.ends_first_at_the_bound && e.controllable && !from.clocks.empty())
      models::conjoin_guard(e.guard, bounds_of(t, from, "<"));
  }
  net.templates.push_back(std::move(tpl));
  net.system.text = models::system_line_text({{"Program"}}) + "\n";
  models::Query q;
  q.formula.text = "E<> program_final";
  q.comment.text = "The program can finish.";
  net.queries.push_back(std::move(q));
  net.had_queries_element = true;
  return net;
}

PtaResult translate(const CheckedProgram& program, const UnfoldOptions& options,
                    models::Diagnostics& diagnostics, const PtaOptions& pta_options) {
  PtaResult r{unfold(program, options, diagnostics), {}};
  r.network = build_pta(program, r.unfolding, pta_options);
  return r;
}

}  // namespace gotiga::golog
