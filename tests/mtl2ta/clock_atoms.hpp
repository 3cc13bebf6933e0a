#pragma once
// Clock atoms for the differential tests: a plant clock `gc`, reset at
// random positions, and `gd`, never reset (the time since position 0). Each
// atom comes with its meaning, so the test can mark the positions where it
// holds for the reference evaluator and hand the clock values to the
// observer.

#include <functional>
#include <string>
#include <vector>

#include "gotiga/mtl2ta/evaluator.hpp"
#include "support/observer_runner.hpp"

namespace gotiga::mtl2ta::testing {

struct ClockAtom {
  std::string key;  // as written in a formula, "{gc > 1}"
  std::function<bool(const Time& gc, const Time& gd)> holds;
};

inline const std::vector<ClockAtom>& clock_atoms() {
  static const std::vector<ClockAtom> atoms = {
      {"{gc > 1}", [](const Time& gc, const Time&) { return gc > Time(1); }},
      {"{gc <= 1}", [](const Time& gc, const Time&) { return gc <= Time(1); }},
      {"{gc == 1}", [](const Time& gc, const Time&) { return gc == Time(1); }},
      {"{gc != 0}", [](const Time& gc, const Time&) { return gc != Time(0); }},
      {"{2 < gd}", [](const Time&, const Time& gd) { return gd > Time(2); }},
      {"{gc >= 1 && gc < 2}", [](const Time& gc, const Time&) { return gc >= Time(1) && gc < Time(2); }},
      {"{!(gc < 1) || gd > 3}", [](const Time& gc, const Time& gd) { return gc >= Time(1) || gd > Time(3); }},
      {"{gd - gc >= 1}", [](const Time& gc, const Time& gd) { return gd - gc >= Time(1); }},
  };
  return atoms;
}

inline std::vector<std::string> clock_atom_keys() {
  std::vector<std::string> keys;
  for (const auto& a : clock_atoms()) keys.push_back(a.key);
  return keys;
}

// The plant clocks at each position of `word`: gc is reset by the steps
// into the positions marked in `resets` (position 0: both clocks are 0).
inline std::vector<PlantClocks> plant_clocks(const TimedWord& word, const std::vector<bool>& resets) {
  std::vector<PlantClocks> out;
  Time last_reset(0);
  for (std::size_t i = 0; i < word.size(); ++i) {
    if (i > 0 && resets[i]) last_reset = word[i].time;
    out.push_back({{"gc", word[i].time - last_reset}, {"gd", word[i].time}});
  }
  return out;
}

// Marks the clock atoms that hold at each position.
inline void add_clock_atoms(TimedWord& word, const std::vector<PlantClocks>& clocks) {
  for (std::size_t i = 0; i < word.size(); ++i)
    for (const auto& a : clock_atoms())
      if (a.holds(clocks[i].at("gc"), clocks[i].at("gd"))) word[i].true_atoms.insert(a.key);
}

}  // namespace gotiga::mtl2ta::testing
