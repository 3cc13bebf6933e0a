#include "gotiga/solver/semantics/discrete_store.hpp"

#include <algorithm>

namespace gotiga::solver {

DiscreteStore::DiscreteStore(std::size_t location_count, std::size_t variable_count)
    : location_count_(location_count),
      width_(location_count + variable_count),
      // Blocks of about a megabyte.
      rows_per_block_(std::max<std::size_t>(1, (std::size_t{1} << 18) / std::max<std::size_t>(1, width_))),
      table_(64, 0) {}

namespace {

constexpr std::uint64_t hash_start = 0x9e3779b97f4a7c15ULL;

std::uint64_t hash_more(std::uint64_t h, std::span<const std::int32_t> values) {
  for (const std::int32_t v : values) {
    h ^= static_cast<std::uint32_t>(v);
    h *= 0x100000001b3ULL;
    h ^= h >> 29;
  }
  return h;
}

}  // namespace

std::size_t DiscreteStore::hash_of(const std::int32_t* row) const {
  return static_cast<std::size_t>(hash_more(hash_start, {row, width_}));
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
  // Hashed and compared in place (the row is copied only when it is new):
  // the same hash as hash_of of the stored row.
  if ((count_ + 1) * 2 > table_.size()) grow();
  const std::size_t mask = table_.size() - 1;
  std::size_t slot = static_cast<std::size_t>(hash_more(hash_more(hash_start, locations), variables)) & mask;
  while (table_[slot] != 0) {
    const std::size_t id = table_[slot] - 1;
    const std::int32_t* stored = row(static_cast<DiscreteId>(id));
    if (std::equal(locations.begin(), locations.end(), stored) &&
        std::equal(variables.begin(), variables.end(), stored + location_count_)) {
      if (inserted) *inserted = false;
      return static_cast<DiscreteId>(id);
    }
    slot = (slot + 1) & mask;
  }
  if (count_ % rows_per_block_ == 0)
    blocks_.push_back(
        std::make_unique_for_overwrite<std::int32_t[]>(rows_per_block_ * std::max<std::size_t>(1, width_)));
  std::int32_t* target = blocks_.back().get() + (count_ % rows_per_block_) * width_;
  std::copy(variables.begin(), variables.end(), std::copy(locations.begin(), locations.end(), target));
  table_[slot] = static_cast<std::uint32_t>(count_ + 1);
  if (inserted) *inserted = true;
  return static_cast<DiscreteId>(count_++);
}

}  // namespace gotiga::solver
