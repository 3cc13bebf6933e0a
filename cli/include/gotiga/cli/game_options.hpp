#pragma once
// The options of the commands that solve games (solve, synth, simulate),
// read one way: --algorithm, --order, --priority, --max-states,
// --max-successors (each where the command has it), --strategy, and the
// progress line on a terminal.

#include "gotiga/cli/command.hpp"
#include "gotiga/solver/game/solve_query.hpp"

namespace gotiga::cli {

// Throws models::InputError naming the option whose value is not one of its choices.
solver::game::QueryOptions game_query_options(const po::variables_map& vm);

// --strategy: "", "text", "json" or "dot"; with `table` (synth) also "table".
std::string strategy_format(const po::variables_map& vm, bool table = false);

// Shows "states N, waiting M, T s" on stderr while `options` solve, when
// stderr is a terminal and `enabled`; clears it when destroyed.
class SolveProgress {
 public:
  SolveProgress(solver::game::QueryOptions& options, bool enabled);
  ~SolveProgress();
  SolveProgress(const SolveProgress&) = delete;
  SolveProgress& operator=(const SolveProgress&) = delete;

 private:
  bool shown_ = false;
};

}  // namespace gotiga::cli
