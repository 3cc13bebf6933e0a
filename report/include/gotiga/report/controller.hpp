#pragma once
// A verified controller (solver/game/verified_controller.hpp) as `solve` and
// `synth` print it: one status word, a paragraph for people, the "recheck"
// JSON object.

#include <string>
#include <vector>

#include "gotiga/exporters/uppaal_xml.hpp"
#include "gotiga/solver/game/verified_controller.hpp"

namespace gotiga::report {

struct ControllerReport {
  std::string status;  // "passed", "failed", "limit", "refused", "none" (game lost)
  std::string text;    // for people: "Re-verification: passed (...)"; a refusal's reason
  std::string json;    // the "recheck" JSON object ("" if none)
  // Worth logging at debug level: the controller's rebuilds, the export's diagnostics.
  std::vector<std::string> log;
};

// `file`: where the controller was asked to be written ("" for nowhere); it
// is written exactly when verified.writable(), and a passed controller that
// is not writable is refused.
ControllerReport controller_report(const solver::game::VerifiedController& verified, const std::string& file);

// The verified controller's closed loop written to `file` as UPPAAL XML in
// `profile` (if `file` is given and verified.writable()), and reported as
// controller_report does.
ControllerReport write_controller(const solver::game::VerifiedController& verified, const std::string& file,
                                  exporters::Profile profile);

}  // namespace gotiga::report
