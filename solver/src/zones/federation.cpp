#include "gotiga/solver/zones/federation.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "minimal_constraints.hpp"

namespace gotiga::zones {
namespace {

void check_dimension(std::uint32_t expected, std::uint32_t actual) {
  if (expected != actual) {
    throw std::invalid_argument("federation of dimension " + std::to_string(expected) +
                                " combined with a zone of dimension " + std::to_string(actual));
  }
}

// Cheap sufficient test for disjointness: a negative 2-cycle between the two matrices.
bool obviously_disjoint(const DBM& a, const DBM& b) {
  const std::uint32_t n = a.dimension();
  for (std::uint32_t i = 0; i < n; ++i) {
    for (std::uint32_t j = 0; j < n; ++j) {
      if (raw::add(a.at(i, j).raw(), b.at(j, i).raw()) < Bound::le_zero_raw) return true;
    }
  }
  return false;
}

// Appends the pieces of a − b to out; b_constraints are b's minimal constraints. The sweep keeps
// `rest` = a ∩ (constraints so far) and cuts off rest ∧ ¬c for every constraint c rest does not
// already satisfy, so the pieces are disjoint and at most one per constraint.
void subtract_into(DBM&& a, const DBM& b, std::span<const ClockConstraint> b_constraints,
                   std::vector<DBM>& out) {
  if (b.is_empty() || obviously_disjoint(a, b)) {
    out.push_back(std::move(a));
    return;
  }
  const std::size_t first_piece = out.size();
  DBM rest(a);
  for (const ClockConstraint& c : b_constraints) {
    if (rest.at(c.i, c.j) <= c.bound) continue;
    DBM piece(rest);
    piece.constrain(c.j, c.i, c.bound.complement());  // non-empty: rest does not imply c
    out.push_back(std::move(piece));
    if (!rest.constrain(c)) {
      // a ∩ b = ∅ after all: keep a whole rather than in pieces.
      out.erase(out.begin() + static_cast<std::ptrdiff_t>(first_piece), out.end());
      out.push_back(std::move(a));
      return;
    }
  }
}

}  // namespace

Federation::Federation(DBM zone) : dimension_(zone.dimension()) {
  if (!zone.is_empty()) zones_.push_back(std::move(zone));
}

Federation Federation::universal(std::uint32_t dimension) {
  return Federation(DBM::universal(dimension));
}

void Federation::append(DBM zone) {
  check_dimension(dimension_, zone.dimension());
  if (!zone.is_empty()) zones_.push_back(std::move(zone));
}

void Federation::add(DBM zone) {
  check_dimension(dimension_, zone.dimension());
  if (zone.is_empty()) return;
  for (const DBM& z : zones_) {
    if (zone.is_subset_of(z)) return;
  }
  std::erase_if(zones_, [&](const DBM& z) { return z.is_subset_of(zone); });
  zones_.push_back(std::move(zone));
}

void Federation::add(const Federation& other) {
  check_dimension(dimension_, other.dimension_);
  for (const DBM& z : other.zones_) add(z);
}

void Federation::add(Federation&& other) {
  check_dimension(dimension_, other.dimension_);
  if (zones_.empty()) {
    zones_ = std::move(other.zones_);
    return;
  }
  for (DBM& z : other.zones_) add(std::move(z));
  other.zones_.clear();
}

void Federation::intersect(const DBM& zone) {
  check_dimension(dimension_, zone.dimension());
  keep_nonempty_after([&](DBM& z) { return z.intersect(zone); });
}

void Federation::intersect(const Federation& other) {
  check_dimension(dimension_, other.dimension_);
  if (other.zones_.size() == 1) {
    intersect(other.zones_.front());
    return;
  }
  std::vector<DBM> result;
  for (const DBM& a : zones_) {
    for (const DBM& b : other.zones_) {
      if (obviously_disjoint(a, b)) continue;
      DBM both(a);
      if (both.intersect(b)) result.push_back(std::move(both));
    }
  }
  zones_ = std::move(result);
}

void Federation::constrain(std::uint32_t i, std::uint32_t j, Bound bound) {
  keep_nonempty_after([&](DBM& z) { return z.constrain(i, j, bound); });
}

namespace {
// Deepest cuts first: they make more of the later constraints implied, so fewer pieces (measured
// in bench_zones, e.g. 14.0 → 12.8 pieces at dimension 16).
void order_deepest_cut_first(std::vector<ClockConstraint>& constraints, const DBM& a) {
  auto depth = [&](const ClockConstraint& c) {
    return std::int64_t{a.at(c.i, c.j).raw()} - std::int64_t{c.bound.raw()};
  };
  std::stable_sort(constraints.begin(), constraints.end(),
                   [&](const ClockConstraint& x, const ClockConstraint& y) { return depth(x) > depth(y); });
}
}  // namespace

void Federation::subtract(const DBM& zone) {
  check_dimension(dimension_, zone.dimension());
  if (zones_.empty() || zone.is_empty()) return;
  std::vector<DBM> result;
  result.reserve(zones_.size());
  if (zones_.size() == 1) {
    // One member: only the constraints that cut it are needed (skips most redundancy tests).
    auto constraints = detail::minimal_constraints(zone, &zones_.front());
    order_deepest_cut_first(constraints, zones_.front());
    subtract_into(std::move(zones_.front()), zone, constraints, result);
  } else {
    std::vector<ClockConstraint> all;  // computed on first need
    std::vector<ClockConstraint> ordered;
    bool computed = false;
    for (DBM& z : zones_) {
      if (obviously_disjoint(z, zone)) {
        result.push_back(std::move(z));
        continue;
      }
      if (!computed) {
        all = zone.minimal_constraints();
        computed = true;
      }
      ordered.clear();
      for (const ClockConstraint& c : all) {
        if (c.bound < z.at(c.i, c.j)) ordered.push_back(c);
      }
      order_deepest_cut_first(ordered, z);
      subtract_into(std::move(z), zone, ordered, result);
    }
  }
  zones_ = std::move(result);
}

void Federation::subtract(const Federation& other) {
  check_dimension(dimension_, other.dimension_);
  for (const DBM& z : other.zones_) {
    if (zones_.empty()) return;
    subtract(z);
  }
}

void Federation::up() {
  for (DBM& z : zones_) z.up();
}

void Federation::down() {
  for (DBM& z : zones_) z.down();
}

void Federation::reset(std::uint32_t clock, std::int32_t value) {
  for (DBM& z : zones_) z.reset(clock, value);
}

void Federation::free(std::uint32_t clock) {
  for (DBM& z : zones_) z.free(clock);
}

bool Federation::contains(std::span<const std::int64_t> numerators, std::int64_t denominator) const {
  for (const DBM& z : zones_) {
    if (z.contains(numerators, denominator)) return true;
  }
  return false;
}

bool Federation::intersects(const DBM& zone) const {
  for (const DBM& z : zones_) {
    if (z.intersects(zone)) return true;
  }
  return false;
}

bool Federation::intersects(const Federation& other) const {
  for (const DBM& z : other.zones_) {
    if (intersects(z)) return true;
  }
  return false;
}

bool Federation::is_subset_of(const DBM& zone) const {
  for (const DBM& z : zones_) {
    if (!z.is_subset_of(zone)) return false;
  }
  return true;
}

bool Federation::is_subset_of(const Federation& other) const {
  check_dimension(dimension_, other.dimension_);
  for (const DBM& z : zones_) {
    bool covered_by_one = false;
    for (const DBM& o : other.zones_) {
      if (z.is_subset_of(o)) {
        covered_by_one = true;
        break;
      }
    }
    if (covered_by_one) continue;
    Federation rest(z);
    for (const DBM& o : other.zones_) {
      rest.subtract(o);
      if (rest.is_empty()) break;
    }
    if (!rest.is_empty()) return false;
  }
  return true;
}

bool Federation::set_equals(const Federation& other) const {
  return is_subset_of(other) && other.is_subset_of(*this);
}

void Federation::remove_included() {
  // A member is dropped when it is included in a member still present. Of equal members the last
  // survives; a dropped member's includer is itself included in a survivor (transitivity), so the
  // set is unchanged.
  const std::size_t count = zones_.size();
  std::vector<bool> dropped(count, false);
  for (std::size_t a = 0; a < count; ++a) {
    for (std::size_t b = 0; b < count; ++b) {
      if (a != b && !dropped[b] && zones_[a].is_subset_of(zones_[b])) {
        dropped[a] = true;
        break;
      }
    }
  }
  std::size_t kept = 0;
  for (std::size_t k = 0; k < count; ++k) {
    if (dropped[k]) continue;
    if (kept != k) zones_[kept] = std::move(zones_[k]);
    ++kept;
  }
  zones_.erase(zones_.begin() + static_cast<std::ptrdiff_t>(kept), zones_.end());
}

namespace {
// The closures of a and b are disjoint (a weak negative 2-cycle): a ∪ b is then not even
// connected, let alone convex. A cheap test before the exact one.
bool closures_disjoint(const DBM& a, const DBM& b) {
  const std::uint32_t n = a.dimension();
  const auto ra = a.raw_matrix();
  const auto rb = b.raw_matrix();
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = 0; j < n; ++j) {
      const Bound x = Bound::from_raw(ra[i * n + j]), y = Bound::from_raw(rb[j * n + i]);
      if (!x.is_infinite() && !y.is_infinite() && x.constant() + y.constant() < 0) return true;
    }
  return false;
}

// a ∪ b is convex, given hull = their convex hull: hull − a ⊆ b. In canonical form hull's entries
// are the entrywise maxima, so hull − a is the union of hull ∧ ¬c over the entries c of a that
// are tighter than hull's (redundant entries only add overlapping pieces). Each piece is tested
// against b as soon as it is formed, stopping at the first that sticks out; no minimal-constraint
// computation is needed.
bool union_is_convex(const DBM& a, const DBM& b, const DBM& hull) {
  const std::uint32_t n = a.dimension();
  for (std::uint32_t i = 0; i < n; ++i) {
    for (std::uint32_t j = 0; j < n; ++j) {
      const Bound limit = a.at(i, j);
      if (i == j || !(limit < hull.at(i, j))) continue;
      DBM piece(hull);
      if (!piece.constrain(j, i, limit.complement())) continue;
      if (!piece.is_subset_of(b)) return false;
    }
  }
  return true;
}
}  // namespace

