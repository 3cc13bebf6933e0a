#pragma once
// Exact rational valuations, random zones and exact set-semantics oracles for the zone tests.

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <ostream>
#include <random>
#include <vector>

#include "gotiga/solver/zones/dbm.hpp"
#include "gotiga/solver/zones/federation.hpp"

namespace gotiga::zones {
// Readable failure messages: the raw matrix as bounds.
inline void PrintTo(const DBM& z, std::ostream* os) {
  if (z.is_empty()) {
    *os << "empty DBM(" << z.dimension() << ")";
    return;
  }
  *os << "DBM(" << z.dimension() << ")[";
  for (std::uint32_t i = 0; i < z.dimension(); ++i) {
    *os << (i ? " | " : "");
    for (std::uint32_t j = 0; j < z.dimension(); ++j) *os << (j ? " " : "") << z.at(i, j).to_string();
  }
  *os << "]";
}
}  // namespace gotiga::zones

namespace gotiga::zones::testing {

// A normalised fraction num/den with den > 0; the tests keep values small, so int64 suffices.
struct Q {
  std::int64_t num = 0;
  std::int64_t den = 1;
  Q() = default;
  Q(std::int64_t n, std::int64_t d = 1) : num(n), den(d) {  // NOLINT: implicit from integers on purpose
    if (den < 0) num = -num, den = -den;
    const std::int64_t g = std::gcd(num < 0 ? -num : num, den);
    if (g > 1) num /= g, den /= g;
  }
  friend Q operator+(Q a, Q b) { return Q(a.num * b.den + b.num * a.den, a.den * b.den); }
  friend Q operator-(Q a, Q b) { return Q(a.num * b.den - b.num * a.den, a.den * b.den); }
  friend Q operator*(Q a, Q b) { return Q(a.num * b.num, a.den * b.den); }
  friend Q half(Q a) { return Q(a.num, a.den * 2); }
  friend bool operator==(Q a, Q b) { return a.num == b.num && a.den == b.den; }
  friend auto operator<=>(Q a, Q b) { return a.num * b.den <=> b.num * a.den; }
};

using Point = std::vector<Q>;  // Point[0] is the reference clock, always 0

inline bool satisfies(const Point& p, std::uint32_t i, std::uint32_t j, Bound b) {
  if (b.is_infinite()) return true;
  const Q d = p[i] - p[j];
  const Q c(b.constant());
  return b.is_strict() ? d < c : d <= c;
}

// Independent of DBM::contains: checks every entry against the point.
inline bool in_zone(const DBM& z, const Point& p) {
  if (z.is_empty()) return false;
  for (std::uint32_t i = 0; i < z.dimension(); ++i) {
    if (p[i] < Q(0)) return false;
    for (std::uint32_t j = 0; j < z.dimension(); ++j) {
      if (!satisfies(p, i, j, z.at(i, j))) return false;
    }
  }
  return true;
}

// Through the library's own exact membership test (common denominator).
inline bool contains(const DBM& z, const Point& p) {
  std::int64_t den = 1;
  for (const Q& q : p) den = std::lcm(den, q.den);
  std::vector<std::int64_t> nums;
  for (const Q& q : p) nums.push_back(q.num * (den / q.den));
  return z.contains(nums, den);
}

inline bool contains(const Federation& f, const Point& p) {
  for (const DBM& z : f) {
    if (in_zone(z, p)) return true;
  }
  return false;
}

inline Point delayed(const Point& p, Q t) {
  Point q = p;
  for (std::size_t k = 1; k < q.size(); ++k) q[k] = q[k] + t;
  return q;
}

// Sorted candidate values: the given boundaries that are >= 0, 0 itself, the midpoints between
// consecutive ones and one value beyond the last. A set whose membership along a line changes only
// at the boundaries is decided exactly by these representatives.
inline std::vector<Q> representatives(std::vector<Q> boundaries) {
  boundaries.push_back(Q(0));
  std::erase_if(boundaries, [](Q q) { return q < Q(0); });
  std::sort(boundaries.begin(), boundaries.end());
  boundaries.erase(std::unique(boundaries.begin(), boundaries.end()), boundaries.end());
  std::vector<Q> out;
  for (std::size_t k = 0; k < boundaries.size(); ++k) {
    out.push_back(boundaries[k]);
    out.push_back(k + 1 < boundaries.size() ? half(boundaries[k] + boundaries[k + 1]) : boundaries[k] + Q(1));
  }
  return out;
}

// Delays t >= 0 at which p + sign*t crosses a bound of z with the reference clock (or a clock hits 0).
inline void delay_boundaries(const DBM& z, const Point& p, int sign, std::vector<Q>& out) {
  for (std::uint32_t k = 1; k < p.size(); ++k) {
    if (sign < 0) out.push_back(p[k]);
    const Bound upper = z.at(k, 0);  // p_k + s t ≺ c
    if (!upper.is_infinite()) out.push_back((Q(upper.constant()) - p[k]) * Q(sign));
    const Bound lower = z.at(0, k);  // -(p_k + s t) ≺ c
    if (!lower.is_infinite()) out.push_back((Q(-lower.constant()) - p[k]) * Q(sign));
  }
}

// Oracle: p ∈ Z↑ ⟺ ∃ t >= 0 : p - t ∈ Z.
inline bool in_up(const DBM& z, const Point& p) {
  std::vector<Q> b;
  delay_boundaries(z, p, -1, b);
  for (Q t : representatives(b)) {
    if (in_zone(z, delayed(p, Q(0) - t))) return true;
  }
  return false;
}

// Oracle: p ∈ Z↓ ⟺ ∃ t >= 0 : p + t ∈ Z.
inline bool in_down(const DBM& z, const Point& p) {
  std::vector<Q> b;
  delay_boundaries(z, p, 1, b);
  for (Q t : representatives(b)) {
    if (in_zone(z, delayed(p, t))) return true;
  }
  return false;
}

// Oracle: ∃ r >= 0 : p[clock := r] ∈ Z.
inline bool in_free(const DBM& z, const Point& p, std::uint32_t clock) {
  std::vector<Q> b;
  for (std::uint32_t j = 0; j < p.size(); ++j) {
    if (j == clock) continue;
    const Bound up = z.at(clock, j);  // r - p_j ≺ c
    if (!up.is_infinite()) b.push_back(Q(up.constant()) + p[j]);
    const Bound lo = z.at(j, clock);  // p_j - r ≺ c
    if (!lo.is_infinite()) b.push_back(p[j] - Q(lo.constant()));
  }
  for (Q r : representatives(b)) {
    Point q = p;
    q[clock] = r;
    if (in_zone(z, q)) return true;
  }
  return false;
}

inline bool in_reset(const DBM& z, const Point& p, std::uint32_t clock, std::int32_t value) {
  return p[clock] == Q(value) && in_free(z, p, clock);
}

// Oracle for Pred_t(G, B): walk the representative delays in order; the first one that meets B
// blocks every later one (the path is closed), the first one in G (and not in B) wins.
inline bool in_pred_t(const Federation& good, const Federation& bad, const Point& p) {
  std::vector<Q> b;
  for (const DBM& z : good) delay_boundaries(z, p, 1, b);
  for (const DBM& z : bad) delay_boundaries(z, p, 1, b);
  for (Q t : representatives(b)) {
    const Point q = delayed(p, t);
    if (contains(bad, q)) return false;
    if (contains(good, q)) return true;
  }
  return false;
}

// The environment's predecessor: good reached at some delay with escape avoided strictly before it.
// In time order, a boundary instant is reached before anything at it can block (good first); inside
// an open interval an escape there lies before every arrival in it (escape first).
inline bool in_pred_environment(const Federation& good, const Federation& escape, const Point& p) {
  std::vector<Q> b;
  for (const DBM& z : good) delay_boundaries(z, p, 1, b);
  for (const DBM& z : escape) delay_boundaries(z, p, 1, b);
  const std::vector<Q> reps = representatives(b);  // boundary, interior, boundary, interior, ...
  for (std::size_t k = 0; k < reps.size(); ++k) {
    const Point q = delayed(p, reps[k]);
    const bool is_good = contains(good, q), is_escape = contains(escape, q);
    if (k % 2 == 0 ? is_good : (is_good && !is_escape)) return true;
    if (is_escape) return false;
  }
  return false;
}

class ZoneRandom {
 public:
  explicit ZoneRandom(std::uint64_t seed) : rng_(seed) {}

