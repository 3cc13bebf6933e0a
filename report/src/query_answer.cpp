#include "gotiga/report/query_answer.hpp"

#include <sstream>

#include "gotiga/models/text.hpp"

namespace gotiga::report {

std::string answer_verdict_text(const QueryAnswer& a) {
  std::ostringstream out;
  out << "Query " << a.query->index + 1 << ": " << models::one_line(a.query->formula) << "\n";
  if (a.status == "satisfied")
    out << "Property is satisfied.\n";
  else if (a.status == "not_satisfied")
    out << "Property is NOT satisfied.\n";
  else if (a.status == "limit")
    out << "Property is UNDECIDED: " << a.message << " (" << a.states << " symbolic states stored)\n";
  else if (a.query->kind == models::language::QueryKind::unsupported)
    out << "Query kind not supported: " << a.message << "\n";
  else
    out << "Property is not checked: " << a.message << "\n";
  out << a.detail_text;
  return out.str();
}

std::string answer_controller_text(const QueryAnswer& a) {
  if (a.controller_message.empty() || a.controller_status == "refused") return "";
  return a.controller_message + "\n";
}

std::string answer_json(const QueryAnswer& a) {
  std::ostringstream out;
  out << "    {\"index\": " << a.query->index + 1
      << ", \"formula\": " << models::json_quoted(a.query->formula)
      << ", \"kind\": " << models::json_quoted(models::language::query_kind_name(a.query->kind))
      << ", \"status\": " << models::json_quoted(a.status) << ", \"states\": " << a.states
      << ", \"seconds\": " << a.seconds << ", \"cpu_seconds\": " << a.cpu_seconds;
  if (!a.message.empty()) out << ", \"message\": " << models::json_quoted(a.message);
  if (!a.detail_json.empty()) out << ", " << a.detail_json;
  if (!a.strategy_json.empty()) out << ",\n     \"strategy\": " << a.strategy_json;
  if (!a.controller_json.empty())
    out << ",\n     \"recheck\": " << a.controller_json;
  else if (!a.controller_status.empty())
    out << ",\n     \"recheck\": {\"status\": " << models::json_quoted(a.controller_status)
        << ", \"reason\": " << models::json_quoted(a.controller_message) << "}";
  out << "}";
  return out.str();
}

}  // namespace gotiga::report