void Federation::reduce() {
  remove_included();
  // Passes over all pairs until one merges nothing. A merged hull stays in place and is compared
  // with the members after it in the same pass (and with all of them in the next), rather than
  // restarting at the first pair after every merge.
  bool merged = true;
  while (merged) {
    merged = false;
    for (std::size_t a = 0; a < zones_.size(); ++a) {
      for (std::size_t b = a + 1; b < zones_.size();) {
        if (!closures_disjoint(zones_[a], zones_[b])) {
          DBM hull(zones_[a]);
          hull.convex_hull_with(zones_[b]);
          if (union_is_convex(zones_[a], zones_[b], hull)) {
            zones_[a] = std::move(hull);
            zones_[b] = std::move(zones_.back());
            zones_.pop_back();
            merged = true;
            continue;  // b now holds another member
          }
        }
        ++b;
      }
    }
    if (merged) remove_included();
  }
}

DBM Federation::convex_hull() const {
  DBM hull = DBM::empty(dimension_);
  for (const DBM& z : zones_) hull.convex_hull_with(z);
  return hull;
}

std::string to_constraint_string(const Federation& federation, std::span<const std::string> clock_names) {
  if (federation.is_empty()) return "false";
  if (federation.size() == 1) return to_constraint_string(federation.zones()[0], clock_names);
  std::string text;
  for (const DBM& z : federation) {
    if (!text.empty()) text += " || ";
    text += '(';  // appended piecewise: GCC 12 warns (-Wrestrict) on "(" + s + ")"
    text += to_constraint_string(z, clock_names);
    text += ')';
  }
  return text;
}

