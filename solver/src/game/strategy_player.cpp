#include "gotiga/solver/game/strategy_player.hpp"

#include <algorithm>
#include <numeric>
#include <optional>
#include <set>
#include <stdexcept>

#include "concrete_time.hpp"

namespace gotiga::solver::game {

using zones::DBM;
using zones::Federation;
using namespace concrete;

Rational Rational::of(std::int64_t num, std::int64_t den) {
  if (den == 0) throw std::invalid_argument("Rational with denominator 0");
  if (den < 0) {
    num = -num;
    den = -den;
  }
  const std::int64_t g = std::gcd(num, den);
  return g > 1 ? Rational{num / g, den / g} : Rational{num, den};
}

std::string Rational::to_string() const {
  return den == 1 ? std::to_string(num) : std::to_string(num) + "/" + std::to_string(den);
}

bool contains(const DBM& zone, const ClockValuation& valuation) {
  if (zone.is_empty()) return false;
  const std::uint32_t n = zone.dimension();
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = 0; j < n; ++j)
      if (i != j && !satisfies(valuation, i, j, zone.at(i, j))) return false;
  return true;
}

bool contains(const Federation& federation, const ClockValuation& valuation) {
  for (const DBM& zone : federation)
    if (contains(zone, valuation)) return true;
  return false;
}

const char* run_outcome_name(RunOutcome outcome) {
  switch (outcome) {
    case RunOutcome::goal_reached:
      return "goal reached";
    case RunOutcome::safe:
      return "safe";
    case RunOutcome::safe_deadlock:
      return "safe deadlock";
    case RunOutcome::max_steps:
      return "goal not reached within the step limit";
    case RunOutcome::deadlock:
      return "deadlock before the goal";
    case RunOutcome::left_strategy:
      return "left the strategy (no rule)";
    case RunOutcome::invalid_move:
      return "strategy move not enabled";
    case RunOutcome::objective_violated:
      return "objective violated";
  }
  return "?";
}

bool is_failure(RunOutcome outcome) {
  return outcome != RunOutcome::goal_reached && outcome != RunOutcome::safe &&
         outcome != RunOutcome::safe_deadlock;
}

struct StrategyPlayer::StateCache {
  Federation goal;
  Federation allowed;                              // p or q: where the run may be (universal without p)
  std::vector<std::optional<Federation>> enabled;  // per transition, computed on first use
  bool delay_allowed = true;

  explicit StateCache(std::uint32_t dimension) : goal(dimension), allowed(dimension) {}
};

StrategyPlayer::StrategyPlayer(ZoneGraph& graph, const Objective& objective, const Strategy& strategy)
    : graph_(graph), objective_(objective), strategy_(strategy) {
  if (strategy.player != Strategy::Player::controller)
    throw std::invalid_argument("the strategy player plays controller strategies only (the game is lost)");
  for (const auto& s : strategy.states) rules_[s.discrete] = &s;
  horizon_ = concrete::sampling_horizon(graph);
}

StrategyPlayer::~StrategyPlayer() = default;

StrategyPlayer::StateCache& StrategyPlayer::cache(DiscreteId state) {
  auto& slot = caches_[state];
  if (!slot) {
    const auto dimension = graph_.dimension();
    slot = std::make_unique<StateCache>(dimension);
    if (objective_.goal) slot->goal = graph_.evaluate(*objective_.goal, state);
    slot->allowed =
        objective_.stay ? graph_.evaluate(*objective_.stay, state) : Federation::universal(dimension);
    slot->allowed.add(slot->goal);
    slot->enabled.resize(graph_.transitions(state).size());
    slot->delay_allowed = graph_.delay_allowed(state);
  }
  return *slot;
}

