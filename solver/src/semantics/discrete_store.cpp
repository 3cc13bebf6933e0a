#include "gotiga/solver/semantics/discrete_store.hpp"

#include <algorithm>
#include <cstring>

namespace gotiga::solver {

DiscreteStore::DiscreteStore(std::size_t location_count, std::size_t variable_count)
    : location_count_(location_count),
      width_(location_count + variable_count),
      // Blocks of about a megabyte.
      rows_per_block_(std::max<std::size_t>(1, (std::size_t{1} << 18) / std::max<std::size_t>(1, width_))),
      table_(64, 0) {
  scratch_.resize(width_);
}

std::size_t DiscreteStore::hash_of(const std::int32_t* row) const {
  std::uint64_t h = 0x9e3779b97f4a7c15ULL;
  for (std::size_t k = 0; k < width_; ++k) {
    h ^= static_cast<std::uint32_t>(row[k]);
    h *= 0x100000001b3ULL;
    h ^= h >> 29;
  }
  return static_cast<std::size_t>(h);
}

void DiscreteStore::grow() {
  std::vector<std::uint32_t> table(table_.size() * 2, 0);
  const std::size_t mask = table.size() - 1;
  for (std::size_t id = 0; id < count_; ++id) {
    std::size_t slot = hash_of(row(static_cast<DiscreteId>(id))) & mask;
    while (table[slot] != 0) slot = (slot + 1) & mask;
    table[slot] = static_cast<std::uint32_t>(id + 1);
  }
  table_ = std::move(table);
}

DiscreteId DiscreteStore::intern(std::span<const std::int32_t> locations,
                                 std::span<const std::int32_t> variables, bool* inserted) {
  std::copy(locations.begin(), locations.end(), scratch_.begin());
  std::copy(variables.begin(), variables.end(),
            scratch_.begin() + static_cast<std::ptrdiff_t>(location_count_));
  if ((count_ + 1) * 2 > table_.size()) grow();
  const std::size_t mask = table_.size() - 1;
  std::size_t slot = hash_of(scratch_.data()) & mask;
  while (table_[slot] != 0) {
    const std::size_t id = table_[slot] - 1;
    if (width_ == 0 || std::memcmp(row(static_cast<DiscreteId>(id)), scratch_.data(), width_ * 4) == 0) {
      if (inserted) *inserted = false;
      return static_cast<DiscreteId>(id);
    }
    slot = (slot + 1) & mask;
  }
  if (count_ % rows_per_block_ == 0)
    blocks_.push_back(
        std::make_unique_for_overwrite<std::int32_t[]>(rows_per_block_ * std::max<std::size_t>(1, width_)));
  std::copy(scratch_.begin(), scratch_.end(), blocks_.back().get() + (count_ % rows_per_block_) * width_);
  table_[slot] = static_cast<std::uint32_t>(count_ + 1);
  if (inserted) *inserted = true;
  return static_cast<DiscreteId>(count_++);
}

}  // namespace gotiga::solver
