#include "gotiga/cli/diagnostic_output.hpp"

#include <spdlog/spdlog.h>

#include <exception>
#include <iostream>
#include <new>

#include "gotiga/cli/command.hpp"
#include "gotiga/cli/limit_options.hpp"
#include "gotiga/cli/model_input.hpp"
#include "gotiga/models/language/evaluator.hpp"
#include "gotiga/models/text.hpp"
#include "gotiga/report/diagnostics.hpp"

namespace gotiga::cli {

namespace {

bool shown(const models::Diagnostic& d) {
  if (d.severity == models::Severity::note) return spdlog::should_log(spdlog::level::info);
  if (d.severity == models::Severity::warning) return spdlog::should_log(spdlog::level::warn);
  return true;
}

struct Failure {
  int exit_code = exit_internal;
  std::vector<models::Diagnostic> diagnostics;
  std::string text;  // for exit 3: the line printed after "gotiga COMMAND: "
};

// Classifies the exception being handled.
Failure current_failure() {
  Failure f;
  try {
    throw;
  } catch (const models::InputError& e) {
    f.exit_code = exit_bad_input;
    f.diagnostics = e.diagnostics();
  } catch (const solver::ModelError& e) {
    f.exit_code = exit_bad_input;
    f.diagnostics.push_back(model_error_diagnostic(e));
  } catch (const models::language::EvaluationError& e) {
    f.exit_code = exit_bad_input;
    f.diagnostics.push_back({models::Severity::error, e.where(), e.message()});
  } catch (const models::ResourceLimit& e) {
    f.text = with_limit_option(std::string("resource limit: ") + e.what(), e.kind());
  } catch (const std::bad_alloc&) {
    f.text = "out of memory";
  } catch (const std::exception& e) {
    f.text = std::string("internal error: ") + e.what();
  } catch (...) {
    f.text = "internal error: unknown exception";
  }
  if (f.exit_code == exit_internal) f.diagnostics.push_back({models::Severity::error, {}, f.text});
  return f;
}

}  // namespace

void print_diagnostics(const std::vector<models::Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics)
    if (shown(d)) std::cerr << d.format() << "\n";
}

void print_diagnostics(const models::Diagnostics& diagnostics) {
  print_diagnostics(diagnostics.all());
}

std::string diagnostics_json(const std::vector<models::Diagnostic>& diagnostics) {
  return report::diagnostics_json(diagnostics, spdlog::should_log(spdlog::level::info));
}

int report_failure(const std::string& command, bool json) {
  const Failure f = current_failure();
  if (json) {
    std::cout << report::failure_json(command, diagnostics_json(f.diagnostics), f.exit_code);
  } else if (f.exit_code == exit_bad_input) {
    print_diagnostics(f.diagnostics);
  } else {
    std::cerr << "gotiga " << command << ": " << f.text << "\n";
  }
  return f.exit_code;
}

}  // namespace gotiga::cli
