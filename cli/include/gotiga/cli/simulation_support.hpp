#pragma once
// Checks of one simulated run of a synthesis game (`gotiga simulate`,
// docs/simulation.md) beyond the objective itself:
//   * the run as a timed word (one position per plant step, once the
//     observers have settled; docs/observers.md) satisfies every MTL
//     constraint by the reference evaluator (mtl2ta::holds);
//   * its program actions are a trace of the Golog program by the direct
//     interpreter, and the fluents of the network at the end equal the
//     interpreter's state after those actions.

#include <optional>
#include <string>
#include <vector>

#include "gotiga/cli/synthesis.hpp"
#include "gotiga/models/language/evaluator.hpp"
#include "gotiga/mtl2ta/evaluator.hpp"
#include "gotiga/solver/game/strategy_player.hpp"

namespace gotiga::cli {

struct RunCheck {
  mtl2ta::TimedWord word;
  std::vector<std::string> violated;  // constraints the word violates
  std::vector<std::string> pending;   // safety runs: constraints only open at the end (not violations)
  std::vector<std::string> program_actions;
  bool program_checked = false;                // the game has a program
  bool program_trace_ok = true;                // the actions are a trace (a prefix if the run did not finish)
  std::string program_reason;                  // why not
  std::vector<std::string> fluent_mismatches;  // "RAt(m1): network true, interpreter false"
  // The run ended before the observers had seen its last plant step (that
  // step's state is then the word's last position).
  bool last_step_unobserved = false;
  // ... because nobody moves inside the observers' zero-time evaluation: a
  // timelock the controller uses to keep a violation from being recorded.
  bool stuck_in_observers = false;

  [[nodiscard]] bool ok() const {
    return violated.empty() && program_trace_ok && fluent_mismatches.empty() && !stuck_in_observers;
  }
};

class SynthesisRunChecker {
 public:
  // Compiles what it needs into game.system (call it before a ZoneGraph is
  // built on the system). Throws models::InputError if an atom does not compile.
  explicit SynthesisRunChecker(SynthesisGame& game);

  // `finished`: the run reached the goal (the word ends there, no obligation
  // may be open); otherwise constraints that fail only because an obligation
  // is still pending (the observer says so) are listed as pending.
  RunCheck check(solver::ZoneGraph& graph, const solver::game::PlayedRun& run, bool finished);

  // One line per position: "3. t=7/2 s_goto(m1,m2) {RAt(m2), Calibrated}".
  [[nodiscard]] static std::string word_text(const mtl2ta::TimedWord& word);
  // The plant steps of the run (observer bookkeeping left out), readable.
  [[nodiscard]] std::string plant_steps_text(solver::ZoneGraph& graph,
                                             const solver::game::StrategyPlayer& player,
                                             const solver::game::PlayedRun& run) const;
  [[nodiscard]] bool is_observer_step(solver::ZoneGraph& graph, const solver::game::PlayedStep& step) const;

 private:
  struct AtomPredicate {
    std::string key;
    models::language::Constraint predicate;
  };
  struct Fluent {
    std::string name;
    models::language::Expression value;
  };
  struct ConstraintInfo {
    const mtl2ta::Constraint* constraint;
    std::int32_t pending = -1;  // state slot of obs_<name>_pending, -1 if none
  };

  [[nodiscard]] std::int64_t value(solver::ZoneGraph& graph, solver::DiscreteId state,
                                   const models::language::Expression& e);
  [[nodiscard]] std::int32_t slot(const std::string& variable) const;

  SynthesisGame& game_;
  models::language::Evaluator evaluator_;
  std::vector<AtomPredicate> atoms_;
  std::vector<Fluent> fluents_;
  std::vector<ConstraintInfo> constraints_;
  std::int32_t obs_turn_ = -1;
  std::int32_t program_action_ = -1;
  std::int32_t program_process_ = -1;
  std::vector<bool> observer_process_;
  std::vector<bool> program_edge_;  // per edge of the Program process
};

}  // namespace gotiga::cli
