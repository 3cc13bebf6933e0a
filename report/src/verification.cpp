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

namespace {

// The trace's parts in words, for the text and the JSON alike.
class TraceWords {
 public:
  TraceWords(const lang::CheckedSystem& system, const solver::Trace& trace)
      : system_(system), trace_(trace) {}

  std::string transition(const std::vector<solver::EdgeInstance>& edges) const {
    std::string s;
    for (std::size_t k = 0; k < edges.size(); ++k)
      s += (k ? ", " : "") + system_.describe_edge(edges[k].process, edges[k].edge, edges[k].bindings);
    return s;
  }
  std::string transition(const solver::SymbolicTraceStep& step) const {
    return step.from_previous_p_states ? "(the p-states of the previous state, then)"
                                       : transition(step.transition);
  }
  std::string state(const solver::TraceState& state) const {
    return system_.describe_discrete(state.locations, state.variables);
  }
  std::string zone(const solver::SymbolicTraceStep& step) const {
    return zones::to_constraint_string(step.zone, trace_.clock_names);
  }
  // (name, value) of clocks 1, 2, ...
  std::vector<std::pair<std::string, std::string>> clocks(const std::vector<solver::Rational>& values) const {
    std::vector<std::pair<std::string, std::string>> out;
    for (std::size_t k = 0; k < values.size(); ++k)
      out.emplace_back(trace_.clock_names[k + 1], number(values[k]));
    return out;
  }
  static std::string number(const solver::Rational& r) {
    return r.denominator == 1 ? std::to_string(r.numerator)
                              : std::to_string(r.numerator) + "/" + std::to_string(r.denominator);
  }
  std::string concrete_note() const {
    switch (trace_.concrete_run) {
      case solver::ConcreteRun::given:
        break;
      case solver::ConcreteRun::reachability_only:
        return "concrete runs are given for E<> and A[] traces only";
      case solver::ConcreteRun::no_run:
        return "no concrete run found along the symbolic path";
      case solver::ConcreteRun::no_delay:
        return "no concrete delay found (denominator limit or diagonal constraints)";
    }
    return "";
  }

 private:
  const lang::CheckedSystem& system_;
  const solver::Trace& trace_;
};

}  // namespace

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
  const TraceWords words(*o.system, t);
  out << "  Diagnostic trace (" << solver::trace_kind_name(t.kind) << "), symbolic:\n";
  for (std::size_t k = 0; k < t.symbolic.size(); ++k) {
    const auto& s = t.symbolic[k];
    const std::string transition = words.transition(s);
    if (!transition.empty()) out << "    --> " << transition << "\n";
    if (t.loop_start == static_cast<std::int64_t>(k)) out << "    [loop starts here]\n";
    out << "    State " << k << ": " << words.state(s.state) << "\n      zone: " << words.zone(s) << "\n";
  }
  if (t.loop_start >= 0)
    out << "    [the last state is included in state " << t.loop_start << ": the loop repeats]\n";
  if (t.ending != solver::PathEnding::none)
    out << "    path ends: " << solver::path_ending_text(t.ending) << "\n";
  if (!t.concrete.empty()) {
    out << "  Concrete run:\n    start:";
    for (const auto& [name, value] : words.clocks(t.initial_clocks)) out << " " << name << "=" << value;
    out << "\n";
    for (const auto& c : t.concrete) {
      const std::string transition = words.transition(c.transition);
      out << "    delay " << TraceWords::number(c.delay);
      if (!transition.empty()) out << ", then " << transition;
      out << "\n      ->";
      if (transition.empty()) out << " (end)";
      out << " " << words.state(c.state);
      for (const auto& [name, value] : words.clocks(c.clocks)) out << " " << name << "=" << value;
      out << "\n";
    }
  } else if (!words.concrete_note().empty()) {
    out << "  Concrete run: " << words.concrete_note() << "\n";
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
    const TraceWords words(*o.system, t);
    out << ",\n     \"trace\": {\"kind\": " << models::json_quoted(solver::trace_kind_name(t.kind))
        << ", \"loop_start\": " << t.loop_start
        << ", \"ending\": " << models::json_quoted(solver::path_ending_text(t.ending)) << ", \"symbolic\": [";
    for (std::size_t k = 0; k < t.symbolic.size(); ++k)
      out << (k ? ", " : "") << "{\"transition\": " << models::json_quoted(words.transition(t.symbolic[k]))
          << ", \"state\": " << models::json_quoted(words.state(t.symbolic[k].state))
          << ", \"zone\": " << models::json_quoted(words.zone(t.symbolic[k])) << "}";
    out << "], \"concrete\": [";
    for (std::size_t k = 0; k < t.concrete.size(); ++k) {
      const auto& c = t.concrete[k];
      out << (k ? ", " : "") << "{\"delay\": " << models::json_quoted(TraceWords::number(c.delay))
          << ", \"transition\": " << models::json_quoted(words.transition(c.transition))
          << ", \"state\": " << models::json_quoted(words.state(c.state)) << ", \"clocks\": {";
      const auto clocks = words.clocks(c.clocks);
      for (std::size_t j = 0; j < clocks.size(); ++j)
        out << (j ? ", " : "") << models::json_quoted(clocks[j].first) << ": "
            << models::json_quoted(clocks[j].second);
      out << "}}";
    }
    out << "], \"concrete_note\": " << models::json_quoted(words.concrete_note()) << "}";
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
