#pragma once
// Why a synthesis game is lost, as `gotiga synth` prints it: the confirmed
// counter-play (the constraint the environment breaks, where, and the timed
// word with its moves and fluent changes) and the program step that can
// never be taken; as text or as JSON members (synthesis/loss_explanation.hpp).

#include <string>

#include "gotiga/synthesis/loss_explanation.hpp"

namespace gotiga::report {

// One plant move: "environment: Arm Idle -> Moving (e_goto(m1,m2))", and as a JSON object.
[[nodiscard]] std::string move_text(const synthesis::CounterPlayMove& move);
[[nodiscard]] std::string move_json(const synthesis::CounterPlayMove& move);

[[nodiscard]] std::string loss_text(const synthesis::LossExplanation& loss);
// `"counter_play": {...}` (or null) and, if found, `"never_finishes": {...}`,
// each on its own line after ",\n  ".
[[nodiscard]] std::string loss_json_members(const synthesis::LossExplanation& loss);

}  // namespace gotiga::report
