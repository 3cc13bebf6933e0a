#pragma once
// The answer to one model-checking query (`gotiga verify`) as text, the way
// UPPAAL prints it ("Property is satisfied."), with statistics and the
// diagnostic trace (symbolic and concrete), and as a JSON object.

#include <optional>
#include <string>
#include <vector>

#include "gotiga/models/language/checked_system.hpp"
#include "gotiga/solver/checker/model_checker.hpp"

namespace gotiga::report {

struct QueryOutcome {
  const models::language::CheckedQuery* query = nullptr;
  // The system checked: names the trace's locations, variables and edges.
  const models::language::CheckedSystem* system = nullptr;
  std::string status;  // satisfied, not_satisfied, limit, refused, needs_solve (a control: query), error
  std::string message;
  solver::CheckResult result;
  double cpu_seconds = 0;                   // result.statistics.seconds is wall-clock time
  std::optional<models::Diagnostic> error;  // status "refused": the model error met in the search
};

// One symbolic query model-checked (solver::check_query) and timed. A limit
// leaves result.limit set and its message in `message` (the caller names
// what raises it); a model error met in the search makes it "refused".
QueryOutcome verify_query(const models::language::CheckedSystem& system,
                          const models::language::CheckedQuery& query, const solver::CheckOptions& options);

// "satisfied", "not_satisfied" or "limit": the status word of a verdict.
const char* verdict_status(solver::Verdict verdict);

std::string outcome_text(const QueryOutcome& outcome, bool with_trace);
std::string outcome_json(const QueryOutcome& outcome);

// The JSON document of `verify` and `solve`: the file, one object per query
// (outcome_json, answer_json) and the exit code.
std::string queries_json(const std::string& file, const std::vector<std::string>& queries, int exit_code);

}  // namespace gotiga::report
