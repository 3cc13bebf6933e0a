#pragma once
// Hash-consed discrete parts of symbolic states: a location vector followed by
// the variable valuation, stored once and named by a dense id. Rows live in
// fixed-size blocks that are never moved: a store of hundreds of thousands of
// wide rows (a closed loop with observers) grows without copying itself.
// `meta` variables are kept in the identity (sound; the state space may be
// larger than UPPAAL's for models that use them).

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace gotiga::solver {

using DiscreteId = std::uint32_t;

class DiscreteStore {
 public:
  DiscreteStore(std::size_t location_count, std::size_t variable_count);

  // The id of `locations ++ variables`, inserting it if new. `inserted` tells which.
  DiscreteId intern(std::span<const std::int32_t> locations, std::span<const std::int32_t> variables,
                    bool* inserted = nullptr);

  std::span<const std::int32_t> locations(DiscreteId id) const { return {row(id), location_count_}; }
  std::span<const std::int32_t> variables(DiscreteId id) const {
    return {row(id) + location_count_, width_ - location_count_};
  }
  std::size_t size() const { return count_; }
  std::size_t location_count() const { return location_count_; }
  std::size_t variable_count() const { return width_ - location_count_; }
  std::size_t memory_bytes() const {
    return blocks_.size() * rows_per_block_ * width_ * 4 + table_.capacity() * 4;
  }

 private:
  const std::int32_t* row(DiscreteId id) const {
    return blocks_[id / rows_per_block_].get() + std::size_t{id % rows_per_block_} * width_;
  }
  std::size_t hash_of(const std::int32_t* row) const;
  void grow();

  std::size_t location_count_;
  std::size_t width_;
  std::size_t count_ = 0;
  std::size_t rows_per_block_;
  std::vector<std::unique_ptr<std::int32_t[]>> blocks_;
  std::vector<std::uint32_t> table_;  // open addressing: id + 1, 0 = free
};

}  // namespace gotiga::solver
