#pragma once
// Diagnostics as JSON (in the shape of `check --json`), model errors found
// during a search as diagnostics and one-line messages, and the JSON object
// of a command that stopped with an error.

#include <string>
#include <vector>

#include "gotiga/models/diagnostics.hpp"
#include "gotiga/solver/semantics/zone_graph.hpp"

namespace gotiga::report {

// The diagnostics as a JSON array (notes only `with_notes`), laid out as the
// value of a member of a top-level object.
std::string diagnostics_json(const std::vector<models::Diagnostic>& diagnostics, bool with_notes);

// A model error found while exploring the model (a run-time error such as a
// division by zero, or a construct the semantics refuses) as a diagnostic,
// and as one line "file:line:col: message" (the position left out when
// unknown) for a JSON message.
models::Diagnostic model_error_diagnostic(const solver::ModelError& error);
std::string model_error_text(const solver::ModelError& error);

// {"command", "ok": false, "diagnostics", "exit_code"}.
std::string failure_json(const std::string& command, const std::string& diagnostics_json, int exit_code);

}  // namespace gotiga::report