PlayedRun StrategyPlayer::play(std::mt19937_64& engine, const PlayOptions& options) {
  Random random(engine);
  PlayedRun run;
  PlayPosition at(graph_, run);
  DiscreteId& state = at.state;
  ClockValuation& v = at.v;
  const std::size_t max_iterations = options.max_steps * 8 + 64;
  auto finish = [&](RunOutcome outcome, const std::string& message) { at.finish(outcome, message); };
  auto where = [&]() { return at.where() + " with " + describe_valuation(graph_, v); };
  auto take = [&](std::uint32_t index, bool by_controller, bool preempted) {
    at.take(index, by_controller, preempted);
  };
  auto enabled_at = [&](StateCache& c, std::uint32_t index) {
    auto& e = c.enabled[index];
    if (!e) e = graph_.enabled(graph_.transitions(state)[index]);
    return contains(*e, v);
  };

  for (std::size_t iteration = 0;; ++iteration) {
    StateCache& c = cache(state);
    if (contains(c.goal, v)) {
      finish(RunOutcome::goal_reached, "the goal holds in " + where());
      break;
    }
    if (!contains(c.allowed, v)) {
      finish(RunOutcome::objective_violated,
             std::string(objective_.kind == ObjectiveKind::safety ? "the safety predicate"
                                                                  : "the stay predicate") +
                 " fails in " + where());
      break;
    }
    const bool reach = objective_.kind == ObjectiveKind::reachability;
    if (run.steps.size() >= options.max_steps || iteration >= max_iterations) {
      finish(reach ? RunOutcome::max_steps : RunOutcome::safe,
             std::to_string(run.steps.size()) + " steps played; the run stops in " + where());
      break;
    }

    // What the strategy allows here.
    const auto rules_it = rules_.find(state);
    const StateStrategy* rules = rules_it == rules_.end() ? nullptr : rules_it->second;
    const auto& transitions = graph_.transitions(state);
    std::vector<std::uint32_t> moves;     // controllable transitions the strategy takes here
    std::vector<std::size_t> wait_rules;  // rules that wait (or rely on a forced environment move)
    bool covered = false;
    if (rules)
      for (std::size_t k = 0; k < rules->rules.size(); ++k) {
        const StrategyRule& rule = rules->rules[k];
        if (!contains(rule.zone, v)) continue;
        covered = true;
        if (rule.transition && transitions[*rule.transition].controllable)
          moves.push_back(*rule.transition);
        else
          wait_rules.push_back(k);
      }
    if (!covered) {
      finish(RunOutcome::left_strategy, "the strategy has no rule for " + where());
      break;
    }
    std::vector<std::uint32_t> environment;  // uncontrollable transitions enabled now
    for (std::uint32_t k = 0; k < transitions.size(); ++k)
      if (!transitions[k].controllable && enabled_at(c, k)) environment.push_back(k);

    // The delays the environment may choose while the controller waits.
    std::vector<std::int64_t> ends, others;  // in units of 1/(2D)
    const bool may_wait = !wait_rules.empty();
    if (may_wait && c.delay_allowed) {
      // The controller keeps waiting as long as the point stays in a waiting
      // rule (not only the current one: the delay may pass into another).
      std::vector<DelayInterval> parts;
      for (const auto& rule : rules->rules)
        if (!rule.transition || !transitions[*rule.transition].controllable)
          for (const DBM& zone : rule.zone)
            if (auto i = delay_interval(zone, v)) parts.push_back(*i);
      std::optional<DelayInterval> wait = component_from_zero(parts);
      std::optional<DelayInterval> invariant = delay_interval(graph_.invariant(state), v);
      if (wait && invariant) {
        DelayInterval a = *wait;
        if (!invariant->hi_infinite) a.tighten_hi(invariant->hi, invariant->hi_closed);
        const std::int64_t D = v.denominator;
        const std::int64_t window = 8 * D;
        const std::int64_t limit = a.hi_infinite ? std::int64_t{horizon_} * D : a.hi;
        std::vector<std::int64_t> crossings = integer_crossings(v, 0, std::min(limit, window));
        if (limit > window) {
          auto tail = integer_crossings(v, std::max(window, limit - window), limit);
          crossings.insert(crossings.end(), tail.begin(), tail.end());
        }
        // Where the wait ends the controller acts. A layered (reachability)
        // strategy must have a rule there, so a missing one is a hole the
        // run falls into; a permissive (safety) strategy waits only while in
        // its region, so it moves before the region ends instead.
        auto acts_at = [&](std::int64_t fine_delay) {
          if (!strategy_.permissive) return true;
          ClockValuation after = doubled(v);
          for (std::size_t i = 1; i < after.numerators.size(); ++i) after.numerators[i] += fine_delay;
          if (contains(c.goal, after)) return true;
          for (const auto& rule : rules->rules)
            if (contains(rule.zone, after)) return true;
          return false;
        };
        std::int64_t previous = 0;
        for (std::int64_t e : crossings) {
          if (auto p = inside(previous, e, D)) others.push_back(*p);
          if (e < limit) others.push_back(2 * e);
          previous = e;
        }
        if (a.hi_infinite) {
          ends.push_back(2 * limit);
        } else if (a.hi > 0 || a.hi_closed) {
          if (a.hi > 0 && (a.hi_closed || (invariant->contains(a.hi) && acts_at(2 * a.hi))))
            ends.push_back(2 * a.hi);
          if (a.hi_closed) {
            // The controller waits up to hi inclusive and acts right after:
            // a point inside the open interval that follows.
            auto next = integer_crossings(v, a.hi, a.hi + D);
            const auto fine_invariant = delay_interval(graph_.invariant(state), doubled(v));
            if (!next.empty())
              if (auto p = inside(a.hi, next.front(), D);
                  p && fine_invariant && fine_invariant->contains(*p) && acts_at(*p))
                ends.push_back(*p);
          }
        }
      }
    }
    const bool can_delay = !ends.empty() || !others.empty();

    // The environment's choice.
    if (!moves.empty() && (!may_wait || !can_delay || random.chance(0.5))) {
      const std::uint32_t t = moves[random.below(moves.size())];
      if (!enabled_at(c, t)) {
        finish(RunOutcome::invalid_move, "the strategy takes " + transition_text(graph_, transitions[t]) +
                                             ", which is not enabled in " + where());
        break;
      }
      if (!environment.empty() && random.chance(options.environment_move))
        take(environment[random.below(environment.size())], false, true);
      else
        take(t, true, false);
      continue;
    }
    if (!can_delay) {
      if (environment.empty()) {
        finish(reach ? RunOutcome::deadlock : RunOutcome::safe_deadlock,
               "time cannot pass, the strategy does not move and the environment cannot move in " + where());
        break;
      }
      take(environment[random.below(environment.size())], false, false);  // forced
      continue;
    }
    if (!environment.empty() && random.chance(options.environment_move)) {
      take(environment[random.below(environment.size())], false, false);
      continue;
    }
    const std::int64_t delay = (!ends.empty() && (others.empty() || random.chance(options.delay_to_end)))
                                   ? ends[random.below(ends.size())]
                                   : others[random.below(others.size())];
    // The whole delay path must stay where the objective allows.
    const auto path = component_from_zero(c.allowed, doubled(v));
    if (!path || !path->contains(delay)) {
      finish(RunOutcome::objective_violated, "waiting from " + where() + " for " +
                                                 Rational::of(delay, 2 * v.denominator).to_string() +
                                                 " leaves the states the objective allows");
      break;
    }
    at.pass(delay);
  }
  return run;
}

std::string describe_valuation(const ZoneGraph& graph, const ClockValuation& valuation) {
  const auto names = graph.clock_names();
  std::string s;
  for (std::size_t k = 1; k < valuation.numerators.size(); ++k) {
    if (!s.empty()) s += ' ';
    if (k < names.size()) {
      s += names[k];
    } else {
      s += 'x';
      s += std::to_string(k);
    }
    s += '=';
    s += valuation.clock(k).to_string();
  }
  return s.empty() ? "no clocks" : s;
}

}  // namespace gotiga::solver::game
