// The environment's timed predecessor (see federation.hpp).

#include "gotiga/solver/zones/federation.hpp"

namespace gotiga::zones {

DBM strict_up(const DBM& zone) {
  DBM result(zone);
  if (result.is_empty()) return result;
  result.up();
  // After up() only the lower bounds (row 0) restrict the zone from below in
  // time; a positive delay makes each of them strict.
  for (std::uint32_t k = 1; k < result.dimension(); ++k) {
    const Bound lower = result.at(0, k);
    if (lower.is_weak()) result.constrain(0, k, Bound::strict(lower.constant()));
  }
  return result;
}

namespace {

// For one convex escape zone b, a point v reaches `good` in time at some d no
// later than the first instant a(v) its path meets b (a = ∞ if never):
//   never meets b:               (G↓ − b↓)
//   arrives at or before a > 0:  ((G ∩ b↓) − strict_up(b))↓
//   a = 0 and v ∈ G:             (G ∩ b)      (the last case misses v ∈ G ∩ b
//                                              when b also lies before v)
Federation predecessor_one_escape(const DBM& good, const DBM& good_down, const DBM& escape) {
  DBM escape_down(escape);
  escape_down.down();
  Federation result(good_down);
  result.subtract(escape_down);
  DBM before(good);
  if (before.intersect(escape_down)) {
    Federation arrive_first(std::move(before));
    arrive_first.subtract(strict_up(escape));
    arrive_first.down();
    result.add(std::move(arrive_first));
  }
  DBM now(good);
  if (now.intersect(escape)) result.add(std::move(now));
  return result;
}

}  // namespace

// For several escape zones the admissible arrival instants of each form a
// prefix [0, a_j] of the time line; their intersection is the smallest of
// them, so the intersection of the per-zone predecessors is exact. Computed per
// member of `good`, as zones::predecessor_safe_delay: the predecessor
// distributes over the union of the target set (a delay reaching it reaches a
// member), and each member's past meets only some of the escape zones.
Federation predecessor_delay_environment(const Federation& good, const Federation& escape) {
  Federation result(good.dimension());
  for (const DBM& g : good) {
    DBM past(g);
    past.down();
    Federation piece(past);
    for (const DBM& b : escape) {
      // An escape zone no point of which can delay into g is never on a path to it.
      if (!past.intersects(b)) continue;
      piece.intersect(predecessor_one_escape(g, past, b));
      if (piece.is_empty()) break;
      piece.remove_included();
    }
    result.add(std::move(piece));
  }
  return result;
}

}  // namespace gotiga::zones
