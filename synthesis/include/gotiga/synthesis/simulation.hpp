#pragma once
// Simulation of a solved game (`gotiga simulate`, docs/simulation.md): the
// controller's strategy of a won game played against a random environment,
// or the environment's counter-strategy of a lost game against a random
// controller, on exact rational clocks; every run checked (the objective,
// and with a RunChecker the MTL constraints by the reference evaluator and
// the program actions by the Golog interpreter). The results are counts and
// the runs worth showing; report/simulation.hpp prints them.

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "gotiga/solver/game/counter_strategy_player.hpp"
#include "gotiga/solver/game/strategy_player.hpp"
#include "gotiga/synthesis/run_checker.hpp"

namespace gotiga::synthesis {

struct SimulationOptions {
  std::size_t runs = 100;
  std::uint64_t seed = 1;
  std::size_t max_steps = 10'000;       // discrete steps per run (observer steps included)
  std::optional<std::size_t> keep_run;  // keep run number K (from 1) to show it
};

// One run of a won game and its checks.
struct PlayRecord {
  std::size_t index = 0;  // from 0
  solver::game::PlayedRun run;
  std::optional<RunCheck> check;  // with a RunChecker

  // The objective failed, or (with a RunChecker) a constraint, the program
  // trace or the final fluents.
  [[nodiscard]] bool failed() const { return run.failed() || (check && !check->ok()); }
};

struct PlaySummary {
  std::size_t runs = 0, steps = 0, positions = 0, failed_runs = 0;
  std::size_t goal = 0, safe = 0;
  // The latest instant at which a run reached the goal (none: no run did).
  std::optional<solver::game::Rational> latest_goal;
  // How varied the environment was: its moves, ties, steps at fractional instants.
  std::size_t environment_moves = 0, preemptions = 0, fractional = 0;
  std::map<std::string, std::size_t> objective_failures;  // by outcome
  std::map<std::string, std::size_t> constraint_violations;
  std::size_t not_a_trace = 0, fluent_mismatch = 0, stuck_in_observers = 0, timelocks = 0;
  std::size_t pending_at_end = 0;  // safety runs: obligations open when the run stops (not violations)
  std::optional<PlayRecord> kept, first_failure;
  double seconds = 0;  // wall-clock time of the plays
};

// A won game (result.winning): the controller's strategy against a random
// environment. `checker` may be null (a TIGA model's game).
PlaySummary play_strategy(solver::ZoneGraph& graph, const solver::game::Objective& objective,
                          const solver::game::GameResult& result, RunChecker* checker,
                          const SimulationOptions& options);

// One counter-play of a lost game and its checks.
struct CounterPlayRecord {
  std::size_t index = 0;  // from 0
  solver::game::CounterPlay play;
  std::optional<CounterPlayCheck> check;  // with a RunChecker

  // The run lets the controller win: the verdict "no controller" is wrong.
  [[nodiscard]] bool refutes() const {
    return solver::game::refutes_verdict(play.outcome) || (check && check->refutes());
  }
};

struct CounterPlaySummary {
  std::size_t runs = 0, steps = 0, positions = 0;
  std::size_t violated = 0, goal_not_reached = 0, zeno = 0, refuted = 0;
  std::map<std::string, std::size_t> constraint_violations;  // runs violating each constraint
  std::optional<CounterPlayRecord> kept, first_refutation;
  double seconds = 0;
};

// A lost game: the environment's counter-strategy against a random
// controller. Every run must keep the controller from winning: by the
// objective, and with a RunChecker by the reference evaluator at every
// position where the play may end.
CounterPlaySummary play_counter_strategy(solver::ZoneGraph& graph, const solver::game::Objective& objective,
                                         const solver::game::GameResult& result, RunChecker* checker,
                                         const SimulationOptions& options);

}  // namespace gotiga::synthesis
