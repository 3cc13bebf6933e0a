#include "gotiga/importers/checked_model.hpp"

#include <memory>

#include "gotiga/importers/uppaal_xml.hpp"

namespace gotiga::importers {

namespace lang = models::language;

std::unique_ptr<CheckedModel> load_checked_model(const std::string& model_path, const std::string& query_path,
                                                 models::Diagnostics& diagnostics) {
  auto model = std::make_unique<CheckedModel>();
  model->network = importers::read_model(model_path, query_path, diagnostics);
  if (!diagnostics.has_errors()) {
    model->system = lang::check_network(model->network, diagnostics);
    if (!diagnostics.has_errors())
      model->queries = lang::check_queries(model->system, model->network.queries, diagnostics);
  }
  diagnostics.throw_if_errors();  // with the warnings, so that they are shown with the errors
  return model;
}

std::vector<const lang::CheckedQuery*> select_queries(const CheckedModel& model, std::optional<int> number,
                                                      const std::string& model_path) {
  std::vector<const lang::CheckedQuery*> selected;
  if (model.queries.empty())
    throw models::InputError(models::SourceLocation{model_path, 0, 0, {}},
                             "no queries (give a .q file or embed <queries> in the model)");
  for (const auto& q : model.queries)
    if (!number || q.index + 1 == *number) selected.push_back(&q);
  if (selected.empty())
    throw models::InputError(
        models::SourceLocation{model_path, 0, 0, {}},
        "no query number " + std::to_string(*number) + " (queries are numbered as in the input, from 1)");
  return selected;
}

const lang::CheckedQuery& select_control_query(const CheckedModel& model, std::optional<int> number,
                                               const std::string& model_path) {
  for (const auto* q : select_queries(model, number, model_path))
    if (lang::is_control_query(q->kind)) return *q;
  throw models::InputError({}, number ? "query " + std::to_string(*number) + " of " + model_path +
                                            " is not a control: query (only strategies can be simulated)"
                                      : model_path + " has no control: query to simulate");
}

}  // namespace gotiga::importers
