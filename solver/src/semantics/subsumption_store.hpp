#pragma once
// The passed list of a zone-graph exploration: per discrete state, the live
// zones, kept as an antichain under inclusion (no live zone includes
// another). Shared by the checker's reachability search, the game arena and
// the controller re-check.
//
// The store indexes zones the caller owns: each zone has an id in the
// caller's node table. The live ids of a state form a singly linked list in
// insertion order, with its head here (4 bytes a state) and the links in the
// caller's nodes (where they usually fit in padding): a vector per state, a
// tail per state or a link table here cost measurably more memory on models
// with many discrete states. An insert scans the whole list anyway (unless
// covered), so it appends at the node the scan ended on.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "gotiga/solver/semantics/zone_graph.hpp"
#include "gotiga/solver/zones/dbm.hpp"

namespace gotiga::solver {

// Nodes: the caller's node table, with
//   const zones::DBM& zone(std::uint32_t id) const;
//   std::uint32_t& next(std::uint32_t id);  // the link; `none` in a new node
template <class Nodes>
class SubsumptionStore {
 public:
  static constexpr std::uint32_t none = UINT32_MAX;

  // remove_covered: a zone inserted makes the live zones it includes non-live
  // (reported by covered()). Without it they stay live and the lists are not
  // antichains (the game's backward fixed point keeps every node matchable).
  SubsumptionStore(Nodes nodes, bool remove_covered) : nodes_(nodes), remove_covered_(remove_covered) {}

  // The first live zone of `discrete` (in insertion order) that includes
  // `zone`: its id, and nothing changes. Otherwise `id` (the caller's id for
  // `zone`, never inserted before; its node need not exist yet, the store
  // writes only the links of live nodes) becomes live and `none` is returned;
  // covered() then lists the live zones `zone` includes, made non-live when
  // the store removes covered zones.
  std::uint32_t insert(DiscreteId discrete, const zones::DBM& zone, std::uint32_t id) {
    covered_.clear();
    if (discrete >= heads_.size()) heads_.resize(discrete + 1, none);
    std::uint32_t& head = heads_[discrete];
    const bool first_zone = head == none;  // (a larger zone may empty the list below)
    std::uint32_t previous = none;
    for (std::uint32_t at = head; at != none;) {
      const zones::ZoneRelation r = zone.relation(nodes_.zone(at));
      if (r == zones::ZoneRelation::subset || r == zones::ZoneRelation::equal) return at;
      const std::uint32_t following = nodes_.next(at);
      if (r == zones::ZoneRelation::superset) {
        covered_.push_back(at);
        if (remove_covered_) {
          (previous == none ? head : nodes_.next(previous)) = following;
          nodes_.next(at) = none;
          --live_;
          at = following;
          continue;
        }
      }
      previous = at;
      at = following;
    }
    discrete_states_ += first_zone ? 1 : 0;
    (previous == none ? head : nodes_.next(previous)) = id;
    ++live_;
    return none;
  }

  // The ids the last insert found included in the new zone.
  const std::vector<std::uint32_t>& covered() const { return covered_; }

  // Calls f(id) for each live zone of `discrete`, in insertion order.
  template <class F>
  void for_each_live(DiscreteId discrete, F&& f) {
    if (discrete >= heads_.size()) return;
    for (std::uint32_t at = heads_[discrete]; at != none; at = nodes_.next(at)) f(at);
  }

  std::size_t live() const { return live_; }
  // Discrete states with a live zone (a state keeps one once it has one:
  // a zone is removed only by a larger one).
  std::size_t discrete_states() const { return discrete_states_; }
  // Bytes of the index itself (the nodes belong to the caller).
  std::size_t memory_bytes() const {
    return (heads_.capacity() + covered_.capacity()) * sizeof(std::uint32_t);
  }

 private:
  Nodes nodes_;
  bool remove_covered_;
  std::vector<std::uint32_t> heads_;  // per discrete state: the first live id
  std::vector<std::uint32_t> covered_;
  std::size_t live_ = 0;
  std::size_t discrete_states_ = 0;
};

}  // namespace gotiga::solver
