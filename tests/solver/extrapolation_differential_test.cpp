// Reachability answers with extrapolation (Extra_LU+ and Extra_M, per-location
// and global bounds) against exact zones, on small random networks (seeded):
// two processes with a local clock each and a shared clock, random guards,
// invariants, resets, synchronisations, and queries with clock constraints.
// Models whose exact zone graph is too large (unbounded clocks) are skipped.
// The same with diagonal constraints (x - z < 2) in guards and queries, and
// resets to non-zero values: the extrapolation that splits zones by the
// diagonal constraints.

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "solver_test_support.hpp"

using namespace gotiga;
using namespace gotiga::testing;

namespace {

const char* const comparisons[] = {"<", "<=", "==", ">=", ">"};

std::string random_clock_constraint(std::mt19937& rng, const std::vector<std::string>& clocks) {
  return clocks[rng() % clocks.size()] + comparisons[rng() % 5] + std::to_string(rng() % 5);
}

// "x - z <= 1", "z - x > -2", ... (two different clocks).
std::string random_diagonal_constraint(std::mt19937& rng, const std::vector<std::string>& clocks) {
  const std::size_t a = rng() % clocks.size();
  const std::size_t b = (a + 1 + rng() % (clocks.size() - 1)) % clocks.size();
  return clocks[a] + " - " + clocks[b] + " " + comparisons[rng() % 5] + " " +
         std::to_string(static_cast<int>(rng() % 6) - 2);
}

Tmpl random_process(std::mt19937& rng, const std::string& name, const std::string& local_clock,
                    bool diagonal = false) {
  const std::vector<std::string> clocks{local_clock, "z"};
  Tmpl t;
  t.name = name;
  t.declarations = "clock " + local_clock + ";";
  const int locations = 3 + static_cast<int>(rng() % 3);
  for (int l = 0; l < locations; ++l) {
    Loc loc{"L" + std::to_string(l), ""};
    if (rng() % 2 == 0) loc.invariant = clocks[rng() % 2] + "<=" + std::to_string(1 + rng() % 4);
    t.locations.push_back(loc);
  }
  const int edges = locations + static_cast<int>(rng() % locations);
  for (int e = 0; e < edges; ++e) {
    Edge edge;
    edge.source = "L" + std::to_string(rng() % locations);
    edge.target = "L" + std::to_string(rng() % locations);
    for (int g = static_cast<int>(rng() % 3); g > 0; --g)
      edge.guard += (edge.guard.empty() ? "" : " && ") + (diagonal && rng() % 2 == 0
                                                              ? random_diagonal_constraint(rng, clocks)
                                                              : random_clock_constraint(rng, clocks));
    const int reset = static_cast<int>(rng() % 4);
    const std::string value = diagonal && rng() % 4 == 0 ? "1" : "0";
    if (reset == 1) edge.assign = local_clock + " = " + value;
    if (reset == 2) edge.assign = "z = " + value;
    if (rng() % 4 == 0) edge.sync = name == "P" ? "c!" : "c?";
    t.edges.push_back(edge);
  }
  return t;
}

}  // namespace

TEST(ExtrapolationDifferential, AnswersAgreeWithExactZones) {
  std::mt19937 rng(13122026);
  int models = 0, compared = 0, satisfied = 0, skipped = 0;
  std::size_t exact_zones = 0, lu_local_zones = 0;
  for (int n = 0; n < 250; ++n) {
    const Tmpl p = random_process(rng, "P", "x");
    const Tmpl q = random_process(rng, "Q", "y");
    std::vector<std::string> queries;
    for (int k = 0; k < 4; ++k) {
      const std::string at = "P.L" + std::to_string(rng() % 3) + " && Q.L" + std::to_string(rng() % 3);
      const std::string c = random_clock_constraint(rng, {"P.x", "Q.y", "z"});
      queries.push_back(k % 2 == 0 ? "E<> " + at + " && " + c : "A[] " + at + " imply " + c);
    }
    const std::string xml = make_xml("chan c; clock z;", {p, q}, "system P, Q;");
    auto m = load_text(xml, queries);
    ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics) << xml;
    ++models;
    for (std::size_t k = 0; k < m->queries.size(); ++k) {
      solver::CheckOptions exact;
      exact.extrapolation = solver::Extrapolation::none;
      exact.max_states = 3000;
      exact.max_explored = 6000;  // growing exact zones replace each other in the store
      exact.want_trace = false;
      const auto reference = check(*m, k, exact);
      if (reference.verdict == solver::Verdict::limit_reached) {
        ++skipped;
        continue;
      }
      exact_zones += reference.statistics.stored;
      for (auto e : {solver::Extrapolation::lu_bounds, solver::Extrapolation::max_bounds}) {
        for (bool local : {true, false}) {
          solver::CheckOptions o;
          o.extrapolation = e;
          o.local_bounds = local;
          o.want_trace = false;
          o.max_states = 100000;  // extrapolated zone graphs are finite: never reached
          o.max_explored = 200000;
          const auto r = check(*m, k, o);
          ASSERT_EQ(verdict_letter(r), verdict_letter(reference))
              << "model " << n << ", query " << m->queries[k].formula << ", "
              << (e == solver::Extrapolation::lu_bounds ? "LU" : "M") << (local ? " local" : " global")
              << "\n"
              << xml;
          if (e == solver::Extrapolation::lu_bounds && local) {
            lu_local_zones += r.statistics.stored;
            // Cached transitions (as the controller's re-check uses them)
            // change nothing but the time: the same verdict, the same search.
            o.cache_transitions = true;
            const auto cached = check(*m, k, o);
            ASSERT_EQ(verdict_letter(cached), verdict_letter(r)) << m->queries[k].formula << "\n" << xml;
            ASSERT_EQ(cached.statistics.stored, r.statistics.stored) << m->queries[k].formula;
            ASSERT_EQ(cached.statistics.explored, r.statistics.explored) << m->queries[k].formula;
          }
        }
      }
      ++compared;
      satisfied += reference.verdict == solver::Verdict::satisfied;
    }
  }
  EXPECT_EQ(models, 250);
  // Enough comparisons, with both answers well represented, or the test says little.
  EXPECT_GT(compared, 500);
  EXPECT_GT(satisfied, compared / 5);
  EXPECT_LT(satisfied, compared * 4 / 5);
  // Extrapolation does something on these models.
  EXPECT_LT(lu_local_zones, exact_zones);
  RecordProperty("compared", compared);
  RecordProperty("skipped", skipped);
}

