#include "gotiga/report/model_summary.hpp"

#include <sstream>

#include "gotiga/importers/uppaal_xml.hpp"
#include "gotiga/models/text.hpp"
#include "gotiga/solver/semantics/zone_graph.hpp"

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

ModelSummary check_model(const std::string& model, const std::string& queries,
                         models::Diagnostics& diagnostics) {
  models::Network network = importers::read_model(model, queries, diagnostics);
  ModelSummary summary = structural_summary(model, network);
  // Meaning (declarations, labels, queries) only once the structure is sound.
  if (!diagnostics.has_errors()) {
    models::language::CheckedSystem system = models::language::check_network(network, diagnostics);
    if (!diagnostics.has_errors()) {
      (void)models::language::check_queries(system, network.queries, diagnostics);
      // A well-formed model the analyses refuse by size: say so (verify, solve and synth stop with it).
      if (auto limit = solver::clock_limit_exceeded(system))
        diagnostics.warning(limit->where, limit->message + "; verify, solve and synth refuse this model");
      summary.system = system.summary();
      summary.system.queries = summary.queries;
      summary.checked = true;
    }
  }
  summary.ok = !diagnostics.has_errors();
  for (const auto& d : diagnostics.all()) summary.warnings += d.severity == models::Severity::warning ? 1 : 0;
  return summary;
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
