#pragma once
// One shared copy of each distinct invariant zone and transition guard of a
// zone graph. Thousands of discrete states carry the same few guards and
// invariants (often the universal zone); storing one n² matrix per state and
// transition dominated the checker's memory on models such as CSMA/CD.
// Addresses stay valid for the interner's lifetime.

#include <cstddef>
#include <deque>
#include <unordered_map>

#include "gotiga/solver/zones/dbm.hpp"
#include "gotiga/solver/zones/federation.hpp"

namespace gotiga::solver {

class ZoneInterner {
 public:
  const zones::DBM* intern(zones::DBM zone);
  // Federations are shared when they have the same members in the same order.
  const zones::Federation* intern(zones::Federation federation);

  // Bytes held by the distinct copies and the lookup tables.
  std::size_t memory_bytes() const { return bytes_; }

 private:
  std::deque<zones::DBM> zones_;
  std::deque<zones::Federation> federations_;
  std::unordered_multimap<std::size_t, const zones::DBM*> zone_index_;
  std::unordered_multimap<std::size_t, const zones::Federation*> federation_index_;
  std::size_t bytes_ = 0;
};

}  // namespace gotiga::solver
