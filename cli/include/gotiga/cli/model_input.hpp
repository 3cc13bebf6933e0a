#pragma once
// Reading a UPPAAL model and its queries in the commands that analyse one
// (importers/checked_model.hpp), with the diagnostics printed at the right
// verbosity; and naming the files read for exporters::FileRoles.

#include "gotiga/cli/diagnostic_output.hpp"
#include "gotiga/exporters/file_roles.hpp"
#include "gotiga/importers/checked_model.hpp"

namespace gotiga::cli {

using importers::CheckedModel;
using importers::select_control_query;
using importers::select_queries;

// Reads and checks MODEL (and QUERIES, if not empty); prints the warnings.
std::unique_ptr<CheckedModel> load_checked_model(const std::string& model_path,
                                                 const std::string& query_path);

// A UPPAAL model and the query file read with it: `queries`, or without one
// the sibling .q that read_model may read.
void add_model_input(exporters::FileRoles& files, const std::string& role, const std::string& path,
                     const std::string& queries_role, const std::string& queries);

}  // namespace gotiga::cli
