#pragma once
// How many slots (K) each bounded-obligation observer gets
// (docs/observers.md). Given, or chosen per constraint by model checking the
// plant with that constraint's observer alone: the smallest K whose overflow
// location is unreachable, tried upwards from 1 up to a cap. The observers
// never block the plant, so a plant run reaches an overflow with the
// observer alone iff it does in the whole game: with every K found this way
// the game's verdict is exact.

#include <cstddef>
#include <string>
#include <vector>

#include "gotiga/models/diagnostics.hpp"
#include "gotiga/models/document.hpp"
#include "gotiga/models/language/checked_system.hpp"
#include "gotiga/mtl2ta/formula.hpp"
#include "gotiga/mtl2ta/observer.hpp"
#include "gotiga/solver/checker/model_checker.hpp"

namespace gotiga::synthesis {

struct ObligationChoice {
  enum class How {
    given,          // set by the caller, for every constraint
    model_checked,  // the smallest K without a reachable overflow
    cap,            // an overflow is reachable even with the cap
    limit,          // the search stopped at its state limit (K: ObserverOptions::default_obligations)
  };
  struct Constraint {
    std::string name;
    int obligations = 0;  // K
    How how = How::given;
    std::string reason;  // one sentence: how K was found
  };
  std::vector<Constraint> constraints;  // those whose observers have slots, in file order
  int cap = 0;                          // the largest K tried (chosen only)

  // The largest K of any constraint (0: no constraint has slots).
  [[nodiscard]] int largest() const;
  // How the largest K came about: "given", "by model checking", "cap", "state limit".
  [[nodiscard]] const char* summary_how() const;
  // Every overflow is known unreachable (every K was found by model checking).
  [[nodiscard]] bool overflow_unreachable() const;
  static const char* how_name(How how);
};

// Every constraint gets `obligations` slots; only those with window operators are listed.
ObligationChoice given_obligations(const std::vector<mtl2ta::Constraint>& constraints,
                                   const mtl2ta::ObserverOptions& options, int obligations);

// Chooses K per constraint on `plant` (the program and platforms, not yet
// observed), from 1 up to `cap`; each check stores at most `max_states`
// states (0: no limit). `options` compiles the observers (plant clocks,
// shape); its `constraint_obligations` is ignored.
ObligationChoice choose_obligations(const models::Network& plant,
                                    const std::vector<mtl2ta::Constraint>& constraints,
                                    const mtl2ta::ObserverOptions& options, int cap, std::size_t max_states);

// `E<> (predicate)` on `system`, without a trace; `origin` names the query in errors.
solver::CheckResult check_reachable(models::language::CheckedSystem& system, const std::string& predicate,
                                    const std::string& origin, std::size_t max_states);

}  // namespace gotiga::synthesis
