#pragma once
// What every command that analyses a UPPAAL model does first: read the model
// and its queries, type-check both, and pick the queries the user asked for.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gotiga/models/diagnostics.hpp"
#include "gotiga/models/document.hpp"
#include "gotiga/models/language/checked_system.hpp"

namespace gotiga::importers {

struct CheckedModel {
  models::Network network;
  models::language::CheckedSystem system;
  std::vector<models::language::CheckedQuery> queries;
};

// Reads and checks MODEL (and QUERIES, if not empty). Warnings and notes are
// left in `diagnostics`; if there are errors, throws models::InputError
// carrying every diagnostic. The result must not be moved (the checked
// system points into the network).
std::unique_ptr<CheckedModel> load_checked_model(const std::string& model_path, const std::string& query_path,
                                                 models::Diagnostics& diagnostics);

// The queries numbered `number` (from 1, as in the input), or all of them.
// Throws models::InputError if there is no such query or none at all.
std::vector<const models::language::CheckedQuery*> select_queries(const CheckedModel& model,
                                                                  std::optional<int> number,
                                                                  const std::string& model_path);

// The first control: query among select_queries(model, number, model_path)
// (the one a strategy is simulated for). Throws models::InputError if there is none.
const models::language::CheckedQuery& select_control_query(const CheckedModel& model,
                                                           std::optional<int> number,
                                                           const std::string& model_path);

}  // namespace gotiga::importers
