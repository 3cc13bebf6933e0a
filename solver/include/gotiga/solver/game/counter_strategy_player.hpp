#pragma once
// Plays the environment's counter-strategy of a lost game (extract_strategy
// of a GameResult with winning == false) against a random controller, on the
// same exact rational clocks as StrategyPlayer (strategy_player.hpp), to test
// the "no controller" verdict: whatever the controller does, no run may reach
// the goal (reachability) and every run must be kept from winning.
//
// The controller is random: at each point it takes an enabled controllable
// transition (or a forced environment transition, which acts as its own,
// docs/semantics.md) now, or waits for a random delay within the invariant,
// boundary instants included. The environment follows its strategy:
//   - reachability (the environment keeps the play outside the winning set):
//     it answers a controller move that would enter the winning set with one
//     of its moves at the same instant (ties go to the environment), and a
//     delay that would leave the losing set with a move at an instant before
//     (or at) the last losing one; otherwise it moves now and then at random
//     where its strategy allows a move;
//   - safety (the environment forces a bad state, layered): it takes its
//     rule's move where the rule says so, and waits where it says wait.
// A run that reaches the goal, or a point outside the environment's losing
// region, refutes the verdict; StrategyPlayer's outcomes name how it ended.

#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "gotiga/solver/game/game_solver.hpp"
#include "gotiga/solver/game/objective.hpp"
#include "gotiga/solver/game/strategy.hpp"
#include "gotiga/solver/game/strategy_player.hpp"

namespace gotiga::solver::game {

// How a counter-play ended, from the verdict's point of view.
enum class CounterPlayOutcome {
  violated,          // the stay (or safety) predicate failed: the environment won
  goal_not_reached,  // the run was cut (step limit) or nobody could move before the goal
  goal_reached,      // the controller reached the goal: the verdict "lost" is refuted
  left_losing,       // the run reached a point the solver calls winning for the controller
  // The environment kept the controller out only by moving at ever shorter
  // intervals (infinitely many moves in finite time): a win TIGA's semantics
  // allows (time divergence is not required), not a refutation.
  zeno,
};

[[nodiscard]] const char* counter_play_outcome_name(CounterPlayOutcome outcome);
// True when the run refutes the "no controller" verdict.
[[nodiscard]] bool refutes_verdict(CounterPlayOutcome outcome);

struct CounterPlay {
  PlayedRun run;  // the steps; run.outcome is max_steps, deadlock, objective_violated, goal_reached
                  // or left_strategy
  CounterPlayOutcome outcome = CounterPlayOutcome::goal_not_reached;
};

struct CounterPlayOptions {
  std::size_t max_steps = 10'000;
  // Probability that the controller moves now (when it can) rather than waits.
  double controller_move = 0.5;
  // Probability that the environment moves (where its strategy allows) without having to.
  double environment_move = 0.3;
};

class CounterStrategyPlayer {
 public:
  // `strategy` must be the environment's (Strategy::Player::environment) of
  // `result`; the graph, objective, result and strategy must outlive the player.
  CounterStrategyPlayer(ZoneGraph& graph, const Objective& objective, const GameResult& result,
                        const Strategy& strategy);
  ~CounterStrategyPlayer();
  CounterStrategyPlayer(const CounterStrategyPlayer&) = delete;
  CounterStrategyPlayer& operator=(const CounterStrategyPlayer&) = delete;

  CounterPlay play(std::mt19937_64& random, const CounterPlayOptions& options = {});

 private:
  struct StateCache;
  StateCache& cache(DiscreteId state);

  ZoneGraph& graph_;
  const Objective& objective_;
  const GameResult& result_;
  const Strategy& strategy_;
  std::unordered_map<DiscreteId, const StateStrategy*> rules_;
  std::unordered_map<DiscreteId, std::unique_ptr<StateCache>> caches_;
  std::int32_t horizon_ = 1;
};

// The environment won `play`: the objective was violated, or nobody could
// move and time could not pass before the goal. (A play cut at the step
// limit proves nothing.)
[[nodiscard]] bool environment_won(const CounterPlay& play);

// "counter-play SEED lets the controller win (...): the verdict is wrong, a
// bug of gotiga's", for a play with refutes_verdict(play.outcome).
[[nodiscard]] std::string refutation_text(std::uint64_t seed, const CounterPlay& play);

struct SeededPlayCounts {
  std::size_t plays = 0;
  std::size_t cut = 0;   // at options.max_steps
  std::size_t zeno = 0;  // CounterPlayOutcome::zeno
};

// The plays that explain a lost game: seeds 1, 2, ..., each play handed to
// `visit(seed, play)`, until `visit` returns false, `plays` plays were
// played or `max_total_steps` steps in all.
SeededPlayCounts play_seeded(CounterStrategyPlayer& player, const CounterPlayOptions& options,
                             std::size_t plays, std::size_t max_total_steps,
                             const std::function<bool(std::uint64_t, CounterPlay&)>& visit);

}  // namespace gotiga::solver::game
