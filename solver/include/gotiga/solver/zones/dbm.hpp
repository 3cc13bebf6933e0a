#pragma once
// Difference bound matrices (zones). A DBM of dimension n describes a convex set of valuations of
// the clocks x_1 … x_{n-1}; index 0 is the reference clock x_0 ≡ 0, so entry (i, j) bounds
// x_i - x_j, entry (i, 0) is an upper bound of x_i and entry (0, j) a lower bound (-x_j ≺ c).
// Dimension 1 (only the reference clock) is the zero-clock zone: either one point or empty.
//
// Invariant: every DBM is canonical (closed: each entry is the tightest bound implied by the
// others) or empty. Every mutating operation restores the invariant before returning, so callers
// can compare, hash and test inclusion entry-wise. All valuations are non-negative.
//
// Storage: one row-major block of n² raw bounds from a per-thread size-class pool (no malloc in
// the hot path once warm); moves steal the block. The block is memcmp-able.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "gotiga/solver/zones/bound.hpp"

namespace gotiga::zones {

// x_i - x_j ≺ c.
struct ClockConstraint {
  std::uint32_t i;
  std::uint32_t j;
  Bound bound;
  friend bool operator==(const ClockConstraint&, const ClockConstraint&) = default;
};

// Result of comparing two zones as sets.
enum class ZoneRelation { equal, subset, superset, different };

class DBM {
 public:
  static constexpr std::uint32_t max_dimension = 256;  // see Bound::max_constant

  // Throws std::invalid_argument unless 1 <= dimension <= max_dimension.
  static DBM universal(std::uint32_t dimension);  // all clocks >= 0 (UDBM's dbm_init)
  static DBM zero(std::uint32_t dimension);       // all clocks == 0
  static DBM empty(std::uint32_t dimension);
  // A DBM from an arbitrary row-major n×n matrix of bounds (closed here; may turn out empty).
  static DBM from_bounds(std::uint32_t dimension, std::span<const Bound> matrix);
  // The conjunction of constraints over non-negative clocks.
  static DBM from_constraints(std::uint32_t dimension, std::span<const ClockConstraint> constraints);

  DBM(const DBM& other);
  DBM(DBM&& other) noexcept : raw_(other.raw_), dimension_(other.dimension_) {
    other.raw_ = nullptr;
    other.dimension_ = 0;
  }
  DBM& operator=(const DBM& other);
  DBM& operator=(DBM&& other) noexcept;
  ~DBM();

  std::uint32_t dimension() const { return dimension_; }
  bool is_empty() const { return raw_[0] < Bound::le_zero_raw; }
  Bound at(std::uint32_t i, std::uint32_t j) const { return Bound::from_raw(raw_[i * dimension_ + j]); }
  // Row-major n² bounds (memcmp-able); meaningful only when non-empty.
  std::span<const Bound::Raw> raw_matrix() const { return {raw_, std::size_t{dimension_} * dimension_}; }

  // A moved-from DBM may only be assigned to or destroyed.

  // Re-initialise in place (keeps the storage).
  void set_universal();
  void set_zero();
  void set_empty();

  // Intersect with x_i - x_j ≺ c; O(n²) re-closure. Returns false iff the result is empty.
  // Precondition: i != j, both < dimension.
  bool constrain(std::uint32_t i, std::uint32_t j, Bound bound);
  bool constrain(const ClockConstraint& c) { return constrain(c.i, c.j, c.bound); }
  // Returns false iff the result is empty. Dimensions must match.
  bool intersect(const DBM& other);
  bool intersects(const DBM& other) const;
  // Would constraining with x_i - x_j ≺ c leave a non-empty zone? (no modification)
  bool satisfies_some(std::uint32_t i, std::uint32_t j, Bound bound) const;

