#pragma once
// models::Network → Graphviz dot: one cluster per template, locations with
// invariants, edges with guard/sync/update, uncontrollable edges dashed.

#include <string>

#include "gotiga/models/document.hpp"

namespace gotiga::exporters {

struct DotOptions {
  std::string only_template;  // empty: every template
};

std::string to_dot(const models::Network& network, const DotOptions& options = {});

}  // namespace gotiga::exporters
