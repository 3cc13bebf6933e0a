#pragma once
// A verified controller (solver/game/verified_controller.hpp) as `solve` and
// `synth` print it: one status word, a paragraph for people, the "recheck"
// JSON object.

#include <string>

#include "gotiga/solver/game/verified_controller.hpp"

namespace gotiga::report {

struct ControllerReport {
  std::string status;  // "passed", "failed", "limit", "refused", "none" (game lost)
  std::string text;    // for people: "Re-verification: passed (...)"; a refusal's reason
  std::string json;    // the "recheck" JSON object ("" if none)
};

// `file`: where the controller was asked to be written ("" for nowhere); it
// is written exactly when verified.writable(), and a passed controller that
// is not writable is refused.
ControllerReport controller_report(const solver::game::VerifiedController& verified, const std::string& file);

}  // namespace gotiga::report
