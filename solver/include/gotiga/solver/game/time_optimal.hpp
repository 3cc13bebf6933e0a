#pragma once
// Time-optimal reachability, UPPAAL-TIGA's `control_t*(u, g): A<> q` and
// `control_t*(u, g): A[ p U q ]` (docs/semantics.md, "Time-optimal queries"):
// the least time T within which the controller can force q from the initial
// state. The model gets a clock that is never reset (gotiga_Time.gotiga_time,
// the time since the start); the reachability game with goal `q && gotiga_time <= T`
// (and `< T`) is solved for integer T by binary search. With integer
// constants and the integer initial valuation, winning is the same for every
// T in an open interval (n, n+1), so the value is an integer: the least T
// won with `<= T`, attained unless `< T` is won too (then the value is T-1,
// an infimum that no strategy reaches). The strategy kept is the one of the
// last game: it reaches q by the value (attained), or before value + 1.

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>

#include "gotiga/models/document.hpp"
#include "gotiga/models/limits.hpp"
#include "gotiga/models/language/checked_system.hpp"
#include "gotiga/solver/game/solve_query.hpp"

namespace gotiga::solver::game {

// The process that carries the clock of the time since the start, and the clock.
inline constexpr const char* elapsed_time_process = "gotiga_Time";
inline constexpr const char* elapsed_time_clock = "gotiga_time";
inline constexpr const char* elapsed_time = "gotiga_Time.gotiga_time";  // as queries name it

// Not movable: the system points into the network, the solved game into both.
struct SolvedTimeOptimal {
  models::Network network;  // the model with the process gotiga_Time
  models::language::CheckedSystem system;
  std::deque<models::Query> documents;                   // the bounded games' queries
  std::deque<models::language::CheckedQuery> queries;    // ... compiled against `system`
  const models::language::CheckedQuery* game = nullptr;  // the one `solved` answers
  SolvedQuery solved;    // the last game: its strategy achieves the value (or the counter-strategy)
  bool winning = false;  // q can be forced (within the bound u, if given)
  std::optional<std::int64_t> bound;  // u
  std::int64_t value = 0;             // winning: the optimal time
  bool attained = false;              // winning: some strategy reaches q at `value` at the latest
  std::size_t games = 0;              // reachability games solved
  std::size_t states = 0;             // symbolic states, summed over the games
  double seconds = 0;
  // Set when a limit stopped a game: nothing else is then meaningful.
  std::optional<SearchLimit> limit;

  SolvedTimeOptimal() = default;
  SolvedTimeOptimal(const SolvedTimeOptimal&) = delete;
  SolvedTimeOptimal& operator=(const SolvedTimeOptimal&) = delete;
};

// The largest T a bounded game can compare the elapsed-time clock with (the
// zones' largest clock constant): a value beyond it, with or without a bound
// u, is a limit, not an answer.
inline constexpr std::int64_t max_optimal_time = models::max_clock_constant;

// Solves a control_time_optimal query on `system` (which must come from a
// network: system.network). Throws models::InputError if the model already
// has a template gotiga_Time; ModelError as solve_query.
std::unique_ptr<SolvedTimeOptimal> solve_time_optimal(const models::language::CheckedSystem& system,
                                                      const models::language::CheckedQuery& query,
                                                      const QueryOptions& options = {});

// The same in two steps, for callers that compile predicates of their own
// into the time-optimal game's system before its zone graphs are built
// (synthesis::RunChecker): the model with gotiga_Time (out.system; throws as
// above), then the games on it.
std::unique_ptr<SolvedTimeOptimal> time_optimal_model(const models::language::CheckedSystem& system,
                                                      const models::language::CheckedQuery& query);
void solve_time_optimal(SolvedTimeOptimal& out, const models::language::CheckedQuery& query,
                        const QueryOptions& options = {});

}  // namespace gotiga::solver::game
