// Time-optimal reachability by binary search over bounded reachability games
// (time_optimal.hpp; the argument that the value is an integer is in
// docs/semantics.md, "Time-optimal queries").

#include "gotiga/solver/game/time_optimal.hpp"

#include <algorithm>
#include <chrono>

#include "game/clock_process.hpp"
#include "gotiga/models/diagnostics.hpp"
#include "gotiga/models/stopwatch.hpp"

namespace gotiga::solver::game {

namespace lang = models::language;

namespace {

// The games "q within T" on the model with gotiga_time; `out.solved` is the last one solved.
class BoundedGames {
 public:
  BoundedGames(SolvedTimeOptimal& out, const lang::CheckedQuery& query, const QueryOptions& options)
      : out_(out), query_(query), options_(options) {}

  // Solves "q within T" (`strict`: before T; no T: q at any time); true if
  // the controller wins. A limit is recorded in out_.limit (then false).
  bool wins(std::optional<std::int64_t> time, bool strict) {
    // control: A<> q keeps its goal in p; control_t* and A[ p U q ] in q.
    const bool plain_reach = query_.kind == lang::QueryKind::control_reach;
    const lang::Constraint& target = plain_reach ? query_.p : query_.q;
    const bool stays = !plain_reach && !query_.p.is_true();
    std::string goal = "(" + target.text + ")";
    if (time) goal += std::string(" && ") + elapsed_time + (strict ? " < " : " <= ") + std::to_string(*time);
    const std::string formula =
        !stays ? "control: A<> " + goal : "control: A[ (" + query_.p.text + ") U " + goal + " ]";
    models::Query& document = out_.documents.emplace_back();
    document.formula.text = formula;
    document.formula.origin = query_.where;
    document.origin = query_.where;
    models::Diagnostics diagnostics;
    std::vector<lang::CheckedQuery> checked = lang::check_queries(out_.system, {document}, diagnostics);
    diagnostics.throw_if_errors();
    if (checked.size() != 1)
      throw models::InputError(query_.where, "the time-optimal query does not compile with the clock " +
                                                 std::string(elapsed_time_clock));
    const lang::CheckedQuery& game = out_.queries.emplace_back(std::move(checked.front()));
    SolvedQuery solved = solve_query(out_.system, game, options_);
    ++out_.games;
    out_.states += solved.result.states;
    last_ = {time, strict};
    if (solved.result.limit) {
      out_.limit = solved.result.limit;
      return false;
    }
    const bool won = solved.result.winning;
    out_.solved = std::move(solved);
    out_.game = &game;
    return won;
  }
  // The last game was "q within `time`" (non-strict).
  bool last_was(std::int64_t time) const { return last_.first == time && !last_.second; }

 private:
  SolvedTimeOptimal& out_;
  const lang::CheckedQuery& query_;
  const QueryOptions& options_;
  std::pair<std::optional<std::int64_t>, bool> last_;
};

// `network` with a process of its own (the last one, so that every process
// and clock of the model keeps its index) whose clock nothing resets: the
// time since the start.
void add_elapsed_time_clock(models::Network& network, const lang::CheckedQuery& query) {
  add_clock_process(network, query, elapsed_time_process, elapsed_time_clock, "",
                    "the time-optimal query's clock");
}

}  // namespace

std::unique_ptr<SolvedTimeOptimal> solve_time_optimal(const lang::CheckedSystem& system,
                                                      const lang::CheckedQuery& query,
                                                      const QueryOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<SolvedTimeOptimal> out = time_optimal_model(system, query);
  solve_time_optimal(*out, query, options);
  out->seconds = models::seconds_since(start);
  return out;
}

std::unique_ptr<SolvedTimeOptimal> time_optimal_model(const lang::CheckedSystem& system,
                                                      const lang::CheckedQuery& query) {
  if (!system.network)
    throw models::InputError(query.where,
                             "a time-optimal query needs the model's network to add its clock to");
  if (query.kind != lang::QueryKind::control_time_optimal && query.kind != lang::QueryKind::control_reach &&
      query.kind != lang::QueryKind::control_until)
    throw models::InputError(query.where,
                             "the least time to the goal needs a reachability objective (A<> q or "
                             "A[ p U q ]), not " +
                                 std::string(lang::query_kind_name(query.kind)));
  auto out = std::make_unique<SolvedTimeOptimal>();
  out->network = *system.network;
  add_elapsed_time_clock(out->network, query);
  models::Diagnostics diagnostics;
  out->system = lang::check_network(out->network, diagnostics);
  diagnostics.throw_if_errors();
  if (query.time_bound.constant) out->bound = *query.time_bound.constant;
  return out;
}

void solve_time_optimal(SolvedTimeOptimal& out, const lang::CheckedQuery& query,
                        const QueryOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  BoundedGames games(out, query, options);
  auto finish = [&] { out.seconds = models::seconds_since(start); };
  // Every T >= high is won (with <= T), every T < low is lost.
  std::int64_t high = 0, low = 0;
  auto beyond_the_largest_bound = [&] {
    out.limit = SearchLimit{models::LimitKind::unspecified,
                            "the optimal time exceeds " + std::to_string(max_optimal_time) +
                                ", the largest time gotiga's clock zones compare with"};
    return finish();
  };
  if (out.bound) {
    high = std::min(*out.bound, max_optimal_time);
    if (!games.wins(high, false))
      return !out.limit && *out.bound > max_optimal_time ? beyond_the_largest_bound() : finish();
  } else {
    if (!games.wins(std::nullopt, false)) return finish();
    for (high = 1; !games.wins(high, false); high = std::min(2 * high, max_optimal_time)) {
      if (out.limit) return finish();
      low = high + 1;
      if (high >= max_optimal_time) return beyond_the_largest_bound();
    }
  }
  while (low < high) {
    const std::int64_t middle = low + (high - low) / 2;
    if (games.wins(middle, false))
      high = middle;
    else if (out.limit)
      return finish();
    else
      low = middle + 1;
  }
  // Winning is constant on each open interval (n, n+1): winning before
  // `high` means winning within any T > high - 1, never at high - 1 itself.
  out.winning = true;
  out.value = high;
  out.attained = true;
  if (high > 0 && games.wins(high, true)) {
    out.value = high - 1;
    out.attained = false;
  } else if (!out.limit && !games.last_was(high)) {
    games.wins(high, false);  // the strategy kept wins within `high`
  }
  if (out.limit) out.winning = false;
  finish();
}

}  // namespace gotiga::solver::game
