#include "gotiga/cli/model_input.hpp"

#include "gotiga/importers/uppaal_xml.hpp"

namespace gotiga::cli {

std::unique_ptr<CheckedModel> load_checked_model(const std::string& model_path,
                                                 const std::string& query_path) {
  models::Diagnostics diagnostics;
  auto model = importers::load_checked_model(model_path, query_path, diagnostics);
  print_diagnostics(diagnostics);
  return model;
}

void add_model_input(exporters::FileRoles& files, const std::string& role, const std::string& path,
                     const std::string& queries_role, const std::string& queries) {
  files.input(role, path);
  if (!queries.empty())
    files.input(queries_role, queries);
  else
    files.input("the query file beside " + path, importers::sibling_query_file(path));
}

}  // namespace gotiga::cli
