#include "gotiga/solver/game/counter_strategy_player.hpp"

#include <algorithm>
#include <optional>

#include "concrete_time.hpp"

namespace gotiga::solver::game {

using zones::DBM;
using zones::Federation;
using namespace concrete;

const char* counter_play_outcome_name(CounterPlayOutcome outcome) {
  switch (outcome) {
    case CounterPlayOutcome::violated:
      return "violated";
    case CounterPlayOutcome::goal_not_reached:
      return "goal not reached";
    case CounterPlayOutcome::goal_reached:
      return "goal reached";
    case CounterPlayOutcome::left_losing:
      return "reached a winning point";
    case CounterPlayOutcome::zeno:
      return "kept out by Zeno moves";
  }
  return "?";
}

bool refutes_verdict(CounterPlayOutcome outcome) {
  return outcome == CounterPlayOutcome::goal_reached || outcome == CounterPlayOutcome::left_losing;
}

struct CounterStrategyPlayer::StateCache {
  Federation goal;
  Federation allowed;  // p or q
  Federation region;   // the environment's: where the controller cannot win
  Federation waiting;  // layered strategies: where the environment's rule is to wait
  std::vector<std::optional<Federation>> enabled;  // per transition, on first use
  std::vector<Federation> environment_rule;        // per transition: where the strategy takes it
  bool delay_allowed = true;