Federation subtract(const DBM& a, const DBM& b) {
  check_dimension(a.dimension(), b.dimension());
  Federation result(a);
  result.subtract(b);
  return result;
}

namespace {
// Pred_t(g, b) ∩ within for one convex good and one convex bad zone, given g↓ ∩ within:
// (g↓ − b↓) ∪ ((g ∩ b↓) − b)↓.
Federation predecessor_one_bad(const DBM& good, const DBM& good_down, const DBM& bad, const DBM& bad_down,
                               const DBM* within) {
  Federation result(good_down);
  result.subtract(bad_down);
  DBM before(good);
  if (before.intersect(bad_down)) {
    Federation reach_before_bad(std::move(before));
    reach_before_bad.subtract(bad);
    reach_before_bad.down();
    if (within != nullptr) reach_before_bad.intersect(*within);
    result.add(std::move(reach_before_bad));
  }
  return result;
}

// Pred_t distributes over the union of G (the delay that reaches G reaches one of its members),
// so it is computed per member g: ⋃_g ⋂_j Pred_t(g, B_j). Per member only the bad zones that g's
// past meets take part, which keeps the intersections small (intersecting the per-B_j
// predecessors of the whole of G multiplied their sizes).
Federation predecessor(const Federation& good, const Federation& bad, const DBM* within) {
  check_dimension(good.dimension(), bad.dimension());
  if (within != nullptr) check_dimension(good.dimension(), within->dimension());
  std::vector<DBM> bad_past;
  bad_past.reserve(bad.size());
  for (const DBM& b : bad) {
    bad_past.push_back(b);
    bad_past.back().down();
  }
  Federation result(good.dimension());
  for (const DBM& g : good) {
    DBM past(g);
    past.down();
    DBM restricted_past(past);
    if (within != nullptr && !restricted_past.intersect(*within)) continue;
    Federation piece(restricted_past);
    for (std::size_t j = 0; j < bad.size(); ++j) {
      const DBM& b = bad.zones()[j];
      // A bad zone that no point of g's past can delay into removes nothing. (Tested on the
      // unrestricted past: the path may leave `within`.)
      if (!past.intersects(b)) continue;
      piece.intersect(predecessor_one_bad(g, restricted_past, b, bad_past[j], within));
      if (piece.is_empty()) break;
      piece.remove_included();
    }
    result.add(std::move(piece));
  }
  return result;
}
}  // namespace

Federation predecessor_safe_delay(const Federation& good, const Federation& bad) {
  return predecessor(good, bad, nullptr);
}

Federation predecessor_safe_delay(const Federation& good, const DBM& bad) {
  return predecessor(good, Federation(bad), nullptr);
}

Federation predecessor_safe_delay(const Federation& good, const Federation& bad, const DBM& within) {
  return predecessor(good, bad, &within);
}

}  // namespace gotiga::zones
