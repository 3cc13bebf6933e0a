#pragma once
// The summaries of `gotiga simulate` (synthesis/simulation.hpp), as text for
// people and as JSON.

#include <string>

#include "gotiga/models/language/checked_system.hpp"
#include "gotiga/synthesis/game.hpp"
#include "gotiga/synthesis/simulation.hpp"

namespace gotiga::report {

// What a summary is about.
struct SimulationContext {
  solver::ZoneGraph& graph;
  const models::language::CheckedQuery& query;
  const synthesis::Game* game = nullptr;           // null: a TIGA model's game
  const synthesis::RunChecker* checker = nullptr;  // with `game`
  const synthesis::SimulationOptions& options;
  double solve_seconds = 0;
  bool all_steps = false;  // a kept run with the observers' zero-time bookkeeping
};

// A won game's plays; the kept run (if any) comes first.
std::string play_summary_text(const SimulationContext& context, const synthesis::PlaySummary& summary);
std::string play_summary_json(const SimulationContext& context, const synthesis::PlaySummary& summary,
                              int exit_code);

// A lost game's counter-plays.
std::string counter_play_summary_text(const SimulationContext& context,
                                      const synthesis::CounterPlaySummary& summary);
std::string counter_play_summary_json(const SimulationContext& context,
                                      const synthesis::CounterPlaySummary& summary, int exit_code);

}  // namespace gotiga::report
