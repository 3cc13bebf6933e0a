#pragma once
// The controller of a won timed game as a UPPAAL automaton, and its
// re-verification (docs/controller.md).
//
// build_controller() returns the closed loop: the plant, minimally
// instrumented, composed with a `Controller` template, as one
// models::Network that UPPAAL (and gotiga) can load. The plant's controllable
// edges fire only where the strategy says so (each is replaced by one copy
// per strategy rule piece, guarded by that state and zone); the Controller
// stops time where the strategy says "take" and lets it pass where it says
// "wait". Uncontrollable edges are never restricted. Strategy shapes that
// cannot be encoded exactly are refused (ControllerRefused), never
// approximated.
//
// recheck() model-checks the closed loop against the objective as plain
// queries with the project's own model checker.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "gotiga/models/document.hpp"
#include "gotiga/solver/game/game_solver.hpp"
#include "gotiga/solver/game/objective.hpp"
#include "gotiga/solver/game/strategy.hpp"

namespace gotiga::solver::game {

// A strategy or plant shape the controller export cannot encode exactly; the
// message names it.
class ControllerRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ControllerOptions {
  // Name of the controller template and process (a free name is chosen if
  // the plant already uses it).
  std::string controller_name = "Controller";
  // Where the strategy must act strictly before a bound x < c inside an open
  // time interval, give that piece the strict invariant x < c instead of
  // refusing. Such a closed loop is exact and our checker verifies it, but
  // UPPAAL warns about strict invariants and UPPAAL-TIGA refuses them: it is
  // for re-verification, not for a file (ClosedLoop::strict_invariants).
  bool strict_invariants = false;
  // Reachability, with strict_invariants: a take piece entered by a delay
  // that ends at a strict upper bound x < c gets the invariant x < c even
  // where the strategy has a rule at x == c. Without it the closed loop may
  // let time run through the piece to that rule, which the strategy never
  // does: a run it does not have, and one that can close a cycle (a move
  // back to an earlier point, taken again and again). With it the closed
  // loop follows the layered strategy exactly.
  bool strict_take_deadlines = false;
  // Reachability: where a take piece has an open lower end, take its move at
  // the closed point before it when the move leads into the strategy's
  // domain (fewer refusals without strict invariants). This can close a
  // zero-time cycle of such moves, which the recheck finds; a caller then
  // builds again without it.
  bool take_at_open_starts = true;
};

// One plain query of the re-verification and what it establishes.
struct RecheckQuery {
  std::string formula;  // e.g. "A<> Main.goal" (written into the closed loop's queries)
  std::string meaning;  // e.g. "every run of the closed loop reaches the goal"
  // model_checker: `formula` is checked with check_query. before_goal: a
  // search of the states reached before the goal (all states if there is no
  // goal) for a violation of the stay condition (stay_violation) or a state
  // where the controller finds no rule (domain_violation); `formula` is then
  // the UPPAAL query that says as much or more (it may also object to what
  // happens after the goal). All before_goal queries share one search.
  enum class Method { model_checker, before_goal };
  Method method = Method::model_checker;
  bool stay_violation = false;
  bool domain_violation = false;
  bool obligations = false;  // before_goal: also check ClosedLoop::obligations
};

// Where the controller stops time (an urgent "take" location, the bound of a
// wait zone) it relies on a move: at `points` of `location` (with no plant
// move pending) one of `moves` must be enabled. Federations over the plant's
// clocks (ClosedLoop::clock_names gives their names in the closed loop).
struct ControllerObligation {
  std::string location;
  zones::Federation points;
  zones::Federation moves;
  // The points lie on a strict upper bound x < c of the piece that the
  // strategy must leave before reaching (it has no rule there). Without strict
  // invariants the closed loop can only be exact if it never gets there; if
  // it does, the strategy needs an action inside an open time interval, and
  // the export is refused (RecheckResult::Status::refused).
  bool strict_bound = false;
  std::string bound;  // "x < 6", for the message
};

struct ClosedLoop {
  models::Network network;  // plant (instrumented) ∥ controller, queries = the recheck queries
  std::string controller;   // process name of the controller
  ObjectiveKind kind = ObjectiveKind::reachability;
  std::string objective;   // the control: query text
  std::string stay, goal;  // the objective's p and q as text ("" = true / false)
  std::vector<RecheckQuery> queries;
  std::vector<ControllerObligation> obligations;
  std::vector<std::string> clock_names;  // plant clock index -> clock of the closed loop (mirrors)
  // The strict invariants used (ControllerOptions::strict_invariants), as
  // "location: x < c"; empty when the closed loop has none.
  std::vector<std::string> strict_invariants;
  // Sizes, for reports.
  std::size_t controller_locations = 0;
  std::size_t controller_edges = 0;
  std::size_t plant_edge_copies = 0;  // guarded copies of controllable plant edges
  std::size_t strategy_states = 0;
};

// The closed loop for a controller strategy (strategy.player == controller)
// of the game `result` solved on `graph` against `objective`. The plant is
// graph.system().network. Throws ControllerRefused for shapes outside the
// exact encoding (and for environment strategies).
ClosedLoop build_controller(ZoneGraph& graph, const GameResult& result, const Strategy& strategy,
                            const Objective& objective, const ControllerOptions& options = {});

struct RecheckOptions {
  std::size_t max_states = 0;  // per query; 0 = no limit
};

struct RecheckResult {
  // refused: the closed loop reaches a point that only a strict invariant
  // could keep it from (ControllerObligation::strict_bound); the strategy
  // cannot be written as a UPPAAL automaton without one.
  enum class Status { passed, failed, limit_reached, refused };
  Status status = Status::failed;
  bool passed() const { return status == Status::passed; }
  std::string reason;  // failed/limit: which query and why, in one sentence
  std::string trace;   // failed: the model checker's diagnostic trace, as text
  struct Check {
    RecheckQuery query;
    std::string verdict;  // "satisfied", "not satisfied", "limit"
    std::size_t states = 0;
    double seconds = 0;
  };
  std::vector<Check> checks;
  // Symbolic states of all searches (also when a limit stopped one): explored
  // (expanded) and stored at the end. Queries checked by one shared search
  // report its stored count each.
  std::size_t explored = 0, stored = 0;
  double seconds = 0;
};

// Type-checks the closed loop and checks its queries with check_query.
RecheckResult recheck(const ClosedLoop& loop, const RecheckOptions& options = {});

}  // namespace gotiga::solver::game
