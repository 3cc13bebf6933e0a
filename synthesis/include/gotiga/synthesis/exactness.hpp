#pragma once
// Whether a synthesis verdict is exact although bounded-obligation observers
// (docs/observers.md) may overflow. An overflow counts as a violation, so a
// controller found is always correct; a lost game is the true verdict only if
// no play of the game can overflow.

#include <cstddef>
#include <string>

#include "gotiga/synthesis/game.hpp"

namespace gotiga::synthesis {

struct Exactness {
  enum class Status {
    exact,               // no observer can overflow, or the controller's plays never do
    overflow_reachable,  // some play of the game overflows: a lost verdict is not final
    unknown,             // the reachability check hit its state limit
  };
  Status status = Status::exact;
  int obligations = 0;     // K, the slots per window operator
  bool has_slots = false;  // some observer has slots (and so an overflow location)
  std::string reason;      // one sentence: why exact, or what is reachable
  // "exact", "sound with K = 2; overflow reachable", "unknown (...)".
  [[nodiscard]] std::string summary() const;
  [[nodiscard]] const char* status_name() const;  // "exact", "overflow_reachable", "unknown"
  // Whether the game's verdict stands: a win always does (an overflow is a
  // violation), a loss only when no play can overflow.
  [[nodiscard]] bool verdict_is_final(bool winning) const { return winning || status == Status::exact; }
};

// `winning`: the game's verdict. A winning strategy never reaches an overflow
// (it is a violation), so the verdict is exact; otherwise `E<> overflow` is
// model-checked on the game's network (both players' moves), with at most
// `max_states` stored states (0: no limit).
Exactness decide_exactness(Game& game, bool winning, std::size_t max_states);

}  // namespace gotiga::synthesis
