#pragma once
// Plant instrumentation for the controller export (docs/controller.md):
// every process gets its number as a template parameter, its location is
// tracked in a global array, its local clocks and variables are mirrored in
// global arrays (template-local names are invisible to other templates), and
// every plant edge raises the flag `gotiga_moved`.

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "gotiga/models/document.hpp"
#include "gotiga/models/language/checked_system.hpp"

namespace gotiga::solver::game::controller_detail {

inline constexpr const char* prefix = "gotiga_";

struct PlantNames {
  std::vector<std::string> clock;     // by clock index: a name visible in every template
  std::vector<std::string> variable;  // by state slot
  std::vector<std::string> location;  // by process: "gotiga_loc[p]"
};

// The texts an instrumented edge of a template needs.
struct EdgeInstrumentation {
  std::string appended_update;  // after the edge's own update (without leading comma)
};

struct PlantInstrumentation {
  PlantNames names;
  std::string globals;  // declarations appended to the global declarations
  std::map<std::int32_t, std::vector<EdgeInstrumentation>> edges;  // template -> per document edge
  std::set<std::int32_t> instantiated;                             // templates with processes
};

// Computes names and edge texts; throws ControllerRefused for plants outside
// the supported shape (named).
PlantInstrumentation instrument_plant(const models::language::CheckedSystem& system);

// Adds the process-number parameter to every instantiated template, renames
// templates listed directly in the system line (and instantiates them under
// their old name, so process names stay), passes the numbers, and appends the
// controller process to the system line.
void rewrite_system(models::Network& network, const models::language::CheckedSystem& system,
                    const std::set<std::int32_t>& instantiated, const std::string& controller);

// Every identifier of the network's texts, for name clashes.
bool network_uses_prefix(const models::Network& network);

[[noreturn]] void refuse(const std::string& what);

}  // namespace gotiga::solver::game::controller_detail
