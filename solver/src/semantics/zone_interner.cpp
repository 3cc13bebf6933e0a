#include "semantics/zone_interner.hpp"

#include <algorithm>

namespace gotiga::solver {

using zones::DBM;
using zones::Federation;

namespace {

std::size_t matrix_bytes(const DBM& zone) {
  return sizeof(DBM) + sizeof(zones::Bound::Raw) * std::size_t{zone.dimension()} * zone.dimension();
}

std::size_t hash_of(const Federation& federation) {
  std::size_t h = 0x84222325u ^ federation.size();
  for (const DBM& zone : federation) h = (h ^ zone.hash()) * 0x100000001B3ull;
  return h;
}

bool same_members(const Federation& a, const Federation& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin());
}

}  // namespace

const DBM* ZoneInterner::intern(DBM zone) {
  const std::size_t h = zone.hash();
  const auto [first, last] = zone_index_.equal_range(h);
  for (auto it = first; it != last; ++it)
    if (*it->second == zone) return it->second;
  bytes_ += matrix_bytes(zone) + 4 * sizeof(void*);
  const DBM* stored = &zones_.emplace_back(std::move(zone));
  zone_index_.emplace(h, stored);
  return stored;
}

const Federation* ZoneInterner::intern(Federation federation) {
  const std::size_t h = hash_of(federation);
  const auto [first, last] = federation_index_.equal_range(h);
  for (auto it = first; it != last; ++it)
    if (same_members(*it->second, federation)) return it->second;
  bytes_ += sizeof(Federation) + 4 * sizeof(void*);
  for (const DBM& zone : federation) bytes_ += matrix_bytes(zone);
  const Federation* stored = &federations_.emplace_back(std::move(federation));
  federation_index_.emplace(h, stored);
  return stored;
}

}  // namespace gotiga::solver
