#include "gotiga/cli/controller_report.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <optional>
#include <sstream>

#include "gotiga/cli/model_input.hpp"
#include "gotiga/models/text.hpp"

namespace gotiga::cli {

namespace game = solver::game;

// Builds the closed loop, re-verifies it and writes it if asked.
ControllerReport report_controller(solver::ZoneGraph& graph, const game::GameResult& result,
                                   const game::Strategy& strategy, const game::Objective& objective,
                                   const ControllerRequest& request, std::size_t max_states) {
  ControllerReport answer;
  if (!result.winning) {
    answer.status = "none";
    answer.text = "no controller: the controller cannot win this game";
    return answer;
  }
  game::ClosedLoop loop;
  const auto export_start = std::chrono::steady_clock::now();
  try {
    loop = game::build_controller(graph, result, strategy, objective);
  } catch (const game::ControllerRefused& e) {
    answer.status = "refused";
    answer.text = e.what();
    return answer;
  }
  const double export_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - export_start).count();
  game::RecheckOptions options;
  options.max_states = max_states;
  game::RecheckResult r = game::recheck(loop, options);
  // The recheck judges every encoding: where the moves taken early at open
  // starts close a zero-time cycle, build without them; where the strategy
  // must act inside an open time interval, re-verify the closed loop with
  // strict invariants (only a file cannot have them).
  using Status = game::RecheckResult::Status;
  game::ControllerOptions variant;
  if (r.status == Status::failed || r.status == Status::refused) {
    variant.take_at_open_starts = false;
    spdlog::debug("controller: rebuilt without moves taken early at open starts ({})", r.reason);
    loop = game::build_controller(graph, result, strategy, objective, variant);
    r = game::recheck(loop, options);
  }
  if (r.status == Status::refused) {
    variant.strict_invariants = true;
    spdlog::debug("controller: rebuilt with strict invariants ({})", r.reason);
    loop = game::build_controller(graph, result, strategy, objective, variant);
    r = game::recheck(loop, options);
  }
  std::optional<game::RecheckResult> independent;
  if (r.passed() && request.independent_check) {
    try {
      independent = request.independent_check(loop);
    } catch (const game::ControllerRefused& e) {
      independent.emplace();
      independent->reason = e.what();
    }
  }
  const game::RecheckResult& last = independent ? *independent : r;
  auto status_name = [](const game::RecheckResult& checked) {
    return checked.passed()                                               ? "passed"
           : checked.status == game::RecheckResult::Status::limit_reached ? "limit"
           : checked.status == game::RecheckResult::Status::refused       ? "refused"
                                                                          : "failed";
  };
  answer.status = status_name(last);
  std::ostringstream text, json;
  auto checks_json = [&](const game::RecheckResult& checked) {
    json << "[";
    for (std::size_t k = 0; k < checked.checks.size(); ++k) {
      const auto& c = checked.checks[k];
      json << (k ? ", " : "") << "{\"meaning\": " << models::json_quoted(c.query.meaning)
           << ", \"query\": " << models::json_quoted(c.query.formula)
           << ", \"verdict\": " << models::json_quoted(c.verdict) << ", \"states\": " << c.states
           << ", \"seconds\": " << c.seconds << "}";
    }
    json << "]";
  };
  json << "{\"status\": " << models::json_quoted(answer.status) << ", \"export_seconds\": " << export_seconds
       << ", \"seconds\": " << r.seconds << ", \"controller_locations\": " << loop.controller_locations
       << ", \"controller_edges\": " << loop.controller_edges
       << ", \"plant_edge_copies\": " << loop.plant_edge_copies;
  if (!last.reason.empty()) json << ", \"reason\": " << models::json_quoted(last.reason);
  if (!last.trace.empty()) json << ", \"trace\": " << models::json_quoted(last.trace);
  json << ", \"checks\": ";
  checks_json(r);
  if (independent) {
    const char* status = status_name(*independent);
    json << ", \"constraints\": {\"method\": \"fresh observers\", \"status\": " << models::json_quoted(status)
         << ", \"seconds\": " << independent->seconds << ", \"checks\": ";
    checks_json(*independent);
    json << "}";
  }
  // "constraints (fresh observers): passed (query, N states, T s)"
  auto independent_line = [&]() {
    const auto& c = independent->checks.front();
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.3f", independent->seconds);
    text << "\nconstraints (fresh observers): passed (" << c.query.formula << ": " << c.states << " states, "
         << seconds << " s)";
  };
  if (last.passed()) {
    text << "Re-verification: passed (closed loop plant || " << loop.controller << ": ";
    for (std::size_t k = 0; k < r.checks.size(); ++k) text << (k ? "; " : "") << r.checks[k].query.meaning;
    text << ")";
    if (independent && !independent->checks.empty()) independent_line();
    if (!loop.strict_invariants.empty()) {
      std::string where;
      for (const auto& s : loop.strict_invariants) where += (where.empty() ? "" : "; ") + s;
      text << "\nThe controller acts inside open time intervals: its closed loop needs strict invariants ("
           << where << ")";
      json << ", \"strict_invariants\": " << loop.strict_invariants.size();
    }
    if (!request.file.empty() && !loop.strict_invariants.empty()) {
      answer.status = "refused";
      answer.text =
          "cannot write the controller as a UPPAAL automaton: the strategy must act inside an open "
          "time interval, which only a strict invariant could force (" +
          loop.strict_invariants.front() +
          "); UPPAAL-TIGA refuses strict invariants and UPPAAL warns about them. The verdict "
          "stands, and the closed loop with the strict invariants passed its re-verification";
      answer.json.clear();
      return answer;
    } else if (!request.file.empty()) {
      models::Diagnostics diagnostics;
      exporters::ExportOptions export_options;
      export_options.profile = request.profile;
      exporters::write_uppaal_xml(request.file, loop.network, export_options, diagnostics);
      for (const auto& d : diagnostics.all()) spdlog::debug("{}", d.format());
      text << "\nController written to " << request.file << " (" << loop.controller_locations
           << " controller locations, " << loop.controller_edges << " controller edges, "
           << loop.plant_edge_copies << " guarded copies of controllable plant edges)";
      json << ", \"file\": " << models::json_quoted(request.file);
    }
  } else if (last.status == game::RecheckResult::Status::refused) {
    text << last.reason;  // as a ControllerRefused: the caller prints it as the error
    if (!last.trace.empty()) text << "\n" << last.trace;
  } else {
    const bool limit = last.status == game::RecheckResult::Status::limit_reached;
    text << "Re-verification: " << (limit ? "UNDECIDED: " : "FAILED: ")
         << (independent ? "constraints (fresh observers): " : "") << last.reason;
    if (!limit && !last.trace.empty()) text << "\n" << last.trace;
  }
  json << "}";
  answer.text = text.str();
  answer.json = json.str();
  return answer;
}

}  // namespace gotiga::cli
