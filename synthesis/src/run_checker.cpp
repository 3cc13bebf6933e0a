#include "gotiga/synthesis/run_checker.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "gotiga/golog/interpreter.hpp"
#include "gotiga/mtl2ta/grounding.hpp"
#include "gotiga/solver/game/strategy.hpp"

namespace gotiga::synthesis {

namespace lang = models::language;
namespace game = solver::game;

namespace {

// `extension` keeps every process, variable and clock of `base` at its index.
void check_extends(const lang::CheckedSystem& base, const lang::CheckedSystem& extension) {
  auto prefix = [](const auto& shorter, const auto& longer) {
    return shorter.size() <= longer.size() &&
           std::equal(shorter.begin(), shorter.end(), longer.begin(),
                      [](const auto& a, const auto& b) { return a.name == b.name; });
  };
  if (!prefix(base.processes, extension.processes) || !prefix(base.variables, extension.variables) ||
      !prefix(base.clocks, extension.clocks))
    throw std::invalid_argument(
        "the run checker's system does not extend the synthesis game's (processes, variables and clocks "
        "must keep their indices)");
}

}  // namespace

RunChecker::RunChecker(Game& game) : RunChecker(game, game.system()) {}

RunChecker::RunChecker(Game& game, lang::CheckedSystem& system)
    : game_(game), system_(system), evaluator_(system.program) {
  if (&system != &game.system()) check_extends(game.system(), system);
  models::Diagnostics diagnostics;
  // The propositions of the word: every atom of the constraints, by its
  // UPPAAL expression over the combined network.
  std::map<std::string, std::string> atoms;
  for (const auto& c : game.constraints())
    for (const auto& a : mtl2ta::atoms_of(*c.formula)) atoms.emplace(a.key(), a.uppaal_expression());
  for (const auto& [key, expression] : atoms) {
    models::Text text;
    text.text = expression;
    text.origin = models::SourceLocation{"<atom " + key + ">", 0, 0, {}};
    atoms_.push_back({key, lang::compile_predicate(system, text, diagnostics)});
  }
  if (game.program()) {
    const golog::Theory& theory = *game.program()->theory;
    for (golog::AtomIndex i = 0; i < theory.atom_count(); ++i) {
      models::Text text;
      text.text = theory.uppaal_atom(i);
      text.origin = models::SourceLocation{"<fluent " + theory.atom_name(i) + ">", 0, 0, {}};
      fluents_.push_back({theory.atom_name(i), lang::compile_expression(system, text, diagnostics)});
    }
  }
  if (!game.program() && !game.inputs().goal.empty()) {
    models::Text text;
    text.text = game.inputs().goal;
    text.origin = models::SourceLocation{game.inputs().goal_origin, 0, 0, {}};
    goal_ = lang::compile_predicate(system, text, diagnostics);
  }
  diagnostics.throw_if_errors();
  obs_turn_ = slot("obs_turn");
  program_action_ = slot("program_action");
  if (game.program()) program_final_ = slot("program_final");
  if (const lang::Process* p = system.find_process("Program"); p && game.program()) {
    program_process_ = static_cast<std::int32_t>(p - system.processes.data());
    // A program step is an edge of the PTA that records its action; the
    // second half of an edge split by the observer composition is not.
    for (const auto& e : p->edges)
      program_edge_.push_back(e.document &&
                              e.document->assignment.text.find("program_action") != std::string::npos);
  }
  for (const auto& c : game.constraints()) {
    ConstraintInfo info{&c, -1};
    for (const auto& o : game.observers().observers)
      if (o.constraint_name == c.name && !o.pending_variable.empty()) info.pending = slot(o.pending_variable);
    constraints_.push_back(info);
  }
  // The appended processes (after the game's) are no observers.
  for (std::size_t k = 0; k < system.processes.size(); ++k) {
    const auto t = static_cast<std::size_t>(system.processes[k].template_index);
    observer_process_.push_back(k < game.system().processes.size() && t < game.template_origins().size() &&
                                game.template_origins()[t] == TemplateOrigin::observer);
  }
}

std::int32_t RunChecker::slot(const std::string& variable) const {
  const auto& vars = system_.variables;
  for (std::size_t k = 0; k < vars.size(); ++k)
    if (vars[k].name == variable) return static_cast<std::int32_t>(k);
  return -1;
}

std::int64_t RunChecker::value(solver::ZoneGraph& graph, solver::DiscreteId state,
                               const lang::Expression& e) {
  const auto locations = graph.store().locations(state);
  const auto variables = graph.store().variables(state);
  lang::EvaluationContext context;
  context.state = variables.data();
  context.locations = locations.data();
  context.location_count = static_cast<std::int32_t>(locations.size());
  return evaluator_.evaluate(e, context);
}

bool RunChecker::is_observer_step(solver::ZoneGraph& graph, const game::PlayedStep& step) const {
  const solver::Transition& t = graph.transitions(step.source)[step.transition];
  for (const auto& e : t.edges)
    if (!observer_process_[static_cast<std::size_t>(e.process)]) return false;
  return true;
}

bool RunChecker::settled(solver::ZoneGraph& graph, solver::DiscreteId state) const {
  return obs_turn_ < 0 || graph.store().variables(state)[static_cast<std::size_t>(obs_turn_)] == 0;
}

std::string RunChecker::program_action(solver::ZoneGraph& graph, solver::DiscreteId state) const {
  const auto& theory_program = game_.program();
  if (program_action_ < 0 || !theory_program) return "";
  const std::int32_t a = graph.store().variables(state)[static_cast<std::size_t>(program_action_)];
  return a > 0 ? theory_program->theory->step_name(static_cast<golog::StepId>(a - 1)) : "";
}

std::vector<std::string> RunChecker::fluent_names() const {
  std::vector<std::string> names;
  for (const auto& f : fluents_) names.push_back(f.name);
  return names;
}

std::vector<bool> RunChecker::fluent_values(solver::ZoneGraph& graph, solver::DiscreteId state) {
  std::vector<bool> values;
  for (const auto& f : fluents_) values.push_back(value(graph, state, f.value) != 0);
  return values;
}

const mtl2ta::Constraint* RunChecker::constraint(const std::string& name) const {
  for (const auto& info : constraints_)
    if (info.constraint->name == name) return info.constraint;
  return nullptr;
}

RunCheck RunChecker::check(solver::ZoneGraph& graph, const game::PlayedRun& run, bool finished) {
  RunCheck result;
  const auto& theory_program = game_.program();
  auto action_name = [&](solver::DiscreteId state) { return program_action(graph, state); };
  // A position: a state in which the observers have settled (after a plant
  // step, or the initial state once observed).
  auto settled = [&](solver::DiscreteId state) { return this->settled(graph, state); };
  auto observe = [&](solver::DiscreteId state, const game::ClockValuation& v, const game::Rational& time,
                     bool unsettled_too) {
    if (!unsettled_too && !settled(state)) return;
    mtl2ta::Position p;
    p.time = mtl2ta::Time(time.num, time.den);
    p.action = result.word.empty() ? "" : action_name(state);
    for (const auto& a : atoms_) {
      const bool holds = a.predicate.has_clocks ? game::contains(graph.evaluate(a.predicate, state), v)
                                                : graph.holds_discretely(a.predicate, state);
      if (holds) p.true_atoms.insert(a.key);
    }
    result.word.push_back(std::move(p));
    bool end = false;
    if (program_final_ >= 0)
      end = graph.store().variables(state)[static_cast<std::size_t>(program_final_)] != 0;
    else if (goal_)
      end = goal_->has_clocks ? game::contains(graph.evaluate(*goal_, state), v)
                              : graph.holds_discretely(*goal_, state);
    result.may_end.push_back(end);
  };
  observe(run.initial, run.initial_valuation, game::Rational{}, false);
  std::optional<golog::Interpreter> interpreter_storage;
  if (theory_program) interpreter_storage.emplace(*theory_program);
  std::vector<golog::StepId> trace;
  for (const auto& step : run.steps) {
    observe(step.target, step.valuation, step.time, false);
    if (program_process_ < 0) continue;
    const golog::Interpreter& interpreter = *interpreter_storage;
    const solver::Transition& t = graph.transitions(step.source)[step.transition];
    for (const auto& e : t.edges)
      if (e.process == program_process_ && program_edge_[static_cast<std::size_t>(e.edge)]) {
        const std::string name = action_name(step.target);
        result.program_actions.push_back(name);
        if (auto id = interpreter.find_step(name))
          trace.push_back(*id);
        else
          result.program_reason = "the program step '" + name + "' is not an action of the program";
      }
  }

  // A run that stops before the observers have seen its last plant step
  // (cut by the step limit, or stuck in their zero-time evaluation) still
  // took that step: its post-state is the last position. The observers only
  // write their own variables, so the plant's state is already final there.
  if (!settled(run.final_state)) {
    observe(run.final_state, run.final_valuation, run.end_time, true);
    result.last_step_unobserved = true;
    result.stuck_in_observers =
        run.outcome == game::RunOutcome::deadlock || run.outcome == game::RunOutcome::safe_deadlock;
  }
  if (!result.word.empty())
    for (const auto& info : constraints_) {
      if (mtl2ta::holds(*info.constraint->formula, result.word)) continue;
      const bool open = info.pending >= 0 &&
                        graph.store().variables(run.final_state)[static_cast<std::size_t>(info.pending)] != 0;
      (finished || !open ? result.violated : result.pending).push_back(info.constraint->name);
    }

  if (theory_program) {
    result.program_checked = true;
    const golog::Interpreter::Result r = interpreter_storage->run(trace);
    if (!result.program_reason.empty()) {
      result.program_trace_ok = false;
    } else if (!r.executable) {
      result.program_trace_ok = false;
      result.program_reason = "not a run of the program: " + r.reason;
    } else if (finished && !r.trace) {
      result.program_trace_ok = false;
      result.program_reason = "the run finished but the program is not in a final configuration: " + r.reason;
    }
    if (r.executable)
      for (std::size_t i = 0; i < fluents_.size(); ++i) {
        const bool network = value(graph, run.final_state, fluents_[i].value) != 0;
        const bool program = r.state.get(i);
        if (network != program)
          result.fluent_mismatches.push_back(fluents_[i].name + ": network " + (network ? "true" : "false") +
                                             ", interpreter " + (program ? "true" : "false"));
      }
  }
  return result;
}

CounterPlayCheck RunChecker::check_counter_play(solver::ZoneGraph& graph, const game::PlayedRun& run,
                                                bool violated) {
  CounterPlayCheck result;
  result.run = check(graph, run, false);
  const mtl2ta::TimedWord& word = result.run.word;
  for (const auto& info : constraints_)
    if (!word.empty() && !mtl2ta::holds(*info.constraint->formula, word))
      result.violated.push_back(info.constraint->name);
  result.violation_unconfirmed = violated && result.violated.empty();
  for (std::size_t k = 0; k < word.size(); ++k) {
    if (!result.run.may_end[k]) continue;
    ++result.end_positions;
    const mtl2ta::TimedWord prefix(word.begin(), word.begin() + static_cast<std::ptrdiff_t>(k + 1));
    const bool keeps_all =
        std::all_of(constraints_.begin(), constraints_.end(),
                    [&](const ConstraintInfo& c) { return mtl2ta::holds(*c.constraint->formula, prefix); });
    if (keeps_all) {
      result.satisfied_end = k;
      break;
    }
  }
  return result;
}

bool RunChecker::is_observer_process(std::int32_t process) const {
  return observer_process_[static_cast<std::size_t>(process)];
}

}  // namespace gotiga::synthesis
