#include "gotiga/report/simulation.hpp"

#include <sstream>

#include "gotiga/models/text.hpp"
#include "gotiga/report/run.hpp"

namespace gotiga::report {

namespace game = solver::game;
using synthesis::CounterPlayRecord;
using synthesis::PlayRecord;

namespace {

// Why a run of a won game fails, one reason per line.
std::string failure_reasons(const PlayRecord& record) {
  std::vector<std::string> reasons;
  if (record.run.failed())
    reasons.push_back(std::string("objective: ") + game::run_outcome_name(record.run.outcome) + ": " +
                      record.run.message);
  if (const auto& check = record.check) {
    for (const auto& c : check->violated)
      reasons.push_back("constraint " + c + " is violated by the timed word (reference evaluator)");
    if (check->stuck_in_observers)
      reasons.push_back(
          "timelock inside the observers' zero-time evaluation of the last step: the strategy never lets "
          "the "
          "observers record it (time cannot pass, so the run cannot go on)");
    if (!check->program_trace_ok) reasons.push_back("program: " + check->program_reason);
    if (!check->fluent_mismatches.empty()) {
      std::string m;
      for (const auto& f : check->fluent_mismatches) m += (m.empty() ? "" : "; ") + f;
      reasons.push_back("final fluents differ from the Golog interpreter's: " + m);
    }
  }
  std::string text;
  for (const auto& reason : reasons) text += (text.empty() ? "" : "\n") + reason;
  return text;
}

std::string failure_text(const SimulationContext& context, const PlayRecord& record) {
  if (!context.checker) return describe_run(context.graph, record.run);
  std::string actions;
  for (const auto& a : record.check->program_actions) actions += (actions.empty() ? "" : ", ") + a;
  return "plant steps:\n" + plant_steps_text(context.graph, *context.checker, record.run) + "timed word:\n" +
         word_text(record.check->word) +
         "program actions: " + (actions.empty() ? std::string("none") : actions) + "\n";
}

std::string counter_play_text(const SimulationContext& context, const CounterPlayRecord& record) {
  if (!context.checker) return describe_run(context.graph, record.play.run);
  return "plant steps:\n" + plant_steps_text(context.graph, *context.checker, record.play.run) +
         "timed word:\n" + word_text(record.check->run.word);
}

// Why a counter-play refutes "no controller", each reason on its line, then the run.
std::string refutation_text(const SimulationContext& context, const CounterPlayRecord& record) {
  std::string text;
  const game::CounterPlay& play = record.play;
  if (game::refutes_verdict(play.outcome))
    text += std::string("the run ") + game::counter_play_outcome_name(play.outcome) + ": " +
            play.run.message + "\n";
  if (const auto& check = record.check) {
    if (check->satisfied_end)
      text += "the play could end at position " + std::to_string(*check->satisfied_end) +
              " with every constraint kept (reference evaluator): a controller would win this run\n";
    if (check->violation_unconfirmed)
      text += "the observers report a violation that the reference evaluator does not find\n";
    if (!check->run.program_trace_ok) text += "program: " + check->run.program_reason + "\n";
  }
  return text + counter_play_text(context, record);
}

void json_counts(std::ostream& out, const std::map<std::string, std::size_t>& counts) {
  bool first = true;
  for (const auto& [k, n] : counts) {
    out << (first ? "" : ", ") << models::json_quoted(k) << ": " << n;
    first = false;
  }
}

}  // namespace

std::string play_summary_text(const SimulationContext& context, const synthesis::PlaySummary& summary) {
  std::ostringstream out;
  if (const auto& kept = summary.kept) {
    out << "Run " << kept->index + 1 << ":\n";
    if (!context.checker || context.all_steps)
      out << describe_run(context.graph, kept->run);
    else
      out << "plant steps:\n" << plant_steps_text(context.graph, *context.checker, kept->run);
    if (context.checker) out << "timed word:\n" << word_text(kept->check->word);
  }
  std::size_t objective_failed = 0, violations = 0;
  for (const auto& [k, n] : summary.objective_failures) objective_failed += n;
  for (const auto& [k, n] : summary.constraint_violations) violations += n;
  out << "Query: " << models::one_line(context.query.formula) << "\n";
  out << "Simulated " << summary.runs << " runs (seed " << context.options.seed << "): " << summary.steps
      << " steps";
  if (context.checker) out << ", " << summary.positions << " timed-word positions";
  out << "\n";
  out << "  environment: " << summary.environment_moves << " moves (" << summary.preemptions
      << " at the instant the controller moved), " << summary.fractional << " steps at non-integer times\n";
  out << "  objective: " << summary.goal << " reached the goal";
  if (summary.safe) {
    out << ", " << summary.safe << " stayed safe";
    if (summary.timelocks)
      out << " (" << summary.timelocks << " of them ending where time cannot pass and nobody moves)";
  }
  out << ", " << objective_failed << " failed";
  for (const auto& [k, n] : summary.objective_failures) out << " [" << k << ": " << n << "]";
  out << "\n";
  if (context.checker) {
    const auto& constraints = context.game->constraints();
    out << "  constraints (MTL reference evaluator): " << violations << " violations";
    for (const auto& c : constraints) {
      auto it = summary.constraint_violations.find(c.name);
      out << (c.name == constraints.front().name ? " (" : ", ") << c.name << ": "
          << (it == summary.constraint_violations.end() ? 0 : it->second);
    }
    out << (constraints.empty() ? "" : ")") << "\n";
    if (summary.stuck_in_observers)
      out << "  " << summary.stuck_in_observers
          << " runs stuck inside the observers' evaluation of a step (a timelock that hides it)\n";
    if (summary.pending_at_end)
      out << "  " << summary.pending_at_end
          << " runs stopped with an obligation still open (not a violation)\n";
    if (context.game->program())
      out << "  program (Golog interpreter): " << summary.not_a_trace << " runs not a program trace, "
          << summary.fluent_mismatch << " with final fluents different\n";
  }
  if (const auto& failure = summary.first_failure) {
    out << summary.failed_runs << " of " << summary.runs << " runs FAIL. First failing run: #"
        << failure->index + 1 << "\n"
        << failure_reasons(*failure) << "\n"
        << failure_text(context, *failure);
  } else {
    out << "All runs pass.\n";
  }
  return out.str();
}

std::string play_summary_json(const SimulationContext& context, const synthesis::PlaySummary& summary,
                              int exit_code) {
  std::ostringstream out;
  out << "{\n  \"query\": " << models::json_quoted(models::one_line(context.query.formula))
      << ",\n  \"winning\": true"
      << ",\n  \"runs\": " << summary.runs << ",\n  \"seed\": " << context.options.seed
      << ",\n  \"steps\": " << summary.steps << ",\n  \"positions\": " << summary.positions
      << ",\n  \"environment_moves\": " << summary.environment_moves
      << ",\n  \"preemptions\": " << summary.preemptions
      << ",\n  \"fractional_steps\": " << summary.fractional << ",\n  \"goal_reached\": " << summary.goal
      << ",\n  \"safe\": " << summary.safe << ",\n  \"failed_runs\": " << summary.failed_runs
      << ",\n  \"objective_failures\": {";
  json_counts(out, summary.objective_failures);
  out << "},\n  \"constraint_violations\": {";
  json_counts(out, summary.constraint_violations);
  out << "},\n  \"not_a_program_trace\": " << summary.not_a_trace
      << ",\n  \"fluent_mismatches\": " << summary.fluent_mismatch
      << ",\n  \"stuck_in_observers\": " << summary.stuck_in_observers
      << ",\n  \"timelocks\": " << summary.timelocks << ",\n  \"pending_at_end\": " << summary.pending_at_end
      << ",\n  \"solve_seconds\": " << context.solve_seconds
      << ",\n  \"simulate_seconds\": " << summary.seconds;
  if (const auto& failure = summary.first_failure)
    out << ",\n  \"first_failure\": {\"run\": " << failure->index + 1
        << ", \"reason\": " << models::json_quoted(failure_reasons(*failure))
        << ", \"run_text\": " << models::json_quoted(failure_text(context, *failure)) << "}";
  out << ",\n  \"exit_code\": " << exit_code << "\n}\n";
  return out.str();
}

std::string counter_play_summary_text(const SimulationContext& context,
                                      const synthesis::CounterPlaySummary& summary) {
  std::ostringstream out;
  out << "Query: " << models::one_line(context.query.formula) << "\n"
      << "The game is lost: no controller exists. The environment's counter-strategy played against a "
         "random controller:\n";
  out << "Simulated " << summary.runs << " counter-plays (seed " << context.options.seed
      << "): " << summary.steps << " steps";
  if (context.checker) out << ", " << summary.positions << " timed-word positions";
  out << "\n  objective: " << summary.violated << " violated, " << summary.goal_not_reached
      << " never reached the goal (cut at the step limit, or nobody could move)\n";
  if (summary.zeno > 0)
    out << "  " << summary.zeno
        << " kept the controller out only by environment moves at ever shorter intervals (Zeno): the "
           "game is lost under TIGA's semantics, which does not require time to diverge\n";
  if (context.checker) {
    const auto& constraints = context.game->constraints();
    out << "  constraints (MTL reference evaluator): runs violating";
    for (std::size_t i = 0; i < constraints.size(); ++i) {
      auto it = summary.constraint_violations.find(constraints[i].name);
      out << (i == 0 ? " " : ", ") << constraints[i].name << ": "
          << (it == summary.constraint_violations.end() ? 0 : it->second);
    }
    out << (constraints.empty() ? " none (no constraints)" : "") << "\n";
  }
  if (const auto& kept = summary.kept)
    out << "Counter-play " << kept->index + 1 << ":\n" << counter_play_text(context, *kept);
  if (const auto& refutation = summary.first_refutation)
    out << summary.refuted << " of " << summary.runs
        << " counter-plays REFUTE the verdict (a gotiga bug). First: #" << refutation->index + 1 << "\n"
        << refutation_text(context, *refutation);
  else
    out << "Every counter-play keeps the controller from winning.\n";
  return out.str();
}

std::string counter_play_summary_json(const SimulationContext& context,
                                      const synthesis::CounterPlaySummary& summary, int exit_code) {
  std::ostringstream out;
  out << "{\n  \"query\": " << models::json_quoted(models::one_line(context.query.formula))
      << ",\n  \"winning\": false"
      << ",\n  \"counter_plays\": {\"runs\": " << summary.runs << ", \"seed\": " << context.options.seed
      << ", \"steps\": " << summary.steps << ", \"positions\": " << summary.positions
      << ", \"violated\": " << summary.violated << ", \"goal_not_reached\": " << summary.goal_not_reached
      << ", \"zeno\": " << summary.zeno << ", \"refuted\": " << summary.refuted
      << ", \"constraint_violations\": {";
  json_counts(out, summary.constraint_violations);
  out << "}";
  if (const auto& refutation = summary.first_refutation)
    out << ", \"first_refutation\": {\"run\": " << refutation->index + 1
        << ", \"text\": " << models::json_quoted(refutation_text(context, *refutation)) << "}";
  out << "},\n  \"solve_seconds\": " << context.solve_seconds
      << ",\n  \"simulate_seconds\": " << summary.seconds << ",\n  \"exit_code\": " << exit_code << "\n}\n";
  return out.str();
}

}  // namespace gotiga::report