TEST(ExtrapolationDifferential, DiagonalConstraintsAgreeWithExactZones) {
  std::mt19937 rng(17122026);
  int compared = 0, satisfied = 0, skipped = 0, finite = 0;
  for (int n = 0; n < 250; ++n) {
    const Tmpl p = random_process(rng, "P", "x", true);
    const Tmpl q = random_process(rng, "Q", "y", true);
    std::vector<std::string> queries;
    for (int k = 0; k < 4; ++k) {
      const std::string at = "P.L" + std::to_string(rng() % 3) + " && Q.L" + std::to_string(rng() % 3);
      const std::string c = k < 2 ? random_diagonal_constraint(rng, {"P.x", "Q.y", "z"})
                                  : random_clock_constraint(rng, {"P.x", "Q.y", "z"});
      queries.push_back(k % 2 == 0 ? "E<> " + at + " && " + c : "A[] " + at + " imply " + c);
    }
    const std::string xml = make_xml("chan c; clock z;", {p, q}, "system P, Q;");
    auto m = load_text(xml, queries);
    ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics) << xml;
    for (std::size_t k = 0; k < m->queries.size(); ++k) {
      solver::CheckOptions exact;
      exact.extrapolation = solver::Extrapolation::none;
      exact.max_states = 3000;
      exact.max_explored = 6000;
      exact.want_trace = false;
      const auto reference = check(*m, k, exact);
      if (reference.verdict == solver::Verdict::limit_reached) {
        // Unbounded clocks: only the extrapolated zone graph is finite.
        ++skipped;
        solver::CheckOptions o;
        o.want_trace = false;
        o.max_states = 100000;
        o.max_explored = 200000;
        finite += check(*m, k, o).verdict != solver::Verdict::limit_reached;
        continue;
      }
      for (auto e : {solver::Extrapolation::lu_bounds, solver::Extrapolation::max_bounds}) {
        solver::CheckOptions o;
        o.extrapolation = e;
        o.want_trace = false;
        o.max_states = 100000;  // finite: never reached
        o.max_explored = 200000;
        const auto r = check(*m, k, o);
        ASSERT_EQ(verdict_letter(r), verdict_letter(reference))
            << "model " << n << ", query " << m->queries[k].formula << ", "
            << (e == solver::Extrapolation::lu_bounds ? "LU" : "M") << " requested\n"
            << xml;
      }
      ++compared;
      satisfied += reference.verdict == solver::Verdict::satisfied;
    }
  }
  EXPECT_GT(compared, 500);
  EXPECT_GT(satisfied, compared / 5);
  EXPECT_LT(satisfied, compared * 4 / 5);
  // The extrapolation is in effect: where exact zones do not terminate, it
  // does (models with diagonal constraints used to run without extrapolation).
  EXPECT_GT(skipped, 20);
  EXPECT_EQ(finite, skipped);
  RecordProperty("compared", compared);
  RecordProperty("skipped", skipped);
  std::printf(
      "diagonal models: %d queries compared, %d with unbounded exact zones (%d finite extrapolated)\n",
      compared, skipped, finite);
}
