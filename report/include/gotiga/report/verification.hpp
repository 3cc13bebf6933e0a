#pragma once
// The answer to one model-checking query (`gotiga verify`) as text, the way
// UPPAAL prints it ("Property is satisfied."), with statistics and the
// diagnostic trace (symbolic and concrete), and as a JSON object.

#include <string>

#include "gotiga/models/language/checked_system.hpp"
#include "gotiga/solver/checker/model_checker.hpp"

namespace gotiga::report {

struct QueryOutcome {
  const models::language::CheckedQuery* query = nullptr;
  std::string status;  // satisfied, not_satisfied, limit, refused, error
  std::string message;
  solver::CheckResult result;
  double cpu_seconds = 0;  // result.statistics.seconds is wall-clock time
};

std::string outcome_text(const QueryOutcome& outcome, bool with_trace);
std::string outcome_json(const QueryOutcome& outcome);

}  // namespace gotiga::report