  int uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool chance(double p) { return std::bernoulli_distribution(p)(rng_); }

  Bound bound(int max_constant) {
    const int c = uniform(-max_constant, max_constant);
    return chance(0.5) ? Bound::weak(c) : Bound::strict(c);
  }

  // A random zone with constants in [-K, K]: random constraints (some equalities), sometimes
  // delayed, pasted, reset. Rarely empty.
  DBM zone(std::uint32_t dim, int K) {
    DBM z = chance(0.2) ? DBM::zero(dim) : DBM::universal(dim);
    if (dim == 1) {
      if (chance(0.1)) z.set_empty();
      return z;
    }
    if (z.at(1, 0) == Bound::le_zero()) z.up();
    const int steps = uniform(1, static_cast<int>(2 * dim));
    for (int s = 0; s < steps; ++s) {
      const auto i = static_cast<std::uint32_t>(uniform(0, static_cast<int>(dim) - 1));
      auto j = static_cast<std::uint32_t>(uniform(0, static_cast<int>(dim) - 2));
      if (j >= i) ++j;
      const int action = uniform(0, 19);
      if (action == 0) {
        z.up();
      } else if (action == 1) {
        z.down();
      } else if (action == 2 && i != 0) {
        z.reset(i, uniform(0, K));
      } else if (action == 3) {
        const int c = uniform(-K, K);  // x_i - x_j == c
        if (z.satisfies_some(i, j, Bound::weak(c)) && z.satisfies_some(j, i, Bound::weak(-c))) {
          z.constrain(i, j, Bound::weak(c));
          z.constrain(j, i, Bound::weak(-c));
        }
      } else {
        const Bound b = bound(K);
        if (z.satisfies_some(i, j, b) || chance(0.02)) z.constrain(i, j, b);
      }
    }
    return z;
  }

