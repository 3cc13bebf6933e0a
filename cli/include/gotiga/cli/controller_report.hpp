#pragma once
// `--controller FILE` / `--recheck` for the commands that solve games (solve,
// synth; synth's is verified by synthesis::run): the controller of a won game built and re-verified
// (solver/game/verified_controller.hpp), written on success, and reported.

#include <string>

#include "gotiga/exporters/uppaal_xml.hpp"
#include "gotiga/report/controller.hpp"

namespace gotiga::cli {

struct ControllerRequest {
  bool recheck = false;
  std::string file;  // write the closed loop here (after a passed recheck)
  exporters::Profile profile = exporters::Profile::uppaal5;
};

report::ControllerReport report_controller(solver::ZoneGraph& graph, const solver::game::GameResult& result,
                                           const solver::game::Strategy& strategy,
                                           const solver::game::Objective& objective,
                                           const ControllerRequest& request, std::size_t max_states);

// The reporting half of report_controller: a verified controller written to
// `file` (if given and the re-verification passed) and reported.
report::ControllerReport write_controller(const solver::game::VerifiedController& verified,
                                          const std::string& file, exporters::Profile profile);

}  // namespace gotiga::cli
