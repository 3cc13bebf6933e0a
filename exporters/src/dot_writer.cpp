// models::Network → Graphviz dot. One cluster per template; a location shows
// its name and invariant (committed/urgent marked), the initial location has a
// double border, edges show select/guard/sync/update, and uncontrollable edges
// are dashed as the UPPAAL editor draws them.

#include <string>

#include "gotiga/exporters/dot.hpp"
#include "gotiga/models/text.hpp"

namespace gotiga::exporters {

namespace {

std::string one_line(const std::string& s) {
  std::string out;
  bool space = false;
  for (char c : s) {
    if (c == '\n' || c == '\r' || c == '\t' || c == ' ') {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += c;
  }
  return out;
}

}  // namespace

std::string to_dot(const models::Network& network, const DotOptions& options) {
  std::string out =
      "digraph network {\n  rankdir=TB;\n  node [shape=circle, fontsize=10];\n  edge [fontsize=9];\n";
  int cluster = 0;
  for (const auto& t : network.templates) {
    const std::string tname = one_line(t.name.text);
    if (!options.only_template.empty() && tname != options.only_template) continue;
    const std::string prefix = tname + ".";
    out.append("  subgraph cluster_").append(std::to_string(cluster++)).append(" {\n    label=");
    out.append(models::dot_quoted(tname)).append(";\n");
    for (const auto& l : t.locations) {
      std::string label = l.name ? one_line(l.name->text) : std::string();
      if (l.committed) label += label.empty() ? "C" : " (C)";
      if (l.urgent) label += label.empty() ? "U" : " (U)";
      if (!l.invariant.empty()) label.append("\n").append(one_line(l.invariant.text));
      std::string attrs = std::string("label=").append(models::dot_quoted(label));
      if (l.id == t.initial) attrs += ", peripheries=2";
      if (l.committed) attrs += ", style=filled, fillcolor=lightgrey";
      if (l.urgent) attrs += ", style=filled, fillcolor=lightyellow";
      out += "    " + models::dot_quoted(prefix + l.id) + " [" + attrs + "];\n";
    }
    for (const auto& b : t.branchpoints)
      out += "    " + models::dot_quoted(prefix + b.id) + " [shape=point, width=0.1];\n";
    for (const auto& e : t.edges) {
      std::string label;
      auto add = [&](const models::Text& text) {
        if (text.empty()) return;
        if (!label.empty()) label += "\n";
        label += one_line(text.text);
      };
      add(e.select);
      add(e.guard);
      add(e.synchronisation);
      add(e.assignment);
      add(e.probability);
      std::string attrs = std::string("label=").append(models::dot_quoted(label));
      if (!e.controllable) attrs += ", style=dashed";
      out += "    " + models::dot_quoted(prefix + e.source) + " -> " + models::dot_quoted(prefix + e.target) +
             " [" + attrs + "];\n";
    }
    out += "  }\n";
  }
  out += "}\n";
  return out;
}

}  // namespace gotiga::exporters
