#pragma once
// Exact concrete time for the strategy players: clock valuations as
// multiples of 1/D (D a power of two), the delays that keep a valuation in
// a zone, and the only instants along a delay where a zone with integer
// bounds can be entered or left (strategy_player.hpp explains why visiting
// those, and one point inside each open interval between them, is exact).

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "gotiga/solver/game/strategy_player.hpp"

namespace gotiga::solver::game::concrete {

// How far an unbounded wait is sampled: beyond the largest clock constant
// of `graph` (+2), no guard or invariant tells two instants apart.
std::int32_t sampling_horizon(const ZoneGraph& graph);

// x_i - x_j ≺ bound for the valuation, exactly.
bool satisfies(const ClockValuation& v, std::uint32_t i, std::uint32_t j, zones::Bound bound);

// The delays d >= 0 with v + d in a zone: an interval lo ≺ d ≺ hi, in units
// of 1/D (the valuation's denominator).
struct DelayInterval {
  std::int64_t lo = 0;
  bool lo_closed = true;
  std::int64_t hi = 0;
  bool hi_closed = false;
  bool hi_infinite = true;

  [[nodiscard]] bool empty() const {
    return !hi_infinite && (lo > hi || (lo == hi && !(lo_closed && hi_closed)));
  }
  [[nodiscard]] bool contains(std::int64_t d) const {
    if (d < lo || (d == lo && !lo_closed)) return false;
    if (hi_infinite) return true;
    return d < hi || (d == hi && hi_closed);
  }
  void tighten_hi(std::int64_t h, bool closed) {
    if (hi_infinite || h < hi || (h == hi && !closed)) {
      hi = h;
      hi_closed = closed;
      hi_infinite = false;
    }
  }
  void tighten_lo(std::int64_t l, bool closed) {
    if (l > lo || (l == lo && !closed)) {
      lo = l;
      lo_closed = closed;
    }
  }
};

// Along a delay only the bounds against the reference clock move; the
// diagonal ones must hold already.
std::optional<DelayInterval> delay_interval(const zones::DBM& zone, const ClockValuation& v);
// The connected part, containing d = 0, of the union of the intervals.
std::optional<DelayInterval> component_from_zero(const std::vector<DelayInterval>& parts);
std::optional<DelayInterval> component_from_zero(const zones::Federation& federation,
                                                 const ClockValuation& v);

// The same valuation with twice the denominator.
ClockValuation doubled(const ClockValuation& v);
// v + d, d in units of 1/D.
ClockValuation delayed(const ClockValuation& v, std::int64_t d);

// Finer than this the players stop refining (they then skip the open
// intervals that are shorter than 1/D): 64-bit products stay far from overflow.
constexpr std::int64_t max_denominator = std::int64_t{1} << 24;

class Random {
 public:
  explicit Random(std::mt19937_64& engine) : engine_(engine) {}
  // Deterministic across standard libraries (no distribution objects).
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(engine_() % n); }
  bool chance(double p) { return static_cast<double>(engine_() % 1'000'000) < p * 1'000'000.0; }

 private:
  std::mt19937_64& engine_;
};

// The instants d (in units of 1/D) in (from, to] at which some clock reaches
// an integer: the only instants where a zone with integer bounds can be
// entered or left along the delay.
std::vector<std::int64_t> integer_crossings(const ClockValuation& v, std::int64_t from, std::int64_t to);

// A point strictly inside (a, b), in units of 1/(2D): on the 1/D grid if possible.
std::optional<std::int64_t> inside(std::int64_t a, std::int64_t b, std::int64_t D);

// Where a player is (discrete state, valuation, time) and the run so far.
class PlayPosition {
 public:
  PlayPosition(ZoneGraph& graph, PlayedRun& run);

  DiscreteId state = 0;
  ClockValuation v;
  std::int64_t now = 0, since_step = 0;  // in units of 1/v.denominator

  // Transition `index` of the current state fires.
  void take(std::uint32_t index, bool by_controller, bool preempted);
  // Time passes by `fine` units of 1/(2D); the denominator is reduced again
  // as far as the valuation allows.
  void pass(std::int64_t fine);
  // The run ends here.
  void finish(RunOutcome outcome, std::string message);
  // "(P.A, Q.B) at time 7/2".
  [[nodiscard]] std::string where() const;
  [[nodiscard]] Rational time() const { return Rational::of(now, v.denominator); }

 private:
  ZoneGraph& graph_;
  PlayedRun& run_;
};

}  // namespace gotiga::solver::game::concrete