  explicit StateCache(std::uint32_t dimension)
      : goal(dimension), allowed(dimension), region(dimension), waiting(dimension) {}
};

CounterStrategyPlayer::CounterStrategyPlayer(ZoneGraph& graph, const Objective& objective,
                                             const GameResult& result, const Strategy& strategy)
    : graph_(graph), objective_(objective), result_(result), strategy_(strategy) {
  if (strategy.player != Strategy::Player::environment)
    throw std::invalid_argument(
        "the counter-strategy player plays environment strategies only (the game is won)");
  for (const auto& s : strategy.states) rules_[s.discrete] = &s;
  horizon_ = concrete::sampling_horizon(graph);
}

CounterStrategyPlayer::~CounterStrategyPlayer() = default;

CounterStrategyPlayer::StateCache& CounterStrategyPlayer::cache(DiscreteId state) {
  auto& slot = caches_[state];
  if (slot) return *slot;
  const auto dimension = graph_.dimension();
  slot = std::make_unique<StateCache>(dimension);
  StateCache& c = *slot;
  if (objective_.goal) c.goal = graph_.evaluate(*objective_.goal, state);
  c.allowed = objective_.stay ? graph_.evaluate(*objective_.stay, state) : Federation::universal(dimension);
  c.allowed.add(c.goal);
  const auto& transitions = graph_.transitions(state);
  c.enabled.resize(transitions.size());
  c.environment_rule.assign(transitions.size(), Federation(dimension));
  c.delay_allowed = graph_.delay_allowed(state);
  if (auto it = rules_.find(state); it != rules_.end())
    for (const StrategyRule& rule : it->second->rules) {
      c.region.add(rule.zone);
      if (rule.transition)
        c.environment_rule[*rule.transition].add(rule.zone);
      else
        c.waiting.add(rule.zone);
    }
  return c;
}

namespace {

// Positive delays (in units of 1/(2D)) inside `window` worth trying: every
// instant where a clock reaches an integer, one point inside each open
// interval between them, and the window's end if it is closed.
std::vector<std::int64_t> candidate_delays(const ClockValuation& v, const DelayInterval& window,
                                           std::int32_t horizon) {
  const std::int64_t D = v.denominator;
  const std::int64_t limit = window.hi_infinite ? std::int64_t{horizon} * D : window.hi;
  std::vector<std::int64_t> out;
  std::int64_t previous = 0;
  for (std::int64_t e : integer_crossings(v, 0, limit)) {
    if (auto p = inside(previous, e, D)) out.push_back(*p);
    if (e < limit || window.hi_infinite || window.hi_closed) out.push_back(2 * e);
    previous = e;
  }
  if (window.hi_infinite || window.hi_closed) {
    if (limit > 0 && (out.empty() || out.back() != 2 * limit)) out.push_back(2 * limit);
  } else if (auto p = inside(previous, limit, D)) {
    out.push_back(*p);
  }
  return out;
}

// Whether the interval (in units of 1/D) holds the delay f (in units of 1/(2D)).
bool contains_fine(const DelayInterval& i, std::int64_t f) {
  if (f < 2 * i.lo || (f == 2 * i.lo && !i.lo_closed)) return false;
  if (i.hi_infinite) return true;
  return f < 2 * i.hi || (f == 2 * i.hi && i.hi_closed);
}

// The first instant (in units of 1/(2D)) after the interval's end, or its
// end if the end is open: where a delay leaves the interval.
std::optional<std::int64_t> first_outside(const ClockValuation& v, const DelayInterval& interval) {
  if (interval.hi_infinite) return std::nullopt;
  if (!interval.hi_closed) return 2 * interval.hi;
  const auto next = integer_crossings(v, interval.hi, interval.hi + v.denominator);
  if (next.empty()) return std::nullopt;
  return inside(interval.hi, next.front(), v.denominator);
}

}  // namespace

CounterPlay CounterStrategyPlayer::play(std::mt19937_64& engine, const CounterPlayOptions& options) {
  Random random(engine);
  CounterPlay play;
  PlayedRun& run = play.run;
  const bool layered = objective_.kind == ObjectiveKind::safety;
  PlayPosition at(graph_, run);
  DiscreteId& state = at.state;
  const ClockValuation& v = at.v;
  const std::size_t max_iterations = options.max_steps * 8 + 64;

  auto finish = [&](RunOutcome outcome, CounterPlayOutcome verdict, const std::string& message) {
    at.finish(outcome, message);
    play.outcome = verdict;
  };
  auto where = [&]() { return at.where(); };
  auto take = [&](std::uint32_t index, bool by_controller, bool preempted) {
    at.take(index, by_controller, preempted);
  };
  auto enabled_at = [&](StateCache& c, std::uint32_t index, const ClockValuation& w) {
    auto& e = c.enabled[index];
    if (!e) e = graph_.enabled(graph_.transitions(state)[index]);
    return contains(*e, w);
  };
  // The environment's moves that its strategy allows at w.
  auto environment_moves = [&](StateCache& c, const ClockValuation& w) {
    std::vector<std::uint32_t> out;
    const auto& transitions = graph_.transitions(state);
    for (std::uint32_t k = 0; k < transitions.size(); ++k)
      if (!transitions[k].controllable && contains(c.environment_rule[k], w) && enabled_at(c, k, w))
        out.push_back(k);
    return out;
  };
  auto pass = [&](std::int64_t fine) { at.pass(fine); };

  for (std::size_t iteration = 0;; ++iteration) {
    StateCache& c = cache(state);
    if (contains(c.goal, v)) {
      finish(RunOutcome::goal_reached, CounterPlayOutcome::goal_reached, "the goal holds in " + where());
      break;
    }
    if (!contains(c.allowed, v)) {
      finish(RunOutcome::objective_violated, CounterPlayOutcome::violated,
             std::string(layered ? "the safety predicate" : "the stay predicate") + " fails in " + where());
      break;
    }
    if (run.steps.size() >= options.max_steps || iteration >= max_iterations) {
      finish(RunOutcome::max_steps, CounterPlayOutcome::goal_not_reached,
             std::to_string(run.steps.size()) + " steps played; the run stops in " + where());
      break;
    }
    if (!contains(c.region, v)) {
      finish(RunOutcome::left_strategy, CounterPlayOutcome::left_losing,
             "the environment's strategy has no rule for " + where() +
                 ": the solver says the controller wins from here");
      break;
    }
    const auto& transitions = graph_.transitions(state);
    const std::vector<std::uint32_t> answers = environment_moves(c, v);

    // A layered (safety) strategy moves where its rule says so.
    if (layered && !contains(c.waiting, v) && !answers.empty()) {
      take(answers[random.below(answers.size())], false, false);
      continue;
    }

    // The controller's options here: its enabled moves, and environment
    // moves where they are forced (they act as the controller's).
    std::vector<std::uint32_t> moves;
    const auto forced = result_.forced.find(state);
    for (std::uint32_t k = 0; k < transitions.size(); ++k) {
      if (!enabled_at(c, k, v)) continue;
      if (transitions[k].controllable ||
          (forced != result_.forced.end() && k < forced->second.size() && contains(forced->second[k], v)))
        moves.push_back(k);
    }
    std::optional<DelayInterval> invariant;
    if (c.delay_allowed) invariant = delay_interval(graph_.invariant(state), v);
    std::vector<std::int64_t> delays;
    if (invariant) delays = candidate_delays(v, *invariant, horizon_);

    if (!moves.empty() && (delays.empty() || random.chance(options.controller_move))) {
      const std::uint32_t t = moves[random.below(moves.size())];
      bool must_answer = false;
      if (!layered) {
        // Would the move take the play out of the environment's region?
        ClockValuation after = v;
        for (const auto& r : transitions[t].resets)
          after.numerators[static_cast<std::size_t>(r.clock)] = std::int64_t{r.value} * after.denominator;
        StateCache& target = cache(transitions[t].target);
        must_answer = contains(target.goal, after) || !contains(target.region, after);
      }
      if (!answers.empty() && (must_answer || random.chance(options.environment_move)))
        take(answers[random.below(answers.size())], false, true);
      else
        take(t, transitions[t].controllable, false);
      continue;
    }
    if (delays.empty()) {
      // Time cannot pass and the controller does not move.
      if (!answers.empty() && (layered || random.chance(0.5))) {
        take(answers[random.below(answers.size())], false, false);
        continue;
      }
      finish(RunOutcome::deadlock, CounterPlayOutcome::goal_not_reached,
             "time cannot pass and nobody moves in " + where());
      break;
    }

    // The controller waits for `wanted` (cut where the stay predicate would
    // fail: the next iteration reports it); the environment may cut it short.
    std::int64_t wanted = delays[random.below(delays.size())];
    if (const auto ok = component_from_zero(c.allowed, v); ok && !contains_fine(*ok, wanted))
      if (const auto out = first_outside(v, *ok)) wanted = std::min(wanted, *out);
    const ClockValuation fine = doubled(v);
    const auto keep = component_from_zero(layered ? c.waiting : c.region, v);
    // Environment moves at the instants of `keep` up to `until`.
    auto moves_until = [&](std::int64_t until) {
      std::vector<std::pair<std::int64_t, std::uint32_t>> out;
      for (std::uint32_t k : answers) out.emplace_back(0, k);
      if (keep)
        for (std::int64_t e : candidate_delays(v, *keep, horizon_))
          if (e <= until)
            for (std::uint32_t k : environment_moves(c, delayed(fine, e))) out.emplace_back(e, k);
      return out;
    };
    auto move_at_one_of = [&](const std::vector<std::pair<std::int64_t, std::uint32_t>>& choices) {
      const auto [e, k] = choices[random.below(choices.size())];
      if (e > 0) pass(e);
      take(k, false, false);
    };
    if (keep && contains_fine(*keep, wanted)) {
      if (!layered && random.chance(options.environment_move))
        if (const auto early = moves_until(wanted); !early.empty()) {
          move_at_one_of(early);
          continue;
        }
      pass(wanted);
      continue;
    }
    // The delay would leave the region (or, layered, the waiting rules): the
    // environment moves at an instant before it does, where it may.
    if (const auto in_time = moves_until(wanted); !in_time.empty()) {
      move_at_one_of(in_time);
      continue;
    }
    // It cannot. When the instants left before the exit are finer than the
    // player resolves, the environment has been answering at ever shorter
    // intervals: it keeps the controller out only by infinitely many moves
    // in finite time, which TIGA's semantics allows (docs/semantics.md).
    if (!layered && 2 * v.denominator > max_denominator) {
      finish(RunOutcome::max_steps, CounterPlayOutcome::zeno,
             "the environment keeps the controller from winning only by moving at ever shorter intervals "
             "(Zeno) in " +
                 where());
      break;
    }
    // Otherwise the play goes on to where the solver says the controller
    // wins (the next iteration reports it), or to the end of the waiting rule.
    const std::optional<std::int64_t> exit = keep ? first_outside(v, *keep) : std::optional<std::int64_t>(0);
    pass(exit && *exit <= wanted ? *exit : wanted);
  }
  return play;
}

bool environment_won(const CounterPlay& play) {
  return play.outcome == CounterPlayOutcome::violated ||
         (play.outcome == CounterPlayOutcome::goal_not_reached && play.run.outcome == RunOutcome::deadlock);
}

std::string refutation_text(std::uint64_t seed, const CounterPlay& play) {
  return "counter-play " + std::to_string(seed) + " lets the controller win (" +
         counter_play_outcome_name(play.outcome) + ": " + play.run.message +
         "): the verdict is wrong, a bug of gotiga's";
}

SeededPlayCounts play_seeded(CounterStrategyPlayer& player, const CounterPlayOptions& options,
                             std::size_t plays, std::size_t max_total_steps,
                             const std::function<bool(std::uint64_t, CounterPlay&)>& visit) {
  SeededPlayCounts counts;
  std::size_t steps = 0;
  for (std::uint64_t seed = 1; seed <= plays && steps < max_total_steps; ++seed) {
    std::mt19937_64 random(seed);
    CounterPlay play = player.play(random, options);
    ++counts.plays;
    steps += play.run.steps.size();
    counts.cut += play.run.outcome == RunOutcome::max_steps;
    counts.zeno += play.outcome == CounterPlayOutcome::zeno;
    if (!visit(seed, play)) break;
  }
  return counts;
}

}  // namespace gotiga::solver::game
