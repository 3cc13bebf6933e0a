#include "concrete_time.hpp"

#include <algorithm>
#include <set>

namespace gotiga::solver::game::concrete {

std::int32_t sampling_horizon(const ZoneGraph& graph) {
  std::int32_t largest = 0;
  for (auto b : graph.lower_bounds()) largest = std::max(largest, b);
  for (auto b : graph.upper_bounds()) largest = std::max(largest, b);
  return largest + 2;
}

using zones::DBM;
using zones::Federation;

bool satisfies(const ClockValuation& v, std::uint32_t i, std::uint32_t j, zones::Bound bound) {
  if (bound.is_infinite()) return true;
  const std::int64_t lhs = v.numerators[i] - v.numerators[j];
  const std::int64_t rhs = std::int64_t{bound.constant()} * v.denominator;
  return bound.is_strict() ? lhs < rhs : lhs <= rhs;
}

std::optional<DelayInterval> delay_interval(const DBM& zone, const ClockValuation& v) {
  if (zone.is_empty()) return std::nullopt;
  DelayInterval r;
  const std::uint32_t n = zone.dimension();
  const std::int64_t D = v.denominator;
  for (std::uint32_t i = 1; i < n; ++i) {
    for (std::uint32_t j = 1; j < n; ++j)
      if (i != j && !satisfies(v, i, j, zone.at(i, j))) return std::nullopt;
    const zones::Bound upper = zone.at(i, 0);  // x_i ≺ c
    if (!upper.is_infinite())
      r.tighten_hi(std::int64_t{upper.constant()} * D - v.numerators[i], upper.is_weak());
    const zones::Bound lower = zone.at(0, i);  // -x_i ≺ c, i.e. x_i ≻ -c
    if (!lower.is_infinite())
      r.tighten_lo(-std::int64_t{lower.constant()} * D - v.numerators[i], lower.is_weak());
  }
  if (r.empty()) return std::nullopt;
  return r;
}

std::optional<DelayInterval> component_from_zero(const std::vector<DelayInterval>& parts) {
  std::optional<DelayInterval> current;
  for (const auto& p : parts)
    if (p.contains(0) && (!current || p.hi_infinite || (!current->hi_infinite && p.hi > current->hi))) {
      current = p;
      current->lo = 0;
      current->lo_closed = true;
    }
  if (!current) return std::nullopt;
  for (bool changed = true; changed && !current->hi_infinite;) {
    changed = false;
    for (const auto& p : parts) {
      if (current->hi_infinite) break;
      const bool touches = p.lo < current->hi || (p.lo == current->hi && (p.lo_closed || current->hi_closed));
      const bool extends =
          p.hi_infinite || p.hi > current->hi || (p.hi == current->hi && p.hi_closed && !current->hi_closed);
      if (touches && extends) {
        current->hi = p.hi;
        current->hi_closed = p.hi_closed;
        current->hi_infinite = p.hi_infinite;
        changed = true;
      }
    }
  }
  return current;
}

std::optional<DelayInterval> component_from_zero(const Federation& federation, const ClockValuation& v) {
  std::vector<DelayInterval> parts;
  for (const DBM& zone : federation)
    if (auto i = delay_interval(zone, v)) parts.push_back(*i);
  return component_from_zero(parts);
}

ClockValuation doubled(const ClockValuation& v) {
  ClockValuation w = v;
  w.denominator *= 2;
  for (auto& n : w.numerators) n *= 2;
  return w;
}

std::vector<std::int64_t> integer_crossings(const ClockValuation& v, std::int64_t from, std::int64_t to) {
  const std::int64_t D = v.denominator;
  std::set<std::int64_t> offsets;  // in [0, D)
  for (std::size_t i = 1; i < v.numerators.size(); ++i) offsets.insert((D - v.numerators[i] % D) % D);
  if (offsets.empty()) offsets.insert(0);
  std::vector<std::int64_t> out;
  for (std::int64_t base = (from / D) * D; base <= to; base += D)
    for (std::int64_t f : offsets) {
      const std::int64_t e = base + f;
      if (e > from && e <= to) out.push_back(e);
    }
  return out;
}

std::optional<std::int64_t> inside(std::int64_t a, std::int64_t b, std::int64_t D) {
  if (b - a >= 2) return 2 * (a + (b - a) / 2);
  if (b - a == 1 && 2 * D <= max_denominator) return a + b;
  return std::nullopt;
}

ClockValuation delayed(const ClockValuation& v, std::int64_t d) {
  ClockValuation w = v;
  for (std::size_t i = 1; i < w.numerators.size(); ++i) w.numerators[i] += d;
  return w;
}

PlayPosition::PlayPosition(ZoneGraph& graph, PlayedRun& run)
    : state(graph.initial_discrete()), graph_(graph), run_(run) {
  v.numerators.assign(graph.dimension(), 0);
  run.initial = state;
  run.initial_valuation = v;
}

void PlayPosition::take(std::uint32_t index, bool by_controller, bool preempted) {
  const Transition& t = graph_.transitions(state)[index];
  PlayedStep step;
  step.delay = Rational::of(since_step, v.denominator);
  step.time = time();
  step.source = state;
  step.transition = index;
  step.by_controller = by_controller;
  step.preempted = preempted;
  for (const auto& r : t.resets)
    v.numerators[static_cast<std::size_t>(r.clock)] = std::int64_t{r.value} * v.denominator;
  state = t.target;
  step.target = state;
  step.valuation = v;
  since_step = 0;
  run_.steps.push_back(std::move(step));
}

void PlayPosition::pass(std::int64_t fine) {
  v = delayed(doubled(v), fine);
  now = 2 * now + fine;
  since_step = 2 * since_step + fine;
  while (v.denominator > 1 && now % 2 == 0 && since_step % 2 == 0 &&
         std::all_of(v.numerators.begin(), v.numerators.end(), [](std::int64_t n) { return n % 2 == 0; })) {
    v.denominator /= 2;
    now /= 2;
    since_step /= 2;
    for (auto& n : v.numerators) n /= 2;
  }
}

void PlayPosition::finish(RunOutcome outcome, std::string message) {
  run_.outcome = outcome;
  run_.message = std::move(message);
  run_.final_state = state;
  run_.final_valuation = v;
  run_.end_time = time();
}

std::string PlayPosition::where() const {
  return graph_.describe_discrete(state) + " at time " + time().to_string();
}

}  // namespace gotiga::solver::game::concrete
