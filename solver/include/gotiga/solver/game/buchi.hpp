#pragma once
// Büchi games, UPPAAL-TIGA's `control: A[] A<> q` and `control: A[] (p &&
// A<> q)` (docs/semantics.md, "Büchi queries"): the controller must keep p
// forever and visit q infinitely often, and time must diverge. Divergence is
// made explicit as the literature does (de Alfaro, Faella, Henzinger,
// Majumdar, Stoelinga, CONCUR'03): a fresh observer process with a clock that
// ticks every time unit (gotiga_Divergence, clock gotiga_tick), and the
// objective becomes "infinitely often q, each visit followed by a tick". A
// run in which time stops (Zeno) sees finitely many ticks and is lost for the
// controller, whoever stops time.

#include <memory>
#include <optional>
#include <vector>

#include "gotiga/models/document.hpp"
#include "gotiga/models/language/checked_system.hpp"
#include "gotiga/solver/game/solve_query.hpp"

namespace gotiga::solver::game {

inline constexpr const char* divergence_process = "gotiga_Divergence";
inline constexpr const char* divergence_clock = "gotiga_tick";

struct BuchiState {
  DiscreteId discrete = 0;    // in the game with the observer
  zones::Federation winning;  // points from which the controller wins
};

// Not movable: the system points into the network, the graph into both.
struct SolvedBuchi {
  models::Network network;  // the model with the divergence observer
  models::language::CheckedSystem system;
  std::vector<models::language::CheckedQuery> query;  // the query, compiled against `system`
  std::unique_ptr<ZoneGraph> graph;
  bool winning = false;    // from the initial state
  std::size_t states = 0;  // symbolic states explored
  std::size_t rounds = 0;  // iterations of the outer (greatest) fixpoint
  std::vector<BuchiState> states_by_discrete;
  double seconds = 0;
  // Set when a limit stopped the exploration: nothing else is then filled in.
  std::optional<SearchLimit> limit;

  SolvedBuchi() = default;
  SolvedBuchi(const SolvedBuchi&) = delete;
  SolvedBuchi& operator=(const SolvedBuchi&) = delete;
};

// Solves a control_buchi query on `system` (which must come from a network:
// system.network). Throws models::InputError if the model already uses the
// observer's names, as solve_query throws otherwise.
std::unique_ptr<SolvedBuchi> solve_buchi(const models::language::CheckedSystem& system,
                                         const models::language::CheckedQuery& query,
                                         const QueryOptions& options = {});

}  // namespace gotiga::solver::game
