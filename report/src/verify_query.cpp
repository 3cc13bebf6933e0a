#include <ctime>

#include "gotiga/report/diagnostics.hpp"
#include "gotiga/report/verification.hpp"

namespace gotiga::report {

QueryOutcome verify_query(const models::language::CheckedSystem& system,
                          const models::language::CheckedQuery& query, const solver::CheckOptions& options) {
  QueryOutcome o;
  o.query = &query;
  o.system = &system;
  try {
    const std::clock_t cpu_start = std::clock();
    o.result = solver::check_query(system, query, options);
    o.cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    o.status = verdict_status(o.result.verdict);
    if (o.result.limit) o.message = o.result.limit->message;
  } catch (const solver::ModelError& e) {
    o.status = "refused";
    o.message = model_error_text(e);
    o.error = model_error_diagnostic(e);
  }
  return o;
}

}  // namespace gotiga::report
