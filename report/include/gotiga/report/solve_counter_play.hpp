#pragma once
// Why a `control:` query of `gotiga solve` is lost (A<> q, A[ p U q ],
// A[ p W q ], A[] p): one play of the environment's counter-strategy
// (counter_strategy_player.hpp) that ends where the query's predicate fails,
// re-simulated step by step on exact clocks against the model's guards,
// invariants and resets, and against p and q, before it is printed. The
// plays are seeded and ranked, so the same game always gets the same play.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gotiga/solver/game/counter_strategy_player.hpp"
#include "gotiga/synthesis/loss_explanation.hpp"

namespace gotiga::report {

struct SolveCounterPlayStep {
  solver::game::Rational time;                    // absolute
  std::vector<synthesis::CounterPlayMove> moves;  // the edges of the transition (sender first)
  std::string state;                              // after the step: locations, variables and clocks
};

struct SolveCounterPlay {
  std::string violates;  // "the safety predicate p fails" or "the goal q is never reached"
  std::string start;     // the initial state
  std::vector<SolveCounterPlayStep> steps;
  solver::game::Rational end_time;
  std::string end_state;  // where the predicate fails (or nobody can move)
  std::uint64_t seed = 0;
};

struct SolveLossExplanation {
  std::optional<SolveCounterPlay> counter_play;
  std::size_t plays = 0;
  std::string unconfirmed;  // no counter-play was confirmed: why
  bool refuted = false;     // a play the controller won: "lost" is wrong (unconfirmed says which)
};

struct SolveExplanationOptions {
  std::size_t plays = 64;       // seeds 1..plays
  std::size_t max_steps = 300;  // per play; a play cut there is never printed
  std::size_t max_total_steps = 10'000;
};

// `result` must be a lost game (winning == false, no limit) of `objective` on `graph`.
SolveLossExplanation explain_lost_query(solver::ZoneGraph& graph, const solver::game::Objective& objective,
                                        const solver::game::GameResult& result,
                                        const SolveExplanationOptions& options = {});

[[nodiscard]] std::string solve_loss_text(const SolveLossExplanation& loss);
// `"counter_play": {...}` or `"counter_play": null, "counter_play_note": "..."`.
[[nodiscard]] std::string solve_loss_json(const SolveLossExplanation& loss);

}  // namespace gotiga::report
