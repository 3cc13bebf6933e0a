#pragma once
// Drawing .dot files as PNG with Graphviz's `dot`, when it is installed.
// `dot` is run directly (no shell, so no quoting of paths) and its image is
// captured and written atomically like any other output.

#include <optional>
#include <string>
#include <vector>

namespace gotiga::exporters {

// True if an executable `dot` is on PATH.
bool graphviz_installed();

// The PNG image of the graph in `dot_file` (`dot -Tpng dot_file`), or
// nullopt if dot cannot be run or fails.
std::optional<std::string> render_png(const std::string& dot_file);

// Writes `text` to `path` (a .dot file) atomically and, if `png`, its PNG
// image beside it (path with .png), when dot can draw it; appends the files
// written to `written`. Returns false if the image could not be drawn.
bool write_dot_file(const std::string& path, const std::string& text, bool png,
                    std::vector<std::string>& written);

}  // namespace gotiga::exporters
