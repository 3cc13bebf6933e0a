#pragma once
// One simulated run as a timeline (SVG, or an HTML page with the SVG inline):
// the program's actions as bars from start to end, one lane per platform
// process showing its location over time, and below them, per MTL constraint,
// whether the run so far satisfies it (the reference evaluator on each
// prefix of the run's timed word). The time axis is in the model's units.
// The run is first turned into a Timeline (plain data), which is then drawn
// as SVG, or as a self-contained HTML page embedding that SVG.

#include <string>
#include <vector>

#include "gotiga/solver/game/strategy_player.hpp"
#include "gotiga/synthesis/game.hpp"
#include "gotiga/synthesis/run_checker.hpp"

namespace gotiga::report {

struct TimelineSpan {
  std::string label;
  solver::game::Rational start, end;
  bool open = false;  // an action still running when the run ends
};

struct TimelineLane {
  std::string name;
  std::vector<TimelineSpan> spans;  // in time order, each ending where the next starts
};

struct Timeline {
  std::string title;
  solver::game::Rational end;             // the run's last instant
  std::vector<TimelineSpan> actions;      // program actions (durative: s_ to e_; primitive: one instant)
  std::vector<TimelineLane> locations;    // one per platform process
  std::vector<TimelineLane> constraints;  // spans labelled "holds" or "fails"
};

// `game` and `check` are null for a TIGA model's game: then every process has
// a lane and there are no actions or constraints.
Timeline run_timeline(solver::ZoneGraph& graph, const solver::game::PlayedRun& run,
                      const synthesis::Game* game, const synthesis::RunCheck* check,
                      const std::string& title);

std::string timeline_svg(const Timeline& timeline);
// A page with the SVG inline and the timed word as a table; no external files or scripts.
std::string timeline_html(const Timeline& timeline);

}  // namespace gotiga::report
