#include "gotiga/report/model_summary.hpp"

#include <sstream>

#include "gotiga/models/text.hpp"

namespace gotiga::report {

ModelSummary structural_summary(const std::string& file, const models::Network& network) {
  ModelSummary s;
  s.file = file;
  s.templates = network.templates.size();
  for (const auto& t : network.templates) {
    s.locations += t.locations.size();
    s.edges += t.edges.size();
    for (const auto& e : t.edges) s.uncontrollable += e.controllable ? 0 : 1;
  }
  for (const auto& q : network.queries)
    if (q.formula.text.find_first_not_of(" \t\r\n") != std::string::npos) ++s.queries;
  return s;
}

std::string model_summary_text(const ModelSummary& s) {
  std::ostringstream out;
  out << s.file << ": ok\n"
      << "  templates:   " << s.templates << "\n"
      << "  processes:   " << s.system.processes << "\n"
      << "  clocks:      " << s.system.clocks << "\n"
      << "  variables:   " << s.system.variables << " (state vector slots)\n"
      << "  channels:    " << s.system.channels << "\n"
      << "  locations:   " << s.locations << " in templates, " << s.system.locations << " in processes\n"
      << "  edges:       " << s.edges << " in templates (" << s.uncontrollable << " uncontrollable), "
      << s.system.edges << " in processes\n"
      << "  queries:     " << s.queries << "\n"
      << "  unanalysed:  " << s.system.unanalysed << " construct(s)\n"
      << "  warnings:    " << s.warnings << "\n";
  return out.str();
}

std::string model_summary_json(const ModelSummary& s, const std::string& diagnostics_json) {
  std::ostringstream out;
  out << "{\n  \"file\": " << models::json_quoted(s.file) << ",\n  \"ok\": " << (s.ok ? "true" : "false")
      << ",\n";
  out << "  \"templates\": " << s.templates << ",\n";
  if (s.checked)
    out << "  \"processes\": " << s.system.processes << ",\n  \"clocks\": " << s.system.clocks
        << ",\n  \"variables\": " << s.system.variables << ",\n  \"channels\": " << s.system.channels
        << ",\n  \"process_locations\": " << s.system.locations
        << ",\n  \"process_edges\": " << s.system.edges << ",\n  \"unanalysed\": " << s.system.unanalysed
        << ",\n";
  out << "  \"locations\": " << s.locations << ",\n  \"edges\": " << s.edges
      << ",\n  \"uncontrollable_edges\": " << s.uncontrollable << ",\n  \"queries\": " << s.queries
      << ",\n  \"warnings\": " << s.warnings << ",\n";
  out << "  \"diagnostics\": " << diagnostics_json << "\n}\n";
  return out.str();
}

}  // namespace gotiga::report
