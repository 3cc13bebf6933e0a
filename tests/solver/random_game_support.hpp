#pragma once
// Small random timed games (one template, one or two clocks, random guards,
// invariants, resets, urgency and controllability) with five control:
// queries each. Guards with equalities at the same constants on controllable
// and uncontrollable edges make ties frequent. Shared by the differential and
// the controller tests.

#include <random>

#include "game_support.hpp"

namespace gotiga::testing {

inline std::string random_guard(std::mt19937& rng, int clocks) {
  static const char* ops[] = {"<", "<=", "==", ">=", ">"};
  std::string guard;
  const int n = static_cast<int>(rng() % 3);
  for (int k = 0; k < n; ++k) {
    if (!guard.empty()) guard += " && ";
    guard += (rng() % 2 == 0 || clocks == 1) ? "x" : "y";
    guard += ops[rng() % 5];
    guard += std::to_string(rng() % 4);
  }
  return guard;
}

inline std::unique_ptr<LoadedModel> random_game(std::mt19937& rng, std::string& xml) {
  const int clocks = 1 + static_cast<int>(rng() % 2);
  Tmpl t;
  t.name = "P";
  t.declarations = clocks == 1 ? "clock x;" : "clock x, y;";
  const int locations = 3 + static_cast<int>(rng() % 3);
  for (int l = 0; l < locations; ++l) {
    Loc loc{"L" + std::to_string(l), ""};
    if (rng() % 3 == 0)
      loc.invariant =
          std::string(rng() % 2 == 0 || clocks == 1 ? "x" : "y") + "<=" + std::to_string(1 + rng() % 3);
    if (rng() % 12 == 0 && loc.invariant.empty()) loc.urgent = true;
    t.locations.push_back(loc);
  }
  const int edges = locations + static_cast<int>(rng() % (2 * locations));
  for (int e = 0; e < edges; ++e) {
    Edge edge;
    edge.source = "L" + std::to_string(rng() % locations);
    edge.target = "L" + std::to_string(rng() % locations);
    edge.guard = random_guard(rng, clocks);
    if (rng() % 3 == 0) edge.assign = (rng() % 2 == 0 || clocks == 1) ? "x=0" : "y=0";
    edge.controllable = rng() % 2 == 0;
    t.edges.push_back(edge);
  }
  const std::string goal = "P.L" + std::to_string(locations - 1);
  const std::string bad = "P.L" + std::to_string(locations - 2);
  xml = make_xml("", {t}, "system P;");
  return load_text(
      xml, {"control: A<> " + goal, "control: A[] not " + bad, "control: A[ not " + bad + " U " + goal + " ]",
            "control: A[ not " + bad + " W " + goal + " ]", "control: A<> " + goal + " && P.x >= 1"});
}

}  // namespace gotiga::testing
