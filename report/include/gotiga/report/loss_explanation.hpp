#pragma once
// Why a synthesis game is lost, as `gotiga synth` prints it: the confirmed
// counter-play (the constraint the environment breaks, where, and the timed
// word with its moves and fluent changes) and the program step that can
// never be taken; as text or as JSON members (synthesis/loss_explanation.hpp).

#include <string>

#include "gotiga/synthesis/loss_explanation.hpp"

namespace gotiga::report {

[[nodiscard]] std::string loss_text(const synthesis::LossExplanation& loss);
// `"counter_play": {...}` (or null) and, if found, `"never_finishes": {...}`,
// each on its own line after ",\n  ".
[[nodiscard]] std::string loss_json_members(const synthesis::LossExplanation& loss);

}  // namespace gotiga::report
