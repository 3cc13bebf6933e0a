#pragma once
// A process the game solvers add to the model for a query kind of their own
// (the Büchi game's divergence observer, the time-optimal game's elapsed
// time): one location, one clock of its own.

#include <string>

#include "gotiga/models/document.hpp"
#include "gotiga/models/language/checked_system.hpp"

namespace gotiga::solver::game {

// Appends template `process` (location `Run`, declaring `clock`, with
// `invariant` unless empty) to `network` and its instance to the system line,
// last, so that every process and clock of the model keeps its index. `role`
// names it in the errors (models::InputError at the query): a template of
// that name already exists, or there is no system line. Returns the new
// template for the caller's edges; the location's id is "<process>_run".
models::Template& add_clock_process(models::Network& network, const models::language::CheckedQuery& query,
                                    const std::string& process, const std::string& clock,
                                    const std::string& invariant, const std::string& role);

}  // namespace gotiga::solver::game
