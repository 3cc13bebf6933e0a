// The symbolic on-the-fly algorithm (Cassez, David, Fleury, Larsen, Lime,
// CONCUR'05; with the corrections of the games book): explore forward,
// re-evaluate a node whenever one of its successors' sets grows, stop as soon
// as the initial state is decided.

#include <deque>

#include "game/arena.hpp"
#include "gotiga/models/stopwatch.hpp"

namespace gotiga::solver::game {

namespace {

class WorkQueue {
 public:
  void push(std::uint32_t n) {
    if (n >= queued_.size()) queued_.resize(n + 1, false);
    if (queued_[n]) return;
    queued_[n] = true;
    items_.push_back(n);
  }
  std::uint32_t pop_front() {
    const std::uint32_t n = items_.front();
    items_.pop_front();
    queued_[n] = false;
    return n;
  }
  std::uint32_t pop_back() {
    const std::uint32_t n = items_.back();
    items_.pop_back();
    queued_[n] = false;
    return n;
  }
  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }

 private:
  std::deque<std::uint32_t> items_;
  std::vector<bool> queued_;
};

}  // namespace

GameResult solve_on_the_fly(ZoneGraph& graph, const Objective& objective, const SolverOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Arena arena(graph, objective, options, true);
  WorkQueue forward, backward;
  forward.push(0);
  bool decided = false;
  std::size_t steps = 0;

  auto reevaluate = [&](std::uint32_t n) {
    if (arena.update(n, arena.evaluate(n)))
      for (std::uint32_t parent : arena.node(n).parents) backward.push(parent);
  };
  auto explore = [&](std::uint32_t n) {
    reevaluate(n);
    GameNode& node = arena.node(n);
    // A node whose whole zone is decided needs no successors.
    if (arena.attractor(node).set_equals(zones::Federation(node.zone))) return;
    for (std::uint32_t m : arena.expand(n)) forward.push(m);
    // Now that its successors are known (even none: time alone may reach the goal).
    backward.push(n);
  };

  while (!decided) {
    if (options.progress && (++steps & 1023u) == 0)
      options.progress(
          {arena.nodes().size(), forward.size(), arena.nodes().size(), models::seconds_since(start)});
    if (!backward.empty() && (options.backward_first || forward.empty())) {
      reevaluate(backward.pop_back());
    } else if (!forward.empty()) {
      explore(options.forward_order == SearchOrder::breadth_first ? forward.pop_front() : forward.pop_back());
    } else {
      break;
    }
    decided = arena.initial_in_attractor();
  }

  GameResult result;
  result.decided_early = decided && (!forward.empty() || !backward.empty());
  arena.finish(result);
  return result;
}

}  // namespace gotiga::solver::game
