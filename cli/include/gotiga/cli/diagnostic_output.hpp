#pragma once
// How diagnostics reach the user, the same way in every subcommand: as text
// on stderr (notes only at -v, warnings unless -q) or, with --json, as JSON
// in the shape of `check --json`; and how a subcommand that stops with an
// exception is reported and mapped to its exit code (docs/architecture.md): bad
// input and run-time errors of the model are exit 2, resource limits and
// gotiga's own bugs exit 3.

#include <string>
#include <vector>

#include "gotiga/models/diagnostics.hpp"
#include "gotiga/report/diagnostics.hpp"

namespace gotiga::cli {

using report::model_error_diagnostic;
using report::model_error_text;

// Prints diagnostics to stderr: errors always, warnings unless -q, notes at -v.
void print_diagnostics(const std::vector<models::Diagnostic>& diagnostics);
void print_diagnostics(const models::Diagnostics& diagnostics);

// The diagnostics as a JSON array (notes only at -v), laid out as the value
// of a member of a top-level object.
std::string diagnostics_json(const std::vector<models::Diagnostic>& diagnostics);

// Reports the exception being handled (call it inside a catch block) of
// subcommand `command`: as text on stderr, or with `json` as a JSON object
// {"command", "ok": false, "diagnostics", "exit_code"} on stdout. Returns the
// exit code.
int report_failure(const std::string& command, bool json);

}  // namespace gotiga::cli
