#include "gotiga/synthesis/simulation.hpp"

#include <chrono>
#include <random>

#include "gotiga/models/stopwatch.hpp"
#include "gotiga/solver/game/strategy.hpp"

namespace gotiga::synthesis {

namespace game = solver::game;

namespace {

// Runs `play_one(summary, random, r)` for every run, timing all of them.
template <typename Summary, typename PlayOne>
Summary play_runs(const SimulationOptions& options, PlayOne play_one) {
  std::mt19937_64 random(options.seed);
  Summary summary;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t r = 0; r < options.runs; ++r) play_one(summary, random, r);
  summary.seconds = models::seconds_since(start);
  return summary;
}

}  // namespace

PlaySummary play_strategy(solver::ZoneGraph& graph, const game::Objective& objective,
                          const game::GameResult& result, RunChecker* checker,
                          const SimulationOptions& options) {
  const game::Strategy strategy = game::extract_strategy(graph, result);
  game::StrategyPlayer player(graph, objective, strategy);
  game::PlayOptions play_options;
  play_options.max_steps = options.max_steps;
  return play_runs<PlaySummary>(options, [&](PlaySummary& summary, std::mt19937_64& random, std::size_t r) {
    PlayRecord record{r, player.play(random, play_options), std::nullopt};
    const game::PlayedRun& run = record.run;
    ++summary.runs;
    summary.steps += run.steps.size();
    for (const auto& step : run.steps) {
      summary.environment_moves += !step.by_controller;
      summary.preemptions += step.preempted;
      summary.fractional += step.time.den != 1;
    }
    if (run.outcome == game::RunOutcome::goal_reached) {
      ++summary.goal;
      const game::Rational at = run.steps.empty() ? game::Rational{} : run.steps.back().time;
      if (!summary.latest_goal || at.num * summary.latest_goal->den > summary.latest_goal->num * at.den)
        summary.latest_goal = at;
    }
    if (!run.failed() && run.outcome != game::RunOutcome::goal_reached) ++summary.safe;
    if (run.outcome == game::RunOutcome::safe_deadlock) ++summary.timelocks;
    if (run.failed()) ++summary.objective_failures[game::run_outcome_name(run.outcome)];
    if (checker) {
      const RunCheck& check =
          record.check.emplace(checker->check(graph, run, run.outcome == game::RunOutcome::goal_reached));
      summary.positions += check.word.size();
      for (const auto& c : check.violated) ++summary.constraint_violations[c];
      summary.pending_at_end += !check.pending.empty();
      summary.stuck_in_observers += check.stuck_in_observers;
      summary.not_a_trace += !check.program_trace_ok;
      summary.fluent_mismatch += !check.fluent_mismatches.empty();
    }
    const bool failed = record.failed();
    summary.failed_runs += failed;
    if (options.keep_run && *options.keep_run == r + 1) summary.kept = record;
    if (failed && !summary.first_failure) summary.first_failure = std::move(record);
  });
}

CounterPlaySummary play_counter_strategy(solver::ZoneGraph& graph, const game::Objective& objective,
                                         const game::GameResult& result, RunChecker* checker,
                                         const SimulationOptions& options) {
  const game::Strategy strategy = game::extract_strategy(graph, result);
  game::CounterStrategyPlayer player(graph, objective, result, strategy);
  game::CounterPlayOptions play_options;
  play_options.max_steps = options.max_steps;
  return play_runs<CounterPlaySummary>(
      options, [&](CounterPlaySummary& summary, std::mt19937_64& random, std::size_t r) {
        CounterPlayRecord record{r, player.play(random, play_options), std::nullopt};
        const game::CounterPlay& play = record.play;
        ++summary.runs;
        summary.steps += play.run.steps.size();
        summary.violated += play.outcome == game::CounterPlayOutcome::violated;
        summary.goal_not_reached += play.outcome == game::CounterPlayOutcome::goal_not_reached;
        summary.zeno += play.outcome == game::CounterPlayOutcome::zeno;
        if (checker) {
          const CounterPlayCheck& check = record.check.emplace(checker->check_counter_play(
              graph, play.run, play.outcome == game::CounterPlayOutcome::violated));
          summary.positions += check.run.word.size();
          for (const auto& c : check.violated) ++summary.constraint_violations[c];
        }
        const bool refutes = record.refutes();
        summary.refuted += refutes;
        if (options.keep_run && *options.keep_run == r + 1) summary.kept = record;
        if (refutes && !summary.first_refutation) summary.first_refutation = std::move(record);
      });
}

}  // namespace gotiga::synthesis
