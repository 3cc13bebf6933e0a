#pragma once
// Constraint → deterministic observer timed automaton (docs/observers.md).
//
// The observer protocol (shared by every observer of a network):
//   broadcast chan obs_step;   int[0,N] obs_turn = 1;
// Every plant step ends with `obs_step!` and `obs_turn = 1` (see
// composition.hpp); observer k (1-based) then waits in a committed location
// for `obs_turn == k`, evaluates the new position through committed
// locations and hands on the turn (`obs_turn = k+1`, the last one 0). Plant
// edges are guarded by `obs_turn == 0`, so each position is observed
// exactly once, in zero time, before anything else moves. Position 0 is
// observed at time 0 (obs_turn starts at 1, observers start committed).

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "gotiga/models/diagnostics.hpp"
#include "gotiga/models/document.hpp"
#include "gotiga/mtl2ta/formula.hpp"

namespace gotiga::mtl2ta {

// The names an observer set generates. Every global, template-local name,
// location id and the protocol's channel and turn counter start with
// `prefix`, every template (and process) name with `template_prefix`. Two
// sets with different prefixes can observe the same plant side by side
// (the controller's independent re-check composes a second one).
struct ObserverNames {
  std::string prefix = "obs_";
  std::string template_prefix = "Obs_";
  [[nodiscard]] std::string step_channel() const { return prefix + "step"; }
  [[nodiscard]] std::string turn_variable() const { return prefix + "turn"; }
};

struct Observer {
  ObserverNames names;
  std::string constraint_name;
  std::string template_name;               // "Obs_<name>", also the process name
  std::vector<std::string> fragment_rows;  // which rows of the fragment the constraint uses
  int turn = 1;                            // its index in the protocol (1-based)
  int clocks = 0;
  std::int64_t max_constant = 0;  // largest constant in its clock guards
  // global bool: set when the constraint is violated, and also on overflow
  // (so that every reader of it treats an overflow as a violation)
  std::string violated_variable;
  std::string pending_variable;      // global bool: an obligation is open (empty: never)
  std::string bad_location = "bad";  // the error location (a sink): a real violation
  // Bounded obligations (docs/observers.md): a window operator that needed
  // one slot more than `obligation_slots` has. Then the observer is in the
  // sink `overflow_location` and both `overflow_variable` and
  // `violated_variable` are set. Empty / 0: the observer cannot overflow.
  std::string overflow_variable;
  std::string overflow_location = "overflow";
  int obligation_slots = 0;
  std::string global_declarations;  // its own globals (violated/pending)
  models::Template automaton;       // positions left empty; ids unique document-wide
  std::vector<Atom> atoms;          // the atoms its guards read

  [[nodiscard]] std::size_t location_count() const { return automaton.locations.size(); }
  [[nodiscard]] std::size_t edge_count() const { return automaton.edges.size(); }
};

struct ObserverSet {
  ObserverNames names;
  std::vector<Observer> observers;

  // `broadcast chan obs_step; int[0,N] obs_turn = 1;` plus every observer's globals.
  [[nodiscard]] std::string declarations() const;
  // "some constraint is violated": `obs_a_violated || obs_b_violated` ("false" if none).
  [[nodiscard]] std::string error_predicate() const;
  // "some observer has overflowed": `obs_a_overflow || ...` ("false" if none can).
  // error_predicate() includes it (an overflow sets the violated variable too).
  [[nodiscard]] std::string overflow_predicate() const;
  // "observers are up to date and nothing is pending": `obs_turn == 0 && !obs_a_pending ...`.
  // The synthesis goal is `program_final && settled_predicate()`.
  [[nodiscard]] std::string settled_predicate() const;
  // The observers alone as a network fragment: declarations, templates and
  // `system Obs_a, Obs_b;` (refers to the plant's globals; compose() it with a plant).
  [[nodiscard]] models::Network network() const;
};

// How an observer evaluates a position (docs/observers.md, "The observer automaton").
enum class ObserverShape {
  // One edge from `step` per outcome of the clock comparisons and branch:
  // a single intermediate state per observer and position. Falls back to the
  // chain when that would need more than 64 outcome combinations.
  collapsed,
  // A chain of committed locations: one comparison or conditional reset per edge.
  chain,
};

struct ObserverOptions {
  ObserverShape shape = ObserverShape::collapsed;
  ObserverNames names;
  // The plant's global clocks. An expression atom that compares them
  // (`{gc > 3}`, `{gc - gd <= 1 && done}`) is evaluated at the position by
  // complementary guards of the evaluation edge, like the observer's own
  // clock comparisons; other uses of a clock in an atom are rejected.
  std::set<std::string> plant_clocks;
  // Slots (pending requests or remembered positions, one clock each) of every
  // window operator that is not determinisable with one clock: F/U/G[a,b]
  // under G and O/H/S[a,b], with a > 0 (or an open lower end) and b finite.
  int obligations = default_obligations;
  static constexpr int default_obligations = 2;
  // Per constraint name: its slots, instead of `obligations` (synthesis
  // chooses each constraint's K by model checking the plant).
  std::map<std::string, int> constraint_obligations{};
  [[nodiscard]] int obligations_of(const std::string& constraint) const {
    const auto it = constraint_obligations.find(constraint);
    return it == constraint_obligations.end() ? obligations : it->second;
  }
};

// Compiles ground constraints (grounding.hpp). A constraint outside the
// fragment is reported in `diagnostics` with the offending subformula and
// the reason, and left out of the result.
ObserverSet compile_observers(const std::vector<Constraint>& constraints, models::Diagnostics& diagnostics,
                              const ObserverOptions& options);
ObserverSet compile_observers(const std::vector<Constraint>& constraints, models::Diagnostics& diagnostics,
                              ObserverShape shape = ObserverShape::collapsed);

}  // namespace gotiga::mtl2ta
