#pragma once
// The answer to one query of `gotiga solve` (a control: query solved as a
// timed game, or a plain query model-checked) as text, the way verifytga
// prints it ("Property is satisfied."), and as a JSON object.

#include <optional>
#include <string>
#include <vector>

#include "gotiga/models/diagnostics.hpp"
#include "gotiga/models/language/checked_system.hpp"

namespace gotiga::report {

struct QueryAnswer {
  const models::language::CheckedQuery* query = nullptr;
  std::string status;  // satisfied, not_satisfied, refused, limit
  std::string message;
  // status "limit": the limit met, so that the caller can name what raises it.
  std::optional<models::LimitKind> limit_kind;
  std::string error_line;  // a refusal as printed on stderr
  // The answer contradicts itself (a lost game whose counter-play the
  // controller wins): gotiga's bug, exit 3, with error_line saying so.
  bool internal_error = false;
  std::size_t states = 0;
  double seconds = 0;      // wall-clock time
  double cpu_seconds = 0;  // CPU time of this process
  std::string strategy_text, strategy_json;
  // What a query kind answers beyond the verdict (cooperative, time-optimal):
  // a paragraph printed after the verdict, and members added to the JSON object.
  std::string detail_text, detail_json;
  // Controller export and re-verification (report/controller.hpp).
  std::string controller_status;  // "", "passed", "failed", "limit", "refused", "none" (game lost)
  std::string controller_message;
  std::string controller_json;              // the "recheck" JSON object
  std::vector<std::string> controller_log;  // worth logging at debug level (ControllerReport::log)
};

// "Query N: formula" and the verdict line.
std::string answer_verdict_text(const QueryAnswer& answer);
// The controller's paragraph ("" if none, or if refused: that is an error line).
std::string answer_controller_text(const QueryAnswer& answer);
std::string answer_json(const QueryAnswer& answer);

}  // namespace gotiga::report
