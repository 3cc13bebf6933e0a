#pragma once
// The strategy of a synthesis game in the user's terms: per plant state the
// program configuration (its location and what holds), the platform's
// locations and booleans, then "wait while ..." and "do s_goto(m1,m2) when
// ...", with moves named by their program action or platform edge. Only the
// plant states the strategy can reach from the initial state are shown
// (synthesis::reachable_states_only, synthesis::plant_states_only), and
// states that print identically are listed once.

#include <string>
#include <utility>
#include <vector>

#include "gotiga/solver/game/strategy.hpp"
#include "gotiga/synthesis/game.hpp"

namespace gotiga::report {

struct ReadableStrategy {
  std::string text;
  std::size_t states = 0;   // plant states shown
  std::size_t omitted = 0;  // bookkeeping and already-lost states left out
};

ReadableStrategy readable_strategy(solver::ZoneGraph& graph, const synthesis::Game& game,
                                   const solver::game::Strategy& strategy);

// Per program step: one row per program location (the program's part of a
// state, in the automaton's order), the rest of the state, and each move the
// strategy's player starts there with when (the per-step table). Waiting is
// everything else; moves forced on the player are left out.
ReadableStrategy step_table(solver::ZoneGraph& graph, const synthesis::Game& game,
                            const solver::game::Strategy& strategy);

// Graphviz: one box per plant state (with where to wait), one arrow per move
// to the next plant state (after the observers' zero-time steps).
std::string strategy_dot(solver::ZoneGraph& graph, const synthesis::Game& game,
                         const solver::game::Strategy& strategy);

// The strategy as `synth --strategy FORMAT` prints it: "text" (readable_strategy),
// "table" (step_table), "json" (the states text shows, unmerged) or "dot";
// `text` is empty for another format.
ReadableStrategy synthesis_strategy(solver::ZoneGraph& graph, const synthesis::Game& game,
                                    const solver::game::Strategy& strategy, const std::string& format);

// The Graphviz files `synth --dot DIR` writes, as (file name, text): the
// program, the platform and the observers when the game has them, and the
// strategy.
std::vector<std::pair<std::string, std::string>> synthesis_dot_files(solver::ZoneGraph& graph,
                                                                     const synthesis::Game& game,
                                                                     const solver::game::Strategy& strategy);

// Writes synthesis_dot_files into directory `dir` (created if missing), each
// with its PNG image when Graphviz is installed; appends the files written to
// `written`. A missing Graphviz is a note, an image it cannot draw a warning.
// Throws models::InputError if the directory cannot be created.
void write_synthesis_dot_files(const std::string& dir, solver::ZoneGraph& graph, const synthesis::Game& game,
                               const solver::game::Strategy& strategy, std::vector<std::string>& written,
                               models::Diagnostics& diagnostics);

}  // namespace gotiga::report
