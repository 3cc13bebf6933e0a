#include "gotiga/report/controller.hpp"

#include <cstdio>
#include <sstream>

#include "gotiga/models/text.hpp"

namespace gotiga::report {

namespace game = solver::game;
using game::RecheckResult;
using Status = game::VerifiedController::Status;

namespace {

const char* status_name(Status status) {
  switch (status) {
    case Status::none:
      return "none";
    case Status::refused:
      return "refused";
    case Status::passed:
      return "passed";
    case Status::failed:
      return "failed";
    case Status::limit:
      return "limit";
  }
  return "failed";
}

const char* recheck_status_name(const RecheckResult& checked) {
  return checked.passed()                                         ? "passed"
         : checked.status == RecheckResult::Status::limit_reached ? "limit"
         : checked.status == RecheckResult::Status::refused       ? "refused"
                                                                  : "failed";
}

void checks_json(std::ostream& json, const RecheckResult& checked) {
  json << "[";
  for (std::size_t k = 0; k < checked.checks.size(); ++k) {
    const auto& c = checked.checks[k];
    json << (k ? ", " : "") << "{\"meaning\": " << models::json_quoted(c.query.meaning)
         << ", \"query\": " << models::json_quoted(c.query.formula)
         << ", \"verdict\": " << models::json_quoted(c.verdict) << ", \"states\": " << c.states
         << ", \"seconds\": " << c.seconds << "}";
  }
  json << "]";
}

}  // namespace

ControllerReport controller_report(const game::VerifiedController& verified, const std::string& file) {
  ControllerReport answer;
  answer.status = status_name(verified.status);
  if (verified.status == Status::none) {
    answer.text = "no controller: the controller cannot win this game";
    return answer;
  }
  if (!verified.refusal.empty()) {
    answer.text = verified.refusal;
    return answer;
  }
  const game::ClosedLoop& loop = verified.loop;
  const RecheckResult& r = verified.recheck;
  const RecheckResult& last = verified.last();
  const auto& independent = verified.independent;
  // A closed loop that passed only with strict invariants is re-verified but
  // cannot be written: the JSON still reports that re-verification.
  const bool file_refused = last.passed() && !file.empty() && !verified.writable();
  if (file_refused) answer.status = "refused";
  std::ostringstream text, json;
  json << "{\"status\": " << models::json_quoted(answer.status)
       << ", \"export_seconds\": " << verified.export_seconds << ", \"seconds\": " << r.seconds
       << ", \"controller_locations\": " << loop.controller_locations
       << ", \"controller_edges\": " << loop.controller_edges
       << ", \"plant_edge_copies\": " << loop.plant_edge_copies;
  std::string file_refusal;
  if (file_refused)
    file_refusal =
        "cannot write the controller as a UPPAAL automaton: the strategy must act inside an open "
        "time interval, which only a strict invariant could force (" +
        loop.strict_invariants.front() +
        "); UPPAAL-TIGA refuses strict invariants and UPPAAL warns about them. The verdict "
        "stands, and the closed loop with the strict invariants passed its re-verification";
  if (file_refused)
    json << ", \"reason\": " << models::json_quoted(file_refusal);
  else if (!last.reason.empty())
    json << ", \"reason\": " << models::json_quoted(last.reason);
  if (!last.trace.empty()) json << ", \"trace\": " << models::json_quoted(last.trace);
  json << ", \"checks\": ";
  checks_json(json, r);
  if (independent) {
    json << ", \"constraints\": {\"method\": \"fresh observers\", \"status\": "
         << models::json_quoted(recheck_status_name(*independent))
         << ", \"seconds\": " << independent->seconds << ", \"checks\": ";
    checks_json(json, *independent);
    json << "}";
  }
  if (last.passed()) {
    text << "Re-verification: passed (closed loop plant || " << loop.controller << ": ";
    for (std::size_t k = 0; k < r.checks.size(); ++k) text << (k ? "; " : "") << r.checks[k].query.meaning;
    text << ")";
    // "constraints (fresh observers): passed (query, N states, T s)"
    if (independent && !independent->checks.empty()) {
      const auto& c = independent->checks.front();
      char seconds[32];
      std::snprintf(seconds, sizeof seconds, "%.3f", independent->seconds);
      text << "\nconstraints (fresh observers): passed (" << c.query.formula << ": " << c.states
           << " states, " << seconds << " s)";
    }
    if (!loop.strict_invariants.empty()) {
      std::string where;
      for (const auto& s : loop.strict_invariants) where += (where.empty() ? "" : "; ") + s;
      text << "\nThe controller acts inside open time intervals: its closed loop needs strict invariants ("
           << where << ")";
      json << ", \"strict_invariants\": " << loop.strict_invariants.size();
    }
    if (file_refused) {
      answer.text = file_refusal;
      json << "}";
      answer.json = json.str();
      return answer;
    }
    if (!file.empty()) {
      text << "\nController written to " << file << " (" << loop.controller_locations
           << " controller locations, " << loop.controller_edges << " controller edges, "
           << loop.plant_edge_copies << " guarded copies of controllable plant edges)";
      json << ", \"file\": " << models::json_quoted(file);
    }
  } else if (last.status == RecheckResult::Status::refused) {
    text << last.reason;  // as a ControllerRefused: the caller prints it as the error
    if (!last.trace.empty()) text << "\n" << last.trace;
  } else {
    const bool limit = last.status == RecheckResult::Status::limit_reached;
    text << "Re-verification: " << (limit ? "UNDECIDED: " : "FAILED: ")
         << (independent ? "constraints (fresh observers): " : "") << last.reason;
    if (!limit && !last.trace.empty()) text << "\n" << last.trace;
  }
  json << "}";
  answer.text = text.str();
  answer.json = json.str();
  return answer;
}

}  // namespace gotiga::report