  // Delay: { v + d | v ∈ Z, d >= 0 }.
  void up();
  // Past: { v - d | v ∈ Z, d >= 0, v - d >= 0 }.
  void down();
  // x_clock := value (value >= 0): { v[x:=value] | v ∈ Z }.
  void reset(std::uint32_t clock, std::int32_t value);
  // Inverse reset / projection: { v[x:=r] | v ∈ Z, r >= 0 }.
  void free(std::uint32_t clock);
  // Convex hull of the union (entry-wise max; stays canonical). Dimensions must match.
  void convex_hull_with(const DBM& other);

  // Exact set inclusion (entry-wise with early exit; empty ⊆ everything).
  bool is_subset_of(const DBM& other) const;
  ZoneRelation relation(const DBM& other) const;
  friend bool operator==(const DBM& a, const DBM& b);
  std::size_t hash() const;

  // The bound −∞ in the constant vectors of the extrapolations below: the clock is not compared
  // (that way) at all, so its value (resp. its lower/upper bounds) can be forgotten. With M = −∞,
  // or L = U = −∞, the clock is freed (only x >= 0 is kept). Any other entry must be >= 0.
  static constexpr std::int32_t minus_infinity_bound = INT32_MIN;

  // Extra_M (k-normalisation) with max_constants[k] the largest constant clock k is compared with
  // (index 0 is ignored; every entry must be >= 0 or minus_infinity_bound). Over-approximates;
  // valuations whose clocks are all <= their maximal constant keep their membership. Throws
  // std::invalid_argument on bad size.
  void extrapolate_max_bounds(std::span<const std::int32_t> max_constants);
  // Extra_LU^+ (Behrmann, Bouyer, Larsen, Pelánek 2006) with lower/upper bound constants per clock
  // (index 0 ignored; entries >= 0 or minus_infinity_bound). Coarser than Extra_M for L = U = M;
  // only for diagonal-free models, and never for winning sets.
  void extrapolate_lu_bounds(std::span<const std::int32_t> lower, std::span<const std::int32_t> upper);

  // Exact membership of the rational valuation x_k = numerators[k] / denominator (numerators[0]
  // is the reference clock and must be 0; denominator > 0; |numerators| and denominator below
  // 2^31). For tests and diagnostics.
  bool contains(std::span<const std::int64_t> numerators, std::int64_t denominator) const;

  // A smallest set of constraints whose conjunction (with x >= 0) is this zone: the minimal graph
  // of Larsen et al. (zero-cycle classes become cycles, redundant edges between classes dropped).
  // Empty zone: one unsatisfiable constraint; universal zone: none.
  std::vector<ClockConstraint> minimal_constraints() const;

 private:
  DBM(std::uint32_t dimension, Bound::Raw* storage) : raw_(storage), dimension_(dimension) {}
  static DBM allocate(std::uint32_t dimension);
  Bound::Raw& entry(std::uint32_t i, std::uint32_t j) { return raw_[i * dimension_ + j]; }
  Bound::Raw entry(std::uint32_t i, std::uint32_t j) const { return raw_[i * dimension_ + j]; }
  // Floyd–Warshall; marks empty on a negative cycle. Returns !empty.
  bool close();
  // Re-close after tightening entry (i, j) of a canonical matrix: O(n²).
  void close_after_tightening(std::uint32_t i, std::uint32_t j);

  Bound::Raw* raw_;
  std::uint32_t dimension_;
};

struct DBMHash {
  std::size_t operator()(const DBM& z) const { return z.hash(); }
};

// Readable conjunction of the zone's minimal constraints, e.g. "1 < x && x - y <= 2", with
// "x == 1" / "x - y == 2" where both bounds meet; "true" for the universal zone, "false" for the
// empty one. clock_names[k] names clock k (index 0, the reference clock, is not used); the syntax
// is valid as an UPPAAL guard. Throws std::invalid_argument if fewer than dimension names.
std::string to_constraint_string(const DBM& zone, std::span<const std::string> clock_names);

}  // namespace gotiga::zones
