#pragma once
// Played runs and timed words as they are printed (`gotiga simulate --show`,
// the first failing run of a summary).

#include <string>

#include "gotiga/mtl2ta/evaluator.hpp"
#include "gotiga/solver/game/strategy_player.hpp"
#include "gotiga/synthesis/run_checker.hpp"

namespace gotiga::report {

// The run, one line per step: delay, transition, mover, resulting state and clocks.
[[nodiscard]] std::string describe_run(solver::ZoneGraph& graph, const solver::game::PlayedRun& run);
// One line per position: "3. t=7/2 s_goto(m1,m2) {RAt(m2), Calibrated}".
[[nodiscard]] std::string word_text(const mtl2ta::TimedWord& word);
// The plant steps of the run (observer bookkeeping left out), readable.
[[nodiscard]] std::string plant_steps_text(solver::ZoneGraph& graph, const synthesis::RunChecker& checker,
                                           const solver::game::PlayedRun& run);

}  // namespace gotiga::report
