// Reachability answers with extrapolation (Extra_LU+ and Extra_M, per-location
// and global bounds) against exact zones, on small random networks (seeded):
// two processes with a local clock each and a shared clock, random guards,
// invariants, resets, synchronisations, and queries with clock constraints.
// Models whose exact zone graph is too large (unbounded clocks) are skipped.

#include <gtest/gtest.h>

#include <random>

#include "solver_test_support.hpp"

using namespace gotiga;
using namespace gotiga::testing;

namespace {

std::string random_clock_constraint(std::mt19937& rng, const std::vector<std::string>& clocks) {
  static const char* ops[] = {"<", "<=", "==", ">=", ">"};
  return clocks[rng() % clocks.size()] + ops[rng() % 5] + std::to_string(rng() % 5);
}

Tmpl random_process(std::mt19937& rng, const std::string& name, const std::string& local_clock) {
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
      edge.guard += (edge.guard.empty() ? "" : " && ") + random_clock_constraint(rng, clocks);
    const int reset = static_cast<int>(rng() % 4);
    if (reset == 1) edge.assign = local_clock + " = 0";
    if (reset == 2) edge.assign = "z = 0";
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
          if (e == solver::Extrapolation::lu_bounds && local) lu_local_zones += r.statistics.stored;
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
