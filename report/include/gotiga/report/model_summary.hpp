#pragma once
// The summary `gotiga check` prints of a model that was read and checked:
// the templates' structure (locations, edges, queries) and, once its meaning
// was checked, the instantiated system's (processes, clocks, variables).

#include <string>

#include "gotiga/models/document.hpp"
#include "gotiga/models/language/checked_system.hpp"

namespace gotiga::report {

struct ModelSummary {
  std::string file;
  bool ok = false;  // no errors
  std::size_t templates = 0, locations = 0, edges = 0, uncontrollable = 0, queries = 0;
  bool checked = false;  // the meaning was checked: `system` holds the instantiated counts
  models::language::SystemSummary system;
  std::size_t warnings = 0;
};

// The template counts of `network` (queries: the non-blank formulas).
ModelSummary structural_summary(const std::string& file, const models::Network& network);

// What `gotiga check` does: reads MODEL (and QUERIES, if not empty), checks
// the structure and, once it is sound, the meaning (declarations, labels,
// queries); a model the analyses refuse by size gets a warning. Every
// diagnostic goes to `diagnostics`; `ok` says whether there was no error.
ModelSummary check_model(const std::string& model, const std::string& queries,
                         models::Diagnostics& diagnostics);

// The table printed for a model without errors.
std::string model_summary_text(const ModelSummary& summary);
// The JSON object; `diagnostics_json` is the "diagnostics" array.
std::string model_summary_json(const ModelSummary& summary, const std::string& diagnostics_json);

}  // namespace gotiga::report
