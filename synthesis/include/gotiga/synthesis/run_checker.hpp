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

#include "gotiga/models/language/evaluator.hpp"
#include "gotiga/mtl2ta/evaluator.hpp"
#include "gotiga/solver/game/strategy_player.hpp"
#include "gotiga/synthesis/game.hpp"

namespace gotiga::synthesis {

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

  // Per position of `word`: the play may end there (the program is final,
  // or the goal holds).
  std::vector<bool> may_end;

  [[nodiscard]] bool ok() const {
    return violated.empty() && program_trace_ok && fluent_mismatches.empty() && !stuck_in_observers;
  }
};

// A run of the environment's counter-strategy (a lost game), judged without
// the game's observers: at every position where the play may end, the
// prefix must violate a constraint by the reference evaluator, and a run the
// observers call violated must violate one. Otherwise the run refutes "no
// controller".
struct CounterPlayCheck {
  RunCheck run;
  std::size_t end_positions = 0;             // positions where the play may end
  std::optional<std::size_t> satisfied_end;  // one whose prefix keeps every constraint
  bool violation_unconfirmed = false;        // observers say violated, the evaluator does not
  std::vector<std::string> violated;         // on the whole word

  [[nodiscard]] bool refutes() const {
    return satisfied_end.has_value() || violation_unconfirmed || !run.program_trace_ok;
  }
};

class RunChecker {
 public:
  // Compiles what it needs into game.system() (call it before a ZoneGraph is
  // built on the system). Throws models::InputError if an atom does not compile.
  explicit RunChecker(Game& game);
  // The same on `system`, a copy of game.system()'s network with processes
  // appended last (the time-optimal game's, solver/game/time_optimal.hpp),
  // so that every process, variable and clock of the game keeps its index:
  // runs of a graph on `system` are the game's runs plus the appended
  // processes' clocks, which the checks never read. Compiles into `system`
  // (before a ZoneGraph is built on it). Throws std::invalid_argument if
  // `system` does not extend the game's system so.
  RunChecker(Game& game, models::language::CheckedSystem& system);

  // `finished`: the run reached the goal (the word ends there, no obligation
  // may be open); otherwise constraints that fail only because an obligation
  // is still pending (the observer says so) are listed as pending.
  RunCheck check(solver::ZoneGraph& graph, const solver::game::PlayedRun& run, bool finished);
  // A counter-play (see CounterPlayCheck); `violated`: the game's objective
  // failed at the run's end.
  CounterPlayCheck check_counter_play(solver::ZoneGraph& graph, const solver::game::PlayedRun& run,
                                      bool violated);

  // A step of the observers' zero-time bookkeeping alone (no plant edge).
  [[nodiscard]] bool is_observer_step(solver::ZoneGraph& graph, const solver::game::PlayedStep& step) const;
  [[nodiscard]] bool is_observer_process(std::int32_t process) const;
  // A position of the word may be taken in `state`: the observers have settled.
  [[nodiscard]] bool settled(solver::ZoneGraph& graph, solver::DiscreteId state) const;
  // The program action recorded in `state` ("" without a program or for ACT_NONE).
  [[nodiscard]] std::string program_action(solver::ZoneGraph& graph, solver::DiscreteId state) const;
  // The program's ground fluents and Perf atoms, and their values in `state`.
  [[nodiscard]] std::vector<std::string> fluent_names() const;
  [[nodiscard]] std::vector<bool> fluent_values(solver::ZoneGraph& graph, solver::DiscreteId state);
  // The constraints' formulas by name (null if there is no such constraint).
  [[nodiscard]] const mtl2ta::Constraint* constraint(const std::string& name) const;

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

  Game& game_;
  models::language::CheckedSystem& system_;  // game_.system() or an extension of it
  models::language::Evaluator evaluator_;
  std::vector<AtomPredicate> atoms_;
  std::vector<Fluent> fluents_;
  std::vector<ConstraintInfo> constraints_;
  std::int32_t obs_turn_ = -1;
  std::int32_t program_action_ = -1;
  std::int32_t program_final_ = -1;
  std::optional<models::language::Constraint> goal_;  // the inputs' goal, compiled
  std::int32_t program_process_ = -1;
  std::vector<bool> observer_process_;
  std::vector<bool> program_edge_;  // per edge of the Program process
};

}  // namespace gotiga::synthesis
