#pragma once
// The options of the commands that solve games (solve, synth, simulate),
// read one way: --algorithm, --order, --priority, --max-states,
// --max-successors (each where the command has it) and --strategy.

#include "gotiga/cli/command.hpp"
#include "gotiga/solver/game/solve_query.hpp"

namespace gotiga::cli {

// Throws models::InputError naming the option whose value is not one of its choices.
solver::game::QueryOptions game_query_options(const po::variables_map& vm);

// --order (also `verify`'s): bfs or dfs.
solver::SearchOrder search_order(const po::variables_map& vm);

// --strategy: "", "text", "json" or "dot"; with `table` (synth) also "table".
std::string strategy_format(const po::variables_map& vm, bool table = false);

}  // namespace gotiga::cli
