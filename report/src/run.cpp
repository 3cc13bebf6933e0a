#include "gotiga/report/run.hpp"

namespace gotiga::report {

namespace game = solver::game;

std::string describe_run(solver::ZoneGraph& graph, const game::PlayedRun& run) {
  std::string s = "start " + graph.describe_discrete(run.initial) + " " +
                  game::describe_valuation(graph, run.initial_valuation) + "\n";
  for (std::size_t k = 0; k < run.steps.size(); ++k) {
    const game::PlayedStep& step = run.steps[k];
    const solver::Transition& t = graph.transitions(step.source)[step.transition];
    s += std::to_string(k + 1) + ". t=" + step.time.to_string() + " (after " + step.delay.to_string() + ") " +
         (step.by_controller ? "controller"
          : step.preempted   ? "environment (preempting)"
                             : "environment") +
         ": " + game::transition_text(graph, t) + "\n   -> " + graph.describe_discrete(step.target) + " " +
         game::describe_valuation(graph, step.valuation) + "\n";
  }
  s += "end at t=" + run.end_time.to_string() + ": " + game::run_outcome_name(run.outcome) + ": " +
       run.message + "\n";
  return s;
}

std::string word_text(const mtl2ta::TimedWord& word) {
  std::string s;
  for (std::size_t k = 0; k < word.size(); ++k) {
    s += "  " + std::to_string(k) + ". t=" + word[k].time.to_string();
    if (!word[k].action.empty()) s += " " + word[k].action;
    s += " {";
    bool first = true;
    for (const auto& a : word[k].true_atoms) {
      s += (first ? "" : ", ") + a;
      first = false;
    }
    s += "}\n";
  }
  return s;
}

std::string plant_steps_text(solver::ZoneGraph& graph, const synthesis::RunChecker& checker,
                             const game::PlayedRun& run) {
  std::string s = "  start " + graph.describe_discrete(run.initial) + "\n";
  std::size_t n = 0;
  for (const auto& step : run.steps) {
    if (checker.is_observer_step(graph, step)) continue;
    // The plant's edges only: the observers' receiving edges are bookkeeping.
    solver::Transition t = graph.transitions(step.source)[step.transition];
    std::erase_if(t.edges,
                  [&](const solver::EdgeInstance& e) { return checker.is_observer_process(e.process); });
    s += "  " + std::to_string(++n) + ". t=" + step.time.to_string() + " " +
         (step.by_controller ? "controller"
          : step.preempted   ? "environment (at the controller's instant)"
                             : "environment") +
         ": " + game::transition_text(graph, t) + "  [" + game::describe_valuation(graph, step.valuation) +
         "]\n";
  }
  s += "  end at t=" + run.end_time.to_string() + ": " + game::run_outcome_name(run.outcome) + ": " +
       run.message + "\n";
  return s;
}

}  // namespace gotiga::report
