#include <filesystem>

#include "gotiga/exporters/graphviz.hpp"
#include "gotiga/report/synthesis_strategy.hpp"

namespace gotiga::report {

void write_synthesis_dot_files(const std::string& dir, solver::ZoneGraph& graph, const synthesis::Game& game,
                               const solver::game::Strategy& strategy, std::vector<std::string>& written,
                               models::Diagnostics& diagnostics) {
  const std::filesystem::path directory = dir;
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec)
    throw models::InputError(models::SourceLocation{dir, 0, 0, {}},
                             "cannot create the directory for the Graphviz files: " + ec.message());
  const bool png = exporters::graphviz_installed();
  if (!png) diagnostics.note({}, "Graphviz (dot) is not installed: writing .dot files only");
  for (const auto& [name, text] : synthesis_dot_files(graph, game, strategy)) {
    const std::string path = (directory / name).string();
    if (!exporters::write_dot_file(path, text, png, written))
      diagnostics.warning({}, "dot could not draw " + path);
  }
}

}  // namespace gotiga::report
