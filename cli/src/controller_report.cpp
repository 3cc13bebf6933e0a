#include "gotiga/cli/controller_report.hpp"

#include <spdlog/spdlog.h>

namespace gotiga::cli {

namespace game = solver::game;

report::ControllerReport report_controller(solver::ZoneGraph& graph, const game::GameResult& result,
                                           const game::Strategy& strategy, const game::Objective& objective,
                                           const ControllerRequest& request, std::size_t max_states) {
  game::RecheckOptions options;
  options.max_states = max_states;
  const game::VerifiedController verified =
      game::verify_controller(graph, result, strategy, objective, options);
  return write_controller(verified, request.file, request.profile);
}

report::ControllerReport write_controller(const game::VerifiedController& verified, const std::string& file,
                                          exporters::Profile profile) {
  for (const auto& rebuild : verified.rebuilds) spdlog::debug("controller: {}", rebuild);
  if (!file.empty() && verified.writable()) {
    models::Diagnostics diagnostics;
    exporters::ExportOptions export_options;
    export_options.profile = profile;
    exporters::write_uppaal_xml(file, verified.loop.network, export_options, diagnostics);
    for (const auto& d : diagnostics.all()) spdlog::debug("{}", d.format());
  }
  return report::controller_report(verified, file);
}

}  // namespace gotiga::cli
