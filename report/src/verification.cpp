#include "gotiga/report/verification.hpp"

#include <sstream>

#include "gotiga/models/text.hpp"

namespace gotiga::report {

namespace lang = models::language;

const char* verdict_status(solver::Verdict verdict) {
  switch (verdict) {
    case solver::Verdict::satisfied:
      return "satisfied";
    case solver::Verdict::not_satisfied:
      return "not_satisfied";
    case solver::Verdict::limit_reached:
      return "limit";
  }
  return "limit";
}

std::string outcome_text(const QueryOutcome& o, bool with_trace) {
  std::ostringstream out;
  out << "Query " << o.query->index + 1 << ": " << models::one_line(o.query->formula) << "\n";
  if (o.status == "satisfied") {
    out << "Property is satisfied.\n";
  } else if (o.status == "not_satisfied") {
    out << "Property is NOT satisfied.\n";
  } else if (o.status == "limit") {
    out << "Property is UNDECIDED: " << o.message << "\n";
  } else {
    out << "Property is not checked: " << o.message << "\n";
  }
  if (o.status == "satisfied" || o.status == "not_satisfied" || o.status == "limit") {
    const auto& s = o.result.statistics;
    std::ostringstream line;
    line.setf(std::ios::fixed);
    line.precision(3);
    line << "  states explored: " << s.explored << ", zones stored: " << s.stored
         << ", discrete states: " << s.discrete_states << ", time: " << s.seconds << " s (CPU "
         << o.cpu_seconds << " s), memory: " << s.memory_bytes / 1024 << " KiB\n";
    out << line.str();
  }
  if (!with_trace || !o.result.trace) return out.str();
  const auto& t = *o.result.trace;
  out << "  Diagnostic trace (" << t.kind << "), symbolic:\n";
  for (std::size_t k = 0; k < t.symbolic.size(); ++k) {
    const auto& s = t.symbolic[k];
    if (!s.transition.empty()) out << "    --> " << s.transition << "\n";
    if (t.loop_start == static_cast<std::int64_t>(k)) out << "    [loop starts here]\n";
    out << "    State " << k << ": " << s.state << "\n      zone: " << s.zone << "\n";
  }
  if (t.loop_start >= 0)
    out << "    [the last state is included in state " << t.loop_start << ": the loop repeats]\n";
  if (!t.ending.empty()) out << "    path ends: " << t.ending << "\n";
  if (!t.concrete.empty()) {
    out << "  Concrete run:\n    start:";
    for (const auto& [name, value] : t.initial_clocks) out << " " << name << "=" << value;
    out << "\n";
    for (const auto& c : t.concrete) {
      out << "    delay " << c.delay;
      if (!c.transition.empty()) out << ", then " << c.transition;
      out << "\n      ->";
      if (c.transition.empty()) out << " (end)";
      out << " " << c.state;
      for (const auto& [name, value] : c.clocks) out << " " << name << "=" << value;
      out << "\n";
    }
  } else if (!t.concrete_note.empty()) {
    out << "  Concrete run: " << t.concrete_note << "\n";
  }
  return out.str();
}

std::string outcome_json(const QueryOutcome& o) {
  std::ostringstream out;
  const auto& s = o.result.statistics;
  out << "    {\"index\": " << o.query->index + 1
      << ", \"formula\": " << models::json_quoted(o.query->formula)
      << ", \"kind\": " << models::json_quoted(lang::query_kind_name(o.query->kind))
      << ", \"status\": " << models::json_quoted(o.status);
  if (!o.message.empty()) out << ", \"message\": " << models::json_quoted(o.message);
  out << ", \"statistics\": {\"explored\": " << s.explored << ", \"stored\": " << s.stored
      << ", \"discrete_states\": " << s.discrete_states << ", \"seconds\": " << s.seconds
      << ", \"cpu_seconds\": " << o.cpu_seconds << ", \"memory_bytes\": " << s.memory_bytes << "}";
  if (o.result.trace) {
    const auto& t = *o.result.trace;
    out << ",\n     \"trace\": {\"kind\": " << models::json_quoted(t.kind)
        << ", \"loop_start\": " << t.loop_start << ", \"ending\": " << models::json_quoted(t.ending)
        << ", \"symbolic\": [";
    for (std::size_t k = 0; k < t.symbolic.size(); ++k)
      out << (k ? ", " : "") << "{\"transition\": " << models::json_quoted(t.symbolic[k].transition)
          << ", \"state\": " << models::json_quoted(t.symbolic[k].state)
          << ", \"zone\": " << models::json_quoted(t.symbolic[k].zone) << "}";
    out << "], \"concrete\": [";
    for (std::size_t k = 0; k < t.concrete.size(); ++k) {
      const auto& c = t.concrete[k];
      out << (k ? ", " : "") << "{\"delay\": " << models::json_quoted(c.delay)
          << ", \"transition\": " << models::json_quoted(c.transition)
          << ", \"state\": " << models::json_quoted(c.state) << ", \"clocks\": {";
      for (std::size_t j = 0; j < c.clocks.size(); ++j)
        out << (j ? ", " : "") << models::json_quoted(c.clocks[j].first) << ": "
            << models::json_quoted(c.clocks[j].second);
      out << "}}";
    }
    out << "], \"concrete_note\": " << models::json_quoted(t.concrete_note) << "}";
  }
  out << "}";
  return out.str();
}

std::string queries_json(const std::string& file, const std::vector<std::string>& queries, int exit_code) {
  std::ostringstream out;
  out << "{\n  \"file\": " << models::json_quoted(file) << ",\n  \"queries\": [\n";
  for (std::size_t k = 0; k < queries.size(); ++k)
    out << queries[k] << (k + 1 < queries.size() ? ",\n" : "\n");
  out << "  ],\n  \"exit_code\": " << exit_code << "\n}\n";
  return out.str();
}

}  // namespace gotiga::report
