#include "gotiga/report/controller.hpp"

namespace gotiga::report {

ControllerReport write_controller(const solver::game::VerifiedController& verified, const std::string& file,
                                  exporters::Profile profile) {
  std::vector<std::string> log;
  for (const auto& rebuild : verified.rebuilds) log.push_back("controller: " + rebuild);
  if (!file.empty() && verified.writable()) {
    models::Diagnostics diagnostics;
    exporters::ExportOptions export_options;
    export_options.profile = profile;
    exporters::write_uppaal_xml(file, verified.loop.network, export_options, diagnostics);
    for (const auto& d : diagnostics.all()) log.push_back(d.format());
  }
  ControllerReport report = controller_report(verified, file);
  report.log = std::move(log);
  return report;
}

}  // namespace gotiga::report
