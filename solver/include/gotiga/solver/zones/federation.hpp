#pragma once
// Federations: finite unions of zones (DBMs) of one dimension, the sets a timed-game solver keeps
// as winning and losing regions. The members are non-empty canonical DBMs; they may overlap and
// the representation is not unique, so set relations are computed exactly by subtraction
// (is_subset_of, set_equals) rather than member-wise.
//
// Every operation is exact on the represented set of (real-valued, non-negative) valuations,
// including strict bounds. Operations mutate in place; the value-returning operators take their
// left operand by value so that temporaries are moved, not copied.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "gotiga/solver/zones/dbm.hpp"

namespace gotiga::zones {

class Federation {
 public:
  explicit Federation(std::uint32_t dimension) : dimension_(dimension) {}  // the empty set
  explicit Federation(DBM zone);                                           // one zone (empty → ∅)
  static Federation universal(std::uint32_t dimension);

  std::uint32_t dimension() const { return dimension_; }
  bool is_empty() const { return zones_.empty(); }
  std::size_t size() const { return zones_.size(); }
  std::span<const DBM> zones() const { return zones_; }
  auto begin() const { return zones_.begin(); }
  auto end() const { return zones_.end(); }

  // Union with one zone: skipped if a member includes it; members it includes are dropped.
  void add(DBM zone);
  void add(const Federation& other);
  void add(Federation&& other);
  // Union without inclusion checks (empty zones are still skipped).
  void append(DBM zone);

  void intersect(const DBM& zone);
  void intersect(const Federation& other);
  void constrain(std::uint32_t i, std::uint32_t j, Bound bound);
  // Set difference. Each member is split along the non-redundant constraints of the subtrahend
  // that it does not already satisfy (at most one piece per constraint; pieces are disjoint).
  void subtract(const DBM& zone);
  void subtract(const Federation& other);

  // Member-wise; see DBM. up/down may leave members included in others (see remove_included).
  void up();
  void down();
  void reset(std::uint32_t clock, std::int32_t value);
  void free(std::uint32_t clock);

  bool contains(std::span<const std::int64_t> numerators, std::int64_t denominator) const;
  bool intersects(const DBM& zone) const;
  bool intersects(const Federation& other) const;
  // Exact set inclusion / equality (by subtraction, stopping at the first uncovered member).
  bool is_subset_of(const DBM& zone) const;
  bool is_subset_of(const Federation& other) const;
  bool set_equals(const Federation& other) const;

  // Drops members included in another member.
  void remove_included();
  // remove_included, then repeatedly replaces two members by their convex hull when the hull is
  // exactly their union. The set is unchanged.
  void reduce();
  // Smallest zone containing the federation (empty DBM for ∅).
  DBM convex_hull() const;

  Federation& operator|=(DBM zone) {
    add(std::move(zone));
    return *this;
  }
  Federation& operator|=(const Federation& other) {
    add(other);
    return *this;
  }
  Federation& operator&=(const DBM& zone) {
    intersect(zone);
    return *this;
  }
  Federation& operator&=(const Federation& other) {
    intersect(other);
    return *this;
  }
  Federation& operator-=(const DBM& zone) {
    subtract(zone);
    return *this;
  }
  Federation& operator-=(const Federation& other) {
    subtract(other);
    return *this;
  }

 private:
  // Applies `op` (returns false when it empties the zone) to every member and drops the emptied
  // ones in one compaction pass (std::erase_if forbids mutating predicates).
  template <class Op>
  void keep_nonempty_after(Op op) {
    std::size_t kept = 0;
    for (std::size_t k = 0; k < zones_.size(); ++k) {
      if (!op(zones_[k])) continue;
      if (kept != k) zones_[kept] = std::move(zones_[k]);
      ++kept;
    }
    zones_.erase(zones_.begin() + static_cast<std::ptrdiff_t>(kept), zones_.end());
  }

  std::uint32_t dimension_;
  std::vector<DBM> zones_;
};

inline Federation operator|(Federation a, const Federation& b) {
  return a |= b;
}
inline Federation operator&(Federation a, const Federation& b) {
  return a &= b;
}
inline Federation operator-(Federation a, const Federation& b) {
  return a -= b;
}
inline Federation operator-(Federation a, const DBM& b) {
  return a -= b;
}

// Readable disjunction of the members' constraint strings: "(x < 1) || (2 <= x && y == 0)";
// a single member is printed without parentheses, "false" for ∅. See to_constraint_string(DBM).
std::string to_constraint_string(const Federation& federation, std::span<const std::string> clock_names);

// a − b as disjoint zones.
Federation subtract(const DBM& a, const DBM& b);

// Pred_t(G, B), the safe timed predecessor ("predt" in UDBM):
//   { v | ∃ d >= 0 : v + d ∈ G  and  ∀ d' ∈ [0, d] : v + d' ∉ B }.
// The delay path is closed at both ends: a point of G ∩ B is not a predecessor, and a point whose
// path touches B at the very instant it reaches G is not either — the environment (whose moves B
// stands for) wins ties, as in UPPAAL-TIGA.
// Computed exactly as ⋃_i ⋂_j [ (G_i↓ − B_j↓) ∪ ((G_i ∩ B_j↓) − B_j)↓ ] over the members G_i of G
// and B_j of B (G_i↓ when B is empty). Pred_t distributes over the union of G: a delay reaching G
// reaches one of its members. Why this is exact: for one convex B_j the delays at which a path meets B_j
// form an interval, so a path reaching G at d avoids B_j on [0, d] iff B_j is not ahead of it at
// all or still ahead at d; for the union, the sets {d | [0, d] avoids B_j} are all prefixes of
// [0, ∞) for a given point, hence totally ordered, and the smallest is one of them — the
// intersection over j of per-B_j predecessors is exactly the predecessor of the union.
Federation predecessor_safe_delay(const Federation& good, const Federation& bad);
Federation predecessor_safe_delay(const Federation& good, const DBM& bad);
// Pred_t(G, B) ∩ within, cheaper than intersecting afterwards: every past is cut to `within` as
// soon as it is formed (exact, because ∩ distributes over the union and intersection above and
// `within` is only applied after each ↓, never to G or B themselves).
Federation predecessor_safe_delay(const Federation& good, const Federation& bad, const DBM& within);

// The environment's timed predecessor in a safety game, where the environment
// attracts to the bad states and `escape` holds the controller's escapes. The
// environment may act at the very instant the controller could escape, so the
// escapes must be avoided only strictly before the arrival (half-open):
//   { v | ∃ d >= 0 : v + d ∈ good  and  ∀ d' ∈ [0, d) : v + d' ∉ escape }.
Federation predecessor_delay_environment(const Federation& good, const Federation& escape);

// { w + e | w ∈ zone, e > 0 }: the points strictly after the zone in time.
DBM strict_up(const DBM& zone);

}  // namespace gotiga::zones
