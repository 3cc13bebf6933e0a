#include "gotiga/report/diagnostics.hpp"

#include <sstream>

#include "gotiga/models/text.hpp"

namespace gotiga::report {

std::string diagnostics_json(const std::vector<models::Diagnostic>& diagnostics, bool with_notes) {
  std::ostringstream out;
  out << "[";
  bool first = true;
  for (const auto& d : diagnostics) {
    if (d.severity == models::Severity::note && !with_notes) continue;
    out << (first ? "\n" : ",\n") << "    {\"severity\": \"" << models::severity_name(d.severity)
        << "\", \"file\": " << models::json_quoted(d.where.file) << ", \"line\": " << d.where.line
        << ", \"column\": " << d.where.column << ", \"element\": " << models::json_quoted(d.where.element)
        << ", \"message\": " << models::json_quoted(d.message) << "}";
    first = false;
  }
  out << (first ? "]" : "\n  ]");
  return out.str();
}

models::Diagnostic model_error_diagnostic(const solver::ModelError& error) {
  return {models::Severity::error, error.where(), error.what()};
}

std::string model_error_text(const solver::ModelError& error) {
  const std::string where = error.where().to_string();
  return where.empty() ? error.what() : where + ": " + error.what();
}

std::string failure_json(const std::string& command, const std::string& diagnostics_json, int exit_code) {
  return "{\n  \"command\": " + models::json_quoted(command) +
         ",\n  \"ok\": false,\n  \"diagnostics\": " + diagnostics_json +
         ",\n  \"exit_code\": " + std::to_string(exit_code) + "\n}\n";
}

}  // namespace gotiga::report
