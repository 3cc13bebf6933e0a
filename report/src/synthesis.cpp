#include "gotiga/report/synthesis.hpp"

#include <cstdio>
#include <sstream>

#include "gotiga/models/text.hpp"
#include "gotiga/report/loss_explanation.hpp"
#include "gotiga/report/time_optimal.hpp"

namespace gotiga::report {

namespace {

struct ProgramSize {
  std::size_t locations = 0, edges = 0, clocks = 0;
};

ProgramSize program_size(const synthesis::Game& g) {
  if (!g.unfolding()) return {};
  return {g.unfolding()->report.locations, g.unfolding()->report.edges, g.unfolding()->report.clocks};
}

}  // namespace

std::string synth_json(const SynthReport& report, int exit_code) {
  const synthesis::Game& g = report.game;
  const auto [pta_locations, pta_edges, pta_clocks] = program_size(g);
  const models::language::SystemSummary sizes = g.system().summary();
  const std::string& limit = report.limit;
  std::ostringstream j;
  j << "{\n  \"verdict\": "
    << models::json_quoted(!limit.empty()   ? "undecided"
                           : report.winning ? "winning"
                                            : "not_winning");
  if (!limit.empty()) j << ",\n  \"message\": " << models::json_quoted(limit);
  j << ",\n  \"query\": " << models::json_quoted(g.query()) << ",\n  \"program\": ";
  if (g.unfolding())
    j << "{\"file\": " << models::json_quoted(g.inputs().program_file) << ", \"locations\": " << pta_locations
      << ", \"edges\": " << pta_edges << ", \"clocks\": " << pta_clocks << "}";
  else
    j << "null";
  j << ",\n  \"platforms\": [";
  for (std::size_t i = 0; i < g.inputs().platform_files.size(); ++i)
    j << (i ? ", " : "") << models::json_quoted(g.inputs().platform_files[i]);
  j << "],\n  \"observers\": [";
  for (std::size_t i = 0; i < g.observers().observers.size(); ++i) {
    const auto& o = g.observers().observers[i];
    j << (i ? ", " : "") << "{\"constraint\": " << models::json_quoted(o.constraint_name)
      << ", \"locations\": " << o.location_count() << ", \"clocks\": " << o.clocks << "}";
  }
  j << "],\n  \"network\": {\"processes\": " << sizes.processes << ", \"locations\": " << sizes.locations
    << ", \"edges\": " << sizes.edges << ", \"clocks\": " << sizes.clocks
    << ", \"variables\": " << sizes.variables << "},\n  \"states\": " << report.states
    << ",\n  \"seconds\": {\"unfold\": " << report.seconds.unfold
    << ", \"compose\": " << report.seconds.compose << ", \"solve\": " << report.seconds.solve
    << ", \"total\": " << report.seconds.total << "},\n  \"peak_memory_kib\": " << report.peak_memory_kib
    << ",\n  \"written\": [";
  for (std::size_t i = 0; i < report.written.size(); ++i)
    j << (i ? ", " : "") << models::json_quoted(report.written[i]);
  j << "]";
  if (report.fastest) j << ",\n  " << completion_time_json(*report.fastest);
  if (const auto& choice = g.obligation_choice(); !choice.constraints.empty()) {
    j << ",\n  \"obligations\": {\"k\": " << choice.largest()
      << ", \"chosen\": " << models::json_quoted(choice.summary_how());
    if (choice.cap > 0) j << ", \"cap\": " << choice.cap;
    j << ", \"constraints\": [";
    for (std::size_t i = 0; i < choice.constraints.size(); ++i) {
      const auto& c = choice.constraints[i];
      j << (i ? ", " : "") << "{\"constraint\": " << models::json_quoted(c.name)
        << ", \"k\": " << c.obligations
        << ", \"chosen\": " << models::json_quoted(synthesis::ObligationChoice::how_name(c.how))
        << ", \"reason\": " << models::json_quoted(c.reason) << "}";
    }
    j << "]}";
  }
  if (const synthesis::Exactness* e = report.exactness)
    j << ",\n  \"exactness\": {\"status\": " << models::json_quoted(e->status_name())
      << ", \"summary\": " << models::json_quoted(e->summary()) << ", \"obligations\": " << e->obligations
      << ", \"obligations_default\": " << (report.obligations_default ? "true" : "false")
      << ", \"bounded_obligations\": " << (e->has_slots ? "true" : "false")
      << ", \"reason\": " << models::json_quoted(e->reason)
      << ", \"verdict_final\": " << (report.advice.empty() ? "true" : "false")
      << (report.advice.empty() ? "" : ", \"advice\": " + models::json_quoted(report.advice)) << "}";
  if (!report.controller.json.empty()) j << ",\n  \"recheck\": " << report.controller.json;
  if (report.loss && limit.empty()) j << ",\n  " << loss_json_members(*report.loss);
  if (report.strategy_format == "json") j << ",\n  \"strategy\": " << report.strategy;
  j << ",\n  \"exit_code\": " << exit_code << "\n}\n";
  return j.str();
}

SynthText synth_text(const SynthReport& report) {
  const synthesis::Game& g = report.game;
  const auto [pta_locations, pta_edges, pta_clocks] = program_size(g);
  const models::language::SystemSummary sizes = g.system().summary();
  const std::string& limit = report.limit;
  std::ostringstream out, errors, written, strategy;
  if (g.unfolding())
    out << "program     " << g.inputs().program_file << ": PTA with " << pta_locations << " locations, "
        << pta_edges << " edges, " << pta_clocks << " clocks\n";
  for (const auto& p : g.inputs().platform_files) out << "platform    " << p << "\n";
  for (const auto& o : g.observers().observers)
    out << "constraint  " << o.constraint_name << ": observer with " << o.location_count() << " locations, "
        << o.clocks << " clocks\n";
  for (const auto& c : g.obligation_choice().constraints)
    out << "obligations " << c.name << ": K = " << c.obligations << ", "
        << synthesis::ObligationChoice::how_name(c.how) << " (" << c.reason << ")\n";
  out << "game        " << sizes.processes << " processes, " << sizes.clocks << " clocks, " << report.states
      << " symbolic states explored\n"
      << "objective   " << g.query() << "\n";
  if (!limit.empty())
    out << "Property is UNDECIDED: " << limit << ".\n";
  else
    out << (report.winning ? "Property is satisfied: a controller exists.\n"
                           : "Property is NOT satisfied: no controller can guarantee the objective.\n");
  if (report.fastest && limit.empty()) out << completion_time_text(*report.fastest);
  if (const synthesis::Exactness* e = report.exactness; e && e->has_slots)
    out << "exactness   " << e->summary() << ": " << e->reason
        << " (obligations per window operator: K = " << e->obligations << ", "
        << g.obligation_choice().summary_how() << ")\n";
  char timing[160];
  std::snprintf(timing, sizeof timing,
                "time        %.3f s (unfold %.3f, compose %.3f, solve %.3f), peak memory %ld KiB\n",
                report.seconds.total, report.seconds.unfold, report.seconds.compose, report.seconds.solve,
                report.peak_memory_kib);
  out << timing;
  if (report.loss && limit.empty()) out << loss_text(*report.loss);
  if (!report.controller.text.empty() && report.controller.status != "refused")
    out << report.controller.text << "\n";
  if (!limit.empty()) errors << "gotiga synth: resource limit: " << limit << "\n";
  if (report.controller.status == "failed")
    errors << "error: internal error: the strategy's controller fails its re-verification\n";
  else if (report.controller.status == "refused" || report.controller.status == "limit")
    errors << "error: no controller written: " << report.controller.text << "\n";
  for (const auto& w : report.written) written << "wrote       " << w << "\n";
  if (!report.strategy.empty()) {
    const bool readable = report.strategy_format == "text" || report.strategy_format == "table";
    if (readable) {
      strategy << "\n"
               << (report.winning ? "Strategy for the controller"
                                  : "Counter-strategy of the environment (how it defeats every controller)")
               << (report.strategy_format == "table" ? ", per program step" : "")
               << (report.omitted ? " (" + std::to_string(report.omitted) +
                                        " observer bookkeeping, already-lost or unreachable states left out)"
                                  : "")
               << ":\n";
    }
    strategy << report.strategy;
    if (readable) strategy << "\n";
  }
  return {out.str(), errors.str(), written.str(), strategy.str()};
}

}  // namespace gotiga::report
