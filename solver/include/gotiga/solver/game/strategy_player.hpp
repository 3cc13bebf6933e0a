#pragma once
// Plays a strategy (extract_strategy of a solved game) on concrete states —
// a discrete state and an exact rational clock valuation — against a random
// environment, to test it: every run of a controller strategy of a won game
// must satisfy the objective (docs/simulation.md).
//
// Each iteration the controller's rule for the current point says "take t
// now" or "wait". The environment (a seeded generator, no global state) then
// either lets the controller's move happen, moves itself with an enabled
// uncontrollable transition (also at the instant the controller moves: ties
// go to the environment), or — while the controller waits — lets time pass
// by a random delay within the invariant, up to the point where the
// controller's rule changes (boundary instants included). Where time cannot
// pass and the controller does not move, the environment must move (forced
// transitions, docs/semantics.md).
//
// Exactness: all guards, invariants and rule zones have integer constants,
// so along a delay the membership of every zone changes only when some clock
// reaches an integer. The player visits those instants and one point inside
// each open interval between them; clock values are multiples of 1/D with D
// a power of two, refined (doubled) only when an open interval between two
// such instants holds no multiple of 1/D, and reduced again when possible.

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "gotiga/solver/game/objective.hpp"
#include "gotiga/solver/game/strategy.hpp"
#include "gotiga/solver/semantics/zone_graph.hpp"

namespace gotiga::solver::game {

// An exact rational num/den (den > 0, reduced).
struct Rational {
  std::int64_t num = 0;
  std::int64_t den = 1;
  static Rational of(std::int64_t num, std::int64_t den);  // reduces
  [[nodiscard]] std::string to_string() const;             // "3", "7/2"
  friend bool operator==(const Rational&, const Rational&) = default;
};

// Clock k has the value numerators[k] / denominator; numerators[0] (the
// reference clock) is 0; the denominator is a power of two.
struct ClockValuation {
  std::int64_t denominator = 1;
  std::vector<std::int64_t> numerators;

  [[nodiscard]] Rational clock(std::size_t k) const { return Rational::of(numerators[k], denominator); }
};

// Exact membership (64-bit arithmetic; no limit on the clock values beyond that).
bool contains(const zones::DBM& zone, const ClockValuation& valuation);
bool contains(const zones::Federation& federation, const ClockValuation& valuation);

struct PlayedStep {
  Rational delay;  // time passed since the previous step (or the start)
  Rational time;   // absolute time of the step
  DiscreteId source = 0;
  std::uint32_t transition = 0;  // index in ZoneGraph::transitions(source)
  bool by_controller = false;    // a controllable move of the strategy; else the environment's
  bool preempted = false;        // the environment moved at the instant the controller wanted to
  DiscreteId target = 0;
  ClockValuation valuation;  // after the step
};

enum class RunOutcome {
  goal_reached,        // the goal q holds (won)
  safe,                // safety: max steps played, nothing violated (won)
  safe_deadlock,       // safety: nobody can move and time cannot pass, nothing violated (won)
  max_steps,           // reachability: the goal was not reached within the step limit
  deadlock,            // reachability: nobody can move and time cannot pass before the goal
  left_strategy,       // a reached point has no rule: the run left the strategy's winning set
  invalid_move,        // the rule names a transition that is not enabled at the point
  objective_violated,  // p (or the safety predicate) fails at a visited point or during a delay
};

[[nodiscard]] const char* run_outcome_name(RunOutcome outcome);
// Outcomes that mean the strategy failed the run.
[[nodiscard]] bool is_failure(RunOutcome outcome);

struct PlayedRun {
  DiscreteId initial = 0;
  ClockValuation initial_valuation;
  std::vector<PlayedStep> steps;
  RunOutcome outcome = RunOutcome::max_steps;
  std::string message;  // what happened at the end, for people
  // Where the run ended (after a final delay, if any).
  DiscreteId final_state = 0;
  ClockValuation final_valuation;
  Rational end_time;

  [[nodiscard]] bool failed() const { return is_failure(outcome); }
};

struct PlayOptions {
  std::size_t max_steps = 10'000;  // discrete steps per run
  // Probability that the environment moves (when it can) instead of letting
  // time pass or letting the controller's move happen.
  double environment_move = 0.3;
  // Probability that a delay goes all the way to where the controller acts
  // (or the invariant ends) rather than to a random earlier instant.
  double delay_to_end = 0.25;
};

// "x=3/2 y=0".
[[nodiscard]] std::string describe_valuation(const ZoneGraph& graph, const ClockValuation& valuation);

class StrategyPlayer {
 public:
  // The graph, objective and strategy must outlive the player. The strategy
  // must be the controller's (Strategy::Player::controller).
  StrategyPlayer(ZoneGraph& graph, const Objective& objective, const Strategy& strategy);
  ~StrategyPlayer();
  StrategyPlayer(const StrategyPlayer&) = delete;
  StrategyPlayer& operator=(const StrategyPlayer&) = delete;

  // One run from the initial state.
  PlayedRun play(std::mt19937_64& random, const PlayOptions& options = {});

 private:
  struct StateCache;
  StateCache& cache(DiscreteId state);

  ZoneGraph& graph_;
  const Objective& objective_;
  const Strategy& strategy_;
  std::unordered_map<DiscreteId, const StateStrategy*> rules_;
  std::unordered_map<DiscreteId, std::unique_ptr<StateCache>> caches_;
  std::int32_t horizon_ = 1;  // largest clock constant + 2: how far an unbounded wait is sampled
};

}  // namespace gotiga::solver::game