  Federation federation(std::uint32_t dim, int K, int max_members) {
    Federation f(dim);
    const int count = uniform(0, max_members);
    for (int k = 0; k < count; ++k) f.append(zone(dim, K));
    return f;
  }

  Q fraction_in(Q lo, Q hi) {  // strictly inside (lo, hi), lo < hi
    static constexpr std::int64_t dens[] = {2, 3, 4, 5, 8};
    const std::int64_t d = dens[uniform(0, 4)];
    const std::int64_t n = uniform(1, static_cast<int>(d) - 1);
    return lo + (hi - lo) * Q(n, d);
  }

  // A uniformly random point with coordinates in [0, limit] and denominators 1..4 (boundary
  // points are frequent, which is where strictness matters).
  Point point(std::uint32_t dim, int limit) {
    Point p(dim, Q(0));
    for (std::uint32_t k = 1; k < dim; ++k) {
      const std::int64_t den = uniform(1, 4);
      p[k] = Q(uniform(0, static_cast<int>(limit * den)), den);
    }
    return p;
  }

  // A point inside a non-empty canonical zone, chosen clock by clock (canonical zones extend every
  // partial solution); boundary values are taken whenever the bound is weak, with some probability.
  Point point_in(const DBM& z) {
    const std::uint32_t n = z.dimension();
    Point p(n, Q(0));
    for (std::uint32_t k = 1; k < n; ++k) {
      Q lo(0);
      bool lo_strict = false;
      bool has_hi = false;
      Q hi(0);
      bool hi_strict = false;
      for (std::uint32_t j = 0; j < k; ++j) {
        const Bound l = z.at(j, k);  // p_j - x_k ≺ c  ⇒  x_k ≻ p_j - c
        if (!l.is_infinite()) {
          const Q v = p[j] - Q(l.constant());
          if (v > lo || (v == lo && l.is_strict())) lo = v, lo_strict = l.is_strict();
        }
        const Bound u = z.at(k, j);  // x_k - p_j ≺ c
        if (!u.is_infinite()) {
          const Q v = p[j] + Q(u.constant());
          if (!has_hi || v < hi || (v == hi && u.is_strict()))
            hi = v, hi_strict = u.is_strict(), has_hi = true;
        }
      }
      const int pick = uniform(0, 2);
      if (pick == 0 && !lo_strict) {
        p[k] = lo;
      } else if (pick == 1 && has_hi && !hi_strict) {
        p[k] = hi;
      } else if (has_hi && hi == lo) {
        p[k] = lo;  // a point interval (both weak in a non-empty zone)
      } else {
        p[k] = fraction_in(lo, has_hi ? hi : lo + Q(uniform(1, 3)));
      }
    }
    return p;
  }

  // Moves one coordinate by a tiny amount: points just inside or outside a boundary.
  Point nudge(Point p) {
    if (p.size() < 2) return p;
    const auto k = static_cast<std::uint32_t>(uniform(1, static_cast<int>(p.size()) - 1));
    const Q eps(1, 16);
    p[k] = chance(0.5) ? p[k] + eps : p[k] - eps;
    if (p[k] < Q(0)) p[k] = Q(0);
    return p;
  }

  // Mix of points inside the given zones (exact and nudged) and uniform ones.
  std::vector<Point> points_around(const std::vector<const DBM*>& zones, std::uint32_t dim, int limit,
                                   int count) {
    std::vector<Point> out;
    std::vector<const DBM*> nonempty;
    for (const DBM* z : zones) {
      if (!z->is_empty()) nonempty.push_back(z);
    }
    for (int k = 0; k < count; ++k) {
      const int kind = uniform(0, 2);
      if (kind == 2 || nonempty.empty()) {
        out.push_back(point(dim, limit));
      } else {
        Point p = point_in(*nonempty[uniform(0, static_cast<int>(nonempty.size()) - 1)]);
        out.push_back(kind == 1 ? nudge(std::move(p)) : std::move(p));
      }
    }
    return out;
  }

  std::mt19937_64& engine() { return rng_; }

 private:
  std::mt19937_64 rng_;
};

// Every entry is the tightest bound: closing again changes nothing, triangle inequality holds.
inline bool is_canonical(const DBM& z) {
  if (z.is_empty()) return true;
  const std::uint32_t n = z.dimension();
  for (std::uint32_t i = 0; i < n; ++i) {
    if (z.at(i, i) != Bound::le_zero()) return false;
    if (z.at(0, i) > Bound::le_zero()) return false;
    for (std::uint32_t j = 0; j < n; ++j) {
      for (std::uint32_t k = 0; k < n; ++k) {
        if (z.at(i, j) > z.at(i, k) + z.at(k, j)) return false;
      }
    }
  }
  return true;
}

}  // namespace gotiga::zones::testing
