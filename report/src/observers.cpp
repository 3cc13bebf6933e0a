#include "gotiga/report/observers.hpp"

#include <sstream>

#include "gotiga/models/text.hpp"
#include "gotiga/mtl2ta/composition.hpp"

namespace gotiga::report {

std::string observers_json(const mtl2ta::ObserverSet& set) {
  std::ostringstream j;
  j << "{\"constraints\": [";
  for (std::size_t i = 0; i < set.observers.size(); ++i) {
    const auto& o = set.observers[i];
    j << (i ? ", " : "") << "{\"name\": " << models::json_quoted(o.constraint_name) << ", \"template\": \""
      << o.template_name << "\", \"rows\": [";
    for (std::size_t r = 0; r < o.fragment_rows.size(); ++r)
      j << (r ? ", " : "") << models::json_quoted(o.fragment_rows[r]);
    j << "], \"clocks\": " << o.clocks << ", \"locations\": " << o.location_count()
      << ", \"edges\": " << o.edge_count() << ", \"max_constant\": " << o.max_constant << ", \"violated\": \""
      << o.violated_variable << "\", \"pending\": \"" << o.pending_variable << "\"}";
  }
  j << "], \"error_predicate\": " << models::json_quoted(set.error_predicate())
    << ", \"settled_predicate\": " << models::json_quoted(set.settled_predicate())
    << ", \"query\": " << models::json_quoted(mtl2ta::synthesis_query(set)) << "}";
  return j.str() + "\n";
}

std::string observers_text(const mtl2ta::ObserverSet& set,
                           const std::vector<mtl2ta::Constraint>& constraints) {
  std::ostringstream out;
  for (std::size_t i = 0; i < set.observers.size(); ++i) {
    const auto& o = set.observers[i];
    const auto& c = constraints[i];
    out << o.constraint_name << ": " << mtl2ta::to_string(c.formula) << "\n";
    std::string rows;
    for (const auto& r : o.fragment_rows) rows += (rows.empty() ? "" : "; ") + r;
    out << "  fragment: " << rows << "\n"
        << "  observer " << o.template_name << ": " << o.location_count() << " locations, " << o.edge_count()
        << " edges, " << o.clocks << " clock(s), largest constant " << o.max_constant << "\n"
        << "  violated: " << o.violated_variable
        << (o.pending_variable.empty() ? "" : ", pending: " + o.pending_variable) << "\n";
  }
  out << "synthesis query: " << mtl2ta::synthesis_query(set) << "\n";
  return out.str();
}

}  // namespace gotiga::report
