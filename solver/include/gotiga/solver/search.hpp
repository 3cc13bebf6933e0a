#pragma once
// What the model checker and the timed-game solver share in their options and
// results: the forward search order, the progress report, and how a search
// that stops at a configured limit says so.
//
// Limit policy: a search stopped by one of its limits (stored or explored
// states, memory, successors per state) returns normally, undecided, with a
// SearchLimit and the statistics it had reached. Callers read the result the
// same way whatever stopped it, and keep its counts for the report; a thrown
// limit would have to carry them. models::ResourceLimit stays for limits met
// outside a search (program size, parser depth).

#include <cstddef>
#include <functional>
#include <string>

#include "gotiga/models/diagnostics.hpp"

namespace gotiga::solver {

enum class SearchOrder { breadth_first, depth_first };

struct Progress {
  std::size_t explored = 0;  // symbolic states expanded (the game: nodes created)
  std::size_t waiting = 0;
  std::size_t stored = 0;  // zones kept
  double seconds = 0;      // since the search started
};

// Called now and then during long searches, for a progress display.
using ProgressCallback = std::function<void(const Progress&)>;

// Why a search stopped undecided.
struct SearchLimit {
  models::LimitKind kind = models::LimitKind::unspecified;
  std::string message;  // what was exceeded (never a CLI flag: the front end adds it)
};

}  // namespace gotiga::solver
