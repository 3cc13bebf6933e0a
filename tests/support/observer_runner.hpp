#pragma once
// Executes one observer template position by position, with UPPAAL's
// semantics for what the observer uses (committed locations, guards with
// clock constraints, sequential assignments, the obs_step/obs_turn protocol),
// interpreting the template's guard and update TEXT as exported. It checks
// that every step is deterministic and non-blocking (exactly one enabled
// edge at each committed location) and throws std::logic_error otherwise.
// Used to test observers against the reference evaluator, and to replay
// traces.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gotiga/mtl2ta/evaluator.hpp"
#include "gotiga/mtl2ta/observer.hpp"
#include "gotiga/mtl2ta/vocabulary.hpp"

namespace gotiga::mtl2ta {

// Values of the plant's globals after a step: "Calibrated" → 1, array
// elements by index ("RAt[0]"), constants ("m1" → 0, "ACT_s_pick_o1" → 3).
using Valuation = std::map<std::string, std::int64_t>;
// Values of the plant's clocks at a position, for clock atoms ({gc > 3}).
using PlantClocks = std::map<std::string, Time>;

// The valuation of a word position under docs/program-interface.md's naming
// for `atoms` (fluents, Perf, occ, identifiers). Expression atoms ({...})
// cannot be derived from a truth value; add their variables yourself.
Valuation valuation_of(const Position& position, const Vocabulary& vocabulary,
                       const std::vector<Atom>& atoms);

class ObserverRunner {
 public:
  // `turn_count`: the number of observers in the set the observer was compiled in.
  ObserverRunner(const Observer& observer, int turn_count);
  ~ObserverRunner();
  ObserverRunner(const ObserverRunner&) = delete;
  ObserverRunner& operator=(const ObserverRunner&) = delete;

  // Observes the next position (the first call is position 0). Time stamps must not decrease.
  void step(const Time& time, const Valuation& globals, const PlantClocks& clocks = {});

  [[nodiscard]] bool violated() const;  // the observer's violated variable
  [[nodiscard]] bool pending() const;   // its pending variable (false if it has none)
  [[nodiscard]] bool verdict_violation() const { return violated() || pending(); }  // end of the word here
  [[nodiscard]] const std::string& location() const;                                // current location name

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace gotiga::mtl2ta
