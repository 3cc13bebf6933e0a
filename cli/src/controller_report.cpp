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
      game::verify_controller(graph, result, strategy, objective, options, request.independent_check);
  for (const auto& rebuild : verified.rebuilds) spdlog::debug("controller: {}", rebuild);
  if (!request.file.empty() && verified.writable()) {
    models::Diagnostics diagnostics;
    exporters::ExportOptions export_options;
    export_options.profile = request.profile;
    exporters::write_uppaal_xml(request.file, verified.loop.network, export_options, diagnostics);
    for (const auto& d : diagnostics.all()) spdlog::debug("{}", d.format());
  }
  return report::controller_report(verified, request.file);
}

}  // namespace gotiga::cli
