// How the zone graph stores what it computes, without changing the graph:
// - without its transition cache (ZoneGraphOptions::cache_transitions = false,
//   used by E<> / A[]) it walks exactly the same graph: same transitions in the
//   same order, same successor zones, same urgency (also with urgent channels,
//   where urgency is learnt from a state's transitions);
// - equal invariants and guards are one shared copy;
// - the checker releases covered zones when no trace is wanted.

#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <unordered_map>

#include "gotiga/solver/semantics/zone_graph.hpp"
#include "solver_test_support.hpp"

using namespace gotiga;
using namespace gotiga::testing;
using solver::DiscreteId;
using solver::ZoneGraph;
using zones::DBM;

namespace {

struct Walk {
  std::vector<std::string> lines;  // one per successor, in exploration order
  std::size_t states = 0;
};

// BFS over (discrete, zone) without inclusion, up to `limit` expansions. Discrete ids are
// compared through their descriptions, which do not depend on the numbering.
Walk walk(const lang::CheckedSystem& system, bool cache, std::size_t limit) {
  solver::ZoneGraphOptions options;
  options.cache_transitions = cache;
  ZoneGraph graph(system, options);
  Walk w;
  std::deque<solver::SymbolicState> waiting{graph.initial()};
  std::unordered_map<std::string, bool> seen;
  std::vector<solver::Successor> successors;
  while (!waiting.empty() && w.states < limit) {
    const solver::SymbolicState s = std::move(waiting.front());
    waiting.pop_front();
    ++w.states;
    graph.successors(s.discrete, s.zone, successors);
    const auto& transitions = graph.transitions(s.discrete);
    EXPECT_EQ(&transitions, &graph.transitions(s.discrete)) << "same state asked twice";
    for (const auto& next : successors) {
      EXPECT_EQ(next.target, transitions[next.transition].target);
      std::string line = graph.describe_discrete(s.discrete) + " --" +
                         graph.describe_transition(transitions[next.transition]) + "--> " +
                         graph.describe_discrete(next.target) + " | " + graph.describe_zone(next.zone) +
                         (graph.delay_allowed(next.target) ? " delay" : " no-delay");
      w.lines.push_back(line);
      if (!seen.emplace(graph.describe_discrete(next.target) + graph.describe_zone(next.zone), true).second)
        continue;
      waiting.push_back({next.target, next.zone});
    }
  }
  return w;
}

void expect_same_walk(const std::string& file, std::size_t limit) {
  auto m = load_file(corpus_path(file));
  ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
  const Walk cached = walk(m->system, true, limit);
  const Walk uncached = walk(m->system, false, limit);
  EXPECT_GT(cached.states, 10u) << file;
  ASSERT_EQ(cached.lines.size(), uncached.lines.size()) << file;
  for (std::size_t k = 0; k < cached.lines.size(); ++k) ASSERT_EQ(cached.lines[k], uncached.lines[k]) << file;
}

}  // namespace

TEST(ZoneGraphStorage, UncachedGraphIsTheSameGraph) {
  expect_same_walk("ta/fischer.xml", 400);
  expect_same_walk("ta/bridge.xml", 400);
}

TEST(ZoneGraphStorage, UncachedGraphLearnsUrgencyLikeTheCachedOne) {
  // Both use urgent channels: delay_allowed of a target depends on its enabled urgent syncs.
  expect_same_walk("ta/train-gate.xml", 400);
  expect_same_walk("tiga/boxescontrol-cav07.xml", 400);
}

TEST(ZoneGraphStorage, EqualInvariantsAndGuardsAreOneCopy) {
  auto m = load_file(corpus_path("ta/fischer.xml"));
  ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
  ZoneGraph graph(m->system);
  // Walk a little; collect invariants and guards by value and by address.
  std::vector<DiscreteId> states{graph.initial_discrete()};
  std::vector<const DBM*> invariants;
  std::vector<const zones::Federation*> guards;
  for (std::size_t k = 0; k < states.size() && k < 200; ++k) {
    invariants.push_back(&graph.invariant(states[k]));
    for (const auto& t : graph.transitions(states[k])) {
      guards.push_back(t.guard);
      if (std::find(states.begin(), states.end(), t.target) == states.end()) states.push_back(t.target);
    }
  }
  ASSERT_GT(states.size(), 50u);
  std::size_t shared = 0;
  for (std::size_t a = 0; a < invariants.size(); ++a)
    for (std::size_t b = a + 1; b < invariants.size(); ++b) {
      if (*invariants[a] == *invariants[b]) {
        EXPECT_EQ(invariants[a], invariants[b]);
        ++shared;
      } else {
        EXPECT_NE(invariants[a], invariants[b]);
      }
    }
  EXPECT_GT(shared, 0u);
  for (std::size_t a = 0; a < guards.size(); ++a)
    for (std::size_t b = a + 1; b < guards.size(); ++b) {
      const bool same_members = guards[a]->size() == guards[b]->size() &&
                                std::equal(guards[a]->begin(), guards[a]->end(), guards[b]->begin());
      EXPECT_EQ(same_members, guards[a] == guards[b]);
    }
}

TEST(ZoneGraphStorage, ReleasingCoveredZonesWithoutATraceKeepsTheSearch) {
  // Without a trace, covered zones are released; the search must be the same one.
  for (const char* file : {"ta/train-gate.xml", "ta/fischer.xml", "ta/bridge.xml"}) {
    auto m = load_file(corpus_path(file));
    ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
    for (std::size_t k = 0; k < m->queries.size(); ++k) {
      const auto kind = m->queries[k].kind;
      if (kind != lang::QueryKind::E_reach && kind != lang::QueryKind::A_safety) continue;
      if (m->queries[k].uses_deadlock || m->queries[k].p.has_deadlock) continue;  // slow under Extra_M
      solver::CheckOptions with_trace, without_trace;
      with_trace.want_trace = true;
      without_trace.want_trace = false;
      const auto a = check(*m, k, with_trace);
      const auto b = check(*m, k, without_trace);
      EXPECT_EQ(verdict_letter(a), verdict_letter(b)) << file << " " << k;
      EXPECT_EQ(a.statistics.explored, b.statistics.explored) << file << " " << k;
      EXPECT_EQ(a.statistics.stored, b.statistics.stored) << file << " " << k;
    }
  }
}
