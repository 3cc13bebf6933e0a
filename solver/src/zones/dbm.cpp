#include "gotiga/solver/zones/dbm.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "matrix_pool.hpp"

namespace gotiga::zones {

using Raw = Bound::Raw;
constexpr Raw kInf = Bound::infinity_raw;
constexpr Raw kLeZero = Bound::le_zero_raw;

DBM DBM::allocate(std::uint32_t dimension) {
  if (dimension == 0 || dimension > max_dimension) {
    throw std::invalid_argument("DBM dimension " + std::to_string(dimension) + " is outside 1.." +
                                std::to_string(max_dimension));
  }
  return DBM(dimension, detail::allocate_matrix(dimension));
}

DBM::DBM(const DBM& other) : raw_(nullptr), dimension_(other.dimension_) {
  if (other.raw_ == nullptr) return;
  raw_ = detail::allocate_matrix(dimension_);
  std::memcpy(raw_, other.raw_, sizeof(Raw) * dimension_ * dimension_);
}

DBM& DBM::operator=(const DBM& other) {
  if (this == &other) return *this;
  if (dimension_ != other.dimension_ || raw_ == nullptr) {
    detail::release_matrix(raw_, dimension_);
    raw_ = other.raw_ == nullptr ? nullptr : detail::allocate_matrix(other.dimension_);
    dimension_ = other.dimension_;
  }
  if (raw_ != nullptr) std::memcpy(raw_, other.raw_, sizeof(Raw) * dimension_ * dimension_);
  return *this;
}

DBM& DBM::operator=(DBM&& other) noexcept {
  if (this == &other) return *this;
  detail::release_matrix(raw_, dimension_);
  raw_ = other.raw_;
  dimension_ = other.dimension_;
  other.raw_ = nullptr;
  other.dimension_ = 0;
  return *this;
}

DBM::~DBM() {
  detail::release_matrix(raw_, dimension_);
}

DBM DBM::universal(std::uint32_t dimension) {
  DBM z = allocate(dimension);
  z.set_universal();
  return z;
}

DBM DBM::zero(std::uint32_t dimension) {
  DBM z = allocate(dimension);
  z.set_zero();
  return z;
}

DBM DBM::empty(std::uint32_t dimension) {
  DBM z = allocate(dimension);
  z.set_empty();
  return z;
}

void DBM::set_universal() {
  const std::uint32_t n = dimension_;
  std::fill(raw_, raw_ + n * n, kInf);
  for (std::uint32_t j = 0; j < n; ++j) entry(0, j) = kLeZero;
  for (std::uint32_t i = 0; i < n; ++i) entry(i, i) = kLeZero;
}

void DBM::set_zero() {
  std::fill(raw_, raw_ + dimension_ * dimension_, kLeZero);
}

void DBM::set_empty() {
  // Only entry (0,0) is significant; the rest is filled so that the storage is deterministic.
  std::fill(raw_, raw_ + dimension_ * dimension_, Bound::lt_zero_raw);
}

DBM DBM::from_bounds(std::uint32_t dimension, std::span<const Bound> matrix) {
  if (matrix.size() != std::size_t{dimension} * dimension) {
    throw std::invalid_argument("DBM::from_bounds: matrix size does not match the dimension");
  }
  DBM z = allocate(dimension);
  for (std::size_t k = 0; k < matrix.size(); ++k) z.raw_[k] = matrix[k].raw();
  // Clocks are non-negative; the diagonal is at most (<=, 0).
  for (std::uint32_t j = 0; j < dimension; ++j) z.entry(0, j) = std::min(z.entry(0, j), kLeZero);
  for (std::uint32_t i = 0; i < dimension; ++i) {
    if (z.entry(i, i) < kLeZero) {
      z.set_empty();
      return z;
    }
    z.entry(i, i) = kLeZero;
  }
  z.close();
  return z;
}

DBM DBM::from_constraints(std::uint32_t dimension, std::span<const ClockConstraint> constraints) {
  DBM z = universal(dimension);
  for (const ClockConstraint& c : constraints) {
    if (c.i >= dimension || c.j >= dimension) {
      throw std::invalid_argument("DBM::from_constraints: clock index out of range");
    }
    if (c.i == c.j) {
      if (c.bound < Bound::le_zero()) z.set_empty();
      continue;
    }
    if (!z.constrain(c)) break;
  }
  return z;
}

namespace {
// target[l] = min(target[l], via + source[l]) for a finite `via`; the rows must not overlap, which
// lets the compiler vectorise the loop.
inline void relax_row(Raw* __restrict__ target, const Raw* __restrict__ source, Raw via, std::uint32_t n) {
  for (std::uint32_t l = 0; l < n; ++l) {
    const Raw r = source[l];
    const Raw s = r == kInf ? kInf : via + r - ((via | r) & 1);
    target[l] = s < target[l] ? s : target[l];
  }
}
}  // namespace

bool DBM::close() {
  const std::uint32_t n = dimension_;
  Raw* m = raw_;
  Raw pivot_row[max_dimension];
  for (std::uint32_t k = 0; k < n; ++k) {
    // Row k does not change while k is the pivot (m[k][k] >= 0), so a copy is exact.
    std::memcpy(pivot_row, m + std::size_t{k} * n, sizeof(Raw) * n);
    for (std::uint32_t i = 0; i < n; ++i) {
      Raw* ri = m + std::size_t{i} * n;
      const Raw mik = ri[k];
      if (i == k || mik == kInf) continue;
      relax_row(ri, pivot_row, mik, n);
      if (ri[i] < kLeZero) {
        set_empty();
        return false;
      }
    }
  }
  return true;
}

void DBM::close_after_tightening(std::uint32_t i, std::uint32_t j) {
  // One pass suffices: a new shortest path uses the tightened edge at most once, and column i and
  // row j (read below) cannot change because every cycle through the edge is >= (<=,0).
  const std::uint32_t n = dimension_;
  Raw* m = raw_;
  const Raw mij = m[std::size_t{i} * n + j];
  Raw row_j[max_dimension];
  std::memcpy(row_j, m + std::size_t{j} * n, sizeof(Raw) * n);
  for (std::uint32_t k = 0; k < n; ++k) {
    const Raw mki = m[std::size_t{k} * n + i];
    if (k == j || mki == kInf) continue;
    relax_row(m + std::size_t{k} * n, row_j, raw::add(mki, mij), n);
  }
}

bool DBM::constrain(std::uint32_t i, std::uint32_t j, Bound bound) {
  if (is_empty()) return false;
  const Raw b = bound.raw();
  if (b >= entry(i, j)) return true;
  if (raw::add(b, entry(j, i)) < kLeZero) {
    set_empty();
    return false;
  }
  entry(i, j) = b;
  close_after_tightening(i, j);
  return true;
}

bool DBM::satisfies_some(std::uint32_t i, std::uint32_t j, Bound bound) const {
  return !is_empty() && raw::add(bound.raw(), entry(j, i)) >= kLeZero;
}

bool DBM::intersect(const DBM& other) {
  if (is_empty()) return false;
  if (other.is_empty()) {
    set_empty();
    return false;
  }
  const std::uint32_t n = dimension_;
  const std::size_t size = std::size_t{n} * n;
  std::uint32_t tighter = 0;
  for (std::size_t k = 0; k < size; ++k) tighter += other.raw_[k] < raw_[k];
  if (tighter == 0) return true;
  if (tighter < n) {
    // A few O(n²) re-closures are cheaper than one O(n³) closure.
    for (std::uint32_t i = 0; i < n; ++i) {
      for (std::uint32_t j = 0; j < n; ++j) {
        if (other.entry(i, j) < entry(i, j) && !constrain(i, j, other.at(i, j))) return false;
      }
    }
    return true;
  }
  for (std::size_t k = 0; k < size; ++k) raw_[k] = std::min(raw_[k], other.raw_[k]);
  return close();
}

bool DBM::intersects(const DBM& other) const {
  if (is_empty() || other.is_empty()) return false;
  // Cheap necessary condition first: a negative 2-cycle between the two matrices.
  const std::uint32_t n = dimension_;
  for (std::uint32_t i = 0; i < n; ++i) {
    for (std::uint32_t j = 0; j < n; ++j) {
      if (raw::add(entry(i, j), other.entry(j, i)) < kLeZero) return false;
    }
  }
  // Longer negative cycles alternate between the matrices (e.g. x>=2 ∧ y<=z against x<=y ∧ z<=1),
  // so the exact answer needs the closure.
  DBM both(*this);
  return both.intersect(other);
}

void DBM::up() {
  if (is_empty()) return;
  for (std::uint32_t i = 1; i < dimension_; ++i) entry(i, 0) = kInf;
}

void DBM::down() {
  if (is_empty()) return;
  // New lower bound of x_j: min over i >= 1 of m[i][j] (and <= 0), gathered row by row.
  const std::uint32_t n = dimension_;
  Raw* lower = raw_;  // row 0
  lower[0] = kLeZero;
  for (std::uint32_t j = 1; j < n; ++j) lower[j] = kLeZero;
  for (std::uint32_t i = 1; i < n; ++i) {
    const Raw* ri = raw_ + std::size_t{i} * n;
    for (std::uint32_t j = 1; j < n; ++j) lower[j] = ri[j] < lower[j] ? ri[j] : lower[j];
  }
}

void DBM::reset(std::uint32_t clock, std::int32_t value) {
  if (clock == 0 || clock >= dimension_) throw std::invalid_argument("DBM::reset: no such clock");
  if (value < 0) throw std::invalid_argument("DBM::reset: negative clock value");
  if (is_empty()) return;
  const Raw up_to = Bound::weak(value).raw();
  const Raw down_to = Bound::weak(-value).raw();
  for (std::uint32_t j = 0; j < dimension_; ++j) {
    if (j == clock) continue;
    entry(clock, j) = raw::add(up_to, entry(0, j));
    entry(j, clock) = raw::add(entry(j, 0), down_to);
  }
}

void DBM::free(std::uint32_t clock) {
  if (clock == 0 || clock >= dimension_) throw std::invalid_argument("DBM::free: no such clock");
  if (is_empty()) return;
  for (std::uint32_t j = 0; j < dimension_; ++j) {
    if (j == clock) continue;
    entry(clock, j) = kInf;
    entry(j, clock) = entry(j, 0);
  }
}

void DBM::convex_hull_with(const DBM& other) {
  if (other.is_empty()) return;
  if (is_empty()) {
    *this = other;
    return;
  }
  const std::size_t size = std::size_t{dimension_} * dimension_;
  for (std::size_t k = 0; k < size; ++k) raw_[k] = std::max(raw_[k], other.raw_[k]);
}

namespace {
// Entry-wise a <= b, in blocks of 8 so that each block is compared without branches and the scan
// still stops at the first block with a violation.
bool entrywise_le(const Raw* a, const Raw* b, std::size_t size) {
  std::size_t k = 0;
  for (; k + 8 <= size; k += 8) {
    int violated = 0;
    for (std::size_t t = 0; t < 8; ++t) violated |= a[k + t] > b[k + t];
    if (violated) return false;
  }
  for (; k < size; ++k) {
    if (a[k] > b[k]) return false;
  }
  return true;
}
}  // namespace

bool DBM::is_subset_of(const DBM& other) const {
  if (is_empty()) return true;
  if (other.is_empty()) return false;
  return entrywise_le(raw_, other.raw_, std::size_t{dimension_} * dimension_);
}

ZoneRelation DBM::relation(const DBM& other) const {
  const bool a_empty = is_empty();
  const bool b_empty = other.is_empty();
  if (a_empty || b_empty) {
    if (a_empty && b_empty) return ZoneRelation::equal;
    return a_empty ? ZoneRelation::subset : ZoneRelation::superset;
  }
  // One pass over both matrices, stopping as soon as neither inclusion can hold.
  const std::size_t size = std::size_t{dimension_} * dimension_;
  bool sub = true, sup = true;
  for (std::size_t k = 0; k < size; ++k) {
    sub = sub && raw_[k] <= other.raw_[k];
    sup = sup && raw_[k] >= other.raw_[k];
    if (!sub && !sup) return ZoneRelation::different;
  }
  if (sub && sup) return ZoneRelation::equal;
  if (sub) return ZoneRelation::subset;
  if (sup) return ZoneRelation::superset;
  return ZoneRelation::different;
}

bool operator==(const DBM& a, const DBM& b) {
  if (a.dimension_ != b.dimension_) return false;
  const bool a_empty = a.is_empty();
  if (a_empty || b.is_empty()) return a_empty == b.is_empty();
  return std::memcmp(a.raw_, b.raw_, sizeof(Raw) * a.dimension_ * a.dimension_) == 0;
}

std::size_t DBM::hash() const {
  std::uint64_t h = 0x9E3779B97F4A7C15ull ^ dimension_;
  if (is_empty()) return static_cast<std::size_t>(h * 0xBF58476D1CE4E5B9ull);
  const std::size_t size = std::size_t{dimension_} * dimension_;
  for (std::size_t k = 0; k < size; ++k) {
    h ^= static_cast<std::uint32_t>(raw_[k]);
    h *= 0x100000001B3ull;
    h ^= h >> 29;
  }
  h ^= h >> 32;
  h *= 0xD6E8FEB86659FD93ull;
  h ^= h >> 32;
  return static_cast<std::size_t>(h);
}

namespace {
void check_bounds_size(std::span<const std::int32_t> bounds, std::uint32_t dimension, const char* what) {
  if (bounds.size() != dimension) {
    throw std::invalid_argument(std::string(what) + ": need one constant per clock (dimension " +
                                std::to_string(dimension) + ")");
  }
  for (std::size_t k = 1; k < bounds.size(); ++k) {
    if (bounds[k] == DBM::minus_infinity_bound) continue;
    if (bounds[k] < 0 || bounds[k] > Bound::max_constant) {
      throw std::invalid_argument(std::string(what) + ": clock constants must be in 0.." +
                                  std::to_string(Bound::max_constant) + " or minus_infinity_bound");
    }
  }
}
constexpr std::int32_t kMinusInfinity = DBM::minus_infinity_bound;
}  // namespace

void DBM::extrapolate_max_bounds(std::span<const std::int32_t> max_constants) {
  check_bounds_size(max_constants, dimension_, "DBM::extrapolate_max_bounds");
  if (is_empty()) return;
  const std::uint32_t n = dimension_;
  bool changed = false;
  for (std::uint32_t i = 0; i < n; ++i) {
    // M_i = −∞: every finite bound of row i is above it.
    const bool row_unbounded = i != 0 && max_constants[i] == kMinusInfinity;
    const Raw upper = raw::weak(i == 0 || row_unbounded ? 0 : max_constants[i]);
    for (std::uint32_t j = 0; j < n; ++j) {
      if (i == j) continue;
      Raw& r = entry(i, j);
      if (r == kInf) continue;
      if (j != 0 && max_constants[j] == kMinusInfinity) {
        // (<, -M_j) with M_j = −∞: nothing is left but x_j >= 0 on row 0.
        const Raw relaxed = i == 0 ? kLeZero : kInf;
        if (r != relaxed) {
          r = relaxed;
          changed = true;
        }
        continue;
      }
      const Raw lower = raw::strict(j == 0 ? 0 : -max_constants[j]);
      if (row_unbounded || r > upper) {
        r = kInf;
        changed = true;
      } else if (r < lower) {
        r = lower;
        changed = true;
      }
    }
  }
  if (changed) close();
}

void DBM::extrapolate_lu_bounds(std::span<const std::int32_t> lower, std::span<const std::int32_t> upper) {
  check_bounds_size(lower, dimension_, "DBM::extrapolate_lu_bounds (lower)");
  check_bounds_size(upper, dimension_, "DBM::extrapolate_lu_bounds (upper)");
  if (is_empty()) return;
  const std::uint32_t n = dimension_;
  // The rules read the original lower bounds (row 0), which the i = 0 rule rewrites.
  // above_u[k]: -c_0k > U_k (the lower bound of x_k exceeds U_k; always when U_k = −∞).
  Raw row0[max_dimension];
  bool above_u[max_dimension];
  std::copy(raw_, raw_ + n, row0);
  above_u[0] = false;
  for (std::uint32_t k = 1; k < n; ++k)
    above_u[k] = upper[k] == kMinusInfinity || row0[k] < raw::strict(-upper[k]);
  bool changed = false;
  for (std::uint32_t j = 1; j < n; ++j) {
    if (!above_u[j]) continue;
    // c_0j := (<, -U_j); for U_j = −∞ only x_j >= 0 remains.
    const Raw relaxed = upper[j] == kMinusInfinity ? kLeZero : raw::strict(-upper[j]);
    if (row0[j] < relaxed) {
      entry(0, j) = relaxed;
      changed = true;
    }
  }
  for (std::uint32_t i = 1; i < n; ++i) {
    // Row i goes entirely when L_i = −∞ or the lower bound of x_i exceeds L_i.
    const bool row_free = lower[i] == kMinusInfinity || row0[i] < raw::strict(-lower[i]);
    const Raw limit = row_free ? kInf : raw::weak(lower[i]);
    for (std::uint32_t j = 0; j < n; ++j) {
      if (i == j) continue;
      Raw& r = entry(i, j);
      if (r == kInf) continue;
      if (row_free || r > limit || above_u[j]) {
        r = kInf;
        changed = true;
      }
    }
  }
  if (changed) close();
}

bool DBM::contains(std::span<const std::int64_t> numerators, std::int64_t denominator) const {
  if (numerators.size() != dimension_ || denominator <= 0 || numerators[0] != 0) {
    throw std::invalid_argument(
        "DBM::contains: need dimension numerators with numerators[0] == 0 and a positive denominator");
  }
  if (is_empty()) return false;
  for (std::uint32_t i = 0; i < dimension_; ++i) {
    for (std::uint32_t j = 0; j < dimension_; ++j) {
      const Bound b = at(i, j);
      if (i == j || b.is_infinite()) continue;
      const std::int64_t difference = numerators[i] - numerators[j];
      const std::int64_t limit = std::int64_t{b.constant()} * denominator;
      if (b.is_strict() ? difference >= limit : difference > limit) return false;
    }
  }
  return true;
}

}  // namespace gotiga::zones
