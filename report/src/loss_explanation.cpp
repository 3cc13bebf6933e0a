#include "gotiga/report/loss_explanation.hpp"

#include <sstream>

#include "gotiga/models/text.hpp"

namespace gotiga::report {

using synthesis::CounterPlayExplanation;
using synthesis::CounterPlayMove;

namespace {

std::string joined(const std::vector<std::string>& parts, const char* separator = ", ") {
  std::string s;
  for (const auto& p : parts) s += (s.empty() ? "" : separator) + p;
  return s;
}

std::string confirmed_by(const CounterPlayExplanation& e) {
  return e.program_checked ? "the MTL reference evaluator and the Golog interpreter"
                           : "the MTL reference evaluator";
}

std::string what_breaks(const CounterPlayExplanation& e) {
  if (e.violates == synthesis::program_final_name) return "the program never finishes (program_final)";
  if (e.violates == synthesis::goal_name) return "the goal is never reached";
  return "constraint " + e.violates + (e.where.empty() ? "" : " (" + e.where + ")") + " fails";
}

std::string json_strings(const std::vector<std::string>& items) {
  std::string s = "[";
  for (std::size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + models::json_quoted(items[i]);
  return s + "]";
}

}  // namespace

std::string move_text(const CounterPlayMove& m) {
  std::string s = std::string(m.by_controller ? "controller" : "environment") + ": " + m.process + " " +
                  m.from + " -> " + m.to;
  if (!m.action.empty()) s += " (" + m.action + ")";
  return s;
}

std::string move_json(const CounterPlayMove& m) {
  std::string s = std::string("{\"by\": ") + (m.by_controller ? "\"controller\"" : "\"environment\"") +
                  ", \"process\": " + models::json_quoted(m.process) +
                  ", \"from\": " + models::json_quoted(m.from) + ", \"to\": " + models::json_quoted(m.to);
  if (!m.action.empty()) s += ", \"action\": " + models::json_quoted(m.action);
  return s + "}";
}

std::string loss_text(const synthesis::LossExplanation& loss) {
  std::ostringstream out;
  if (const auto& never = loss.never_finishes)
    out << "never       the program can never finish: step " << never->step
        << (never->location.empty() ? "" : " at " + never->location) << " (Program " << never->source
        << " -> " << never->target << ") is never taken; no run of the program with the platform reaches "
        << "program_final (model checked)\n";
  if (!loss.counter_play) {
    out << "counter-play none printed: " << loss.unconfirmed << "\n";
    return out.str();
  }
  const CounterPlayExplanation& e = *loss.counter_play;
  out << "counter-play " << what_breaks(e) << " at position " << e.at
      << " (t=" << e.word[e.at].time.to_string() << "); one play of the environment's counter-strategy (seed "
      << e.seed << " of " << loss.plays << "), confirmed by " << confirmed_by(e) << ":\n";
  for (std::size_t k = 0; k < e.word.size(); ++k) {
    const auto& p = e.word[k];
    out << "  " << k << ". t=" << p.time.to_string();
    if (!p.action.empty()) out << " " << p.action;
    out << " {" << joined(p.true_atoms) << "}" << (k == e.at ? "   <- " + e.violates + " fails here" : "")
        << "\n";
    for (const auto& m : p.moves) out << "       " << move_text(m) << "\n";
    if (!p.fluent_changes.empty()) out << "       fluents: " << joined(p.fluent_changes) << "\n";
  }
  out << "  end: " << e.ending << "\n";
  return out.str();
}

std::string loss_json_members(const synthesis::LossExplanation& loss) {
  std::ostringstream j;
  j << "\"counter_play\": ";
  if (!loss.counter_play) {
    j << "null,\n  \"counter_play_note\": " << models::json_quoted(loss.unconfirmed);
  } else {
    const CounterPlayExplanation& e = *loss.counter_play;
    j << "{\"violates\": " << models::json_quoted(e.violates);
    if (!e.where.empty()) j << ", \"where\": " << models::json_quoted(e.where);
    j << ", \"position\": " << e.at << ", \"time\": " << models::json_quoted(e.word[e.at].time.to_string())
      << ", \"seed\": " << e.seed << ", \"plays\": " << loss.plays << ", \"confirmed_by\": "
      << (e.program_checked ? "[\"mtl_reference_evaluator\", \"golog_interpreter\"]"
                            : "[\"mtl_reference_evaluator\"]")
      << ", \"ending\": " << models::json_quoted(e.ending) << ",\n    \"word\": [";
    for (std::size_t k = 0; k < e.word.size(); ++k) {
      const auto& p = e.word[k];
      j << (k ? ",\n      " : "\n      ") << "{\"time\": " << models::json_quoted(p.time.to_string())
        << ", \"action\": " << models::json_quoted(p.action) << ", \"atoms\": " << json_strings(p.true_atoms)
        << ", \"moves\": [";
      for (std::size_t i = 0; i < p.moves.size(); ++i) j << (i ? ", " : "") << move_json(p.moves[i]);
      j << "], \"fluent_changes\": " << json_strings(p.fluent_changes) << "}";
    }
    j << "]}";
  }
  if (const auto& never = loss.never_finishes)
    j << ",\n  \"never_finishes\": {\"step\": " << models::json_quoted(never->step)
      << ", \"location\": " << models::json_quoted(never->location)
      << ", \"from\": " << models::json_quoted(never->source)
      << ", \"to\": " << models::json_quoted(never->target)
      << ", \"reason\": " << models::json_quoted(never->reason) << "}";
  return j.str();
}

}  // namespace gotiga::report
