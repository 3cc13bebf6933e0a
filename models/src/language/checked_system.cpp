// CheckedSystem helpers: initial state, summary, descriptions.
#include "gotiga/models/language/checked_system.hpp"

#include <algorithm>
#include <sstream>

#include "language/compiler.hpp"

namespace gotiga::models::language {

std::vector<std::int32_t> CheckedSystem::initial_state() const {
  std::vector<std::int32_t> s;
  s.reserve(variables.size());
  for (const auto& v : variables) s.push_back(v.initial);
  return s;
}

std::vector<std::int32_t> CheckedSystem::initial_locations() const {
  std::vector<std::int32_t> l;
  l.reserve(processes.size());
  for (const auto& p : processes) l.push_back(p.initial_location);
  return l;
}

SystemSummary CheckedSystem::summary() const {
  SystemSummary s;
  s.templates = network ? network->templates.size() : 0;
  s.processes = processes.size();
  s.clocks = clocks.empty() ? 0 : clocks.size() - 1;
  s.variables = variables.size();
  s.channels = channels.size();
  for (const auto& p : processes) {
    s.locations += p.locations.size();
    s.edges += p.edges.size();
  }
  s.unanalysed = unanalysed.size();
  return s;
}

std::string SystemSummary::to_string() const {
  std::string s;
  s += "templates: " + std::to_string(templates) + "\n";
  s += "processes: " + std::to_string(processes) + "\n";
  s += "clocks: " + std::to_string(clocks) + "\n";
  s += "variables: " + std::to_string(variables) + " (state vector slots)\n";
  s += "channels: " + std::to_string(channels) + "\n";
  s += "locations: " + std::to_string(locations) + "\n";
  s += "edges: " + std::to_string(edges) + "\n";
  s += "queries: " + std::to_string(queries) + "\n";
  s += "unanalysed constructs: " + std::to_string(unanalysed) + "\n";
  return s;
}

const Process* CheckedSystem::find_process(const std::string& name) const {
  for (const auto& p : processes)
    if (p.name == name) return &p;
  return nullptr;
}

std::int32_t CheckedSystem::find_location(std::int32_t process, const std::string& name) const {
  if (process < 0 || static_cast<std::size_t>(process) >= processes.size()) return -1;
  const auto& locs = processes[static_cast<std::size_t>(process)].locations;
  for (std::size_t i = 0; i < locs.size(); ++i)
    if (locs[i].name == name) return static_cast<std::int32_t>(i);
  return -1;
}

std::string CheckedSystem::describe_locations(const std::vector<std::int32_t>& locations) const {
  std::string s;
  for (std::size_t p = 0; p < processes.size() && p < locations.size(); ++p) {
    if (!s.empty()) s += ", ";
    const auto& locs = processes[p].locations;
    auto l = static_cast<std::size_t>(locations[p]);
    s += processes[p].name + "." + (l < locs.size() ? locs[l].name : "?");
  }
  return s;
}

std::string CheckedSystem::describe_state(const std::vector<std::int32_t>& state) const {
  std::string s;
  for (std::size_t i = 0; i < variables.size() && i < state.size(); ++i) {
    if (!s.empty()) s += ' ';
    s += variables[i].name + "=" + std::to_string(state[i]);
  }
  return s;
}

std::string CheckedSystem::describe_discrete(const std::vector<std::int32_t>& locations,
                                             const std::vector<std::int32_t>& state) const {
  std::string s = "(";
  s += describe_locations(locations);
  s += ")";
  if (!state.empty()) {
    s += " ";
    s += describe_state(state);
  }
  return s;
}

std::string CheckedSystem::describe_edge(std::int32_t process, std::int32_t edge_index,
                                         const std::vector<std::int32_t>& bindings) const {
  const auto& proc = processes[static_cast<std::size_t>(process)];
  const auto& edge = proc.edges[static_cast<std::size_t>(edge_index)];
  std::ostringstream out;
  out << proc.name << "." << proc.locations[static_cast<std::size_t>(edge.source)].name << " -> " << proc.name
      << "." << proc.locations[static_cast<std::size_t>(edge.target)].name << " {";
  std::vector<std::string> parts;
  if (edge.document) {
    if (!edge.document->select.empty()) parts.push_back(edge.document->select.text);
    if (!edge.document->guard.empty()) parts.push_back(edge.document->guard.text);
    if (!edge.document->synchronisation.empty()) parts.push_back(edge.document->synchronisation.text);
    if (!edge.document->assignment.empty()) parts.push_back(edge.document->assignment.text);
  }
  for (std::size_t k = 0; k < parts.size(); ++k) {
    std::string p = parts[k];
    std::replace(p.begin(), p.end(), '\n', ' ');
    std::replace(p.begin(), p.end(), '\r', ' ');
    out << (k ? "; " : " ") << p;
  }
  out << (parts.empty() ? "}" : " }");
  for (std::size_t k = 0; k < edge.selections.size(); ++k)
    out << (k ? ", " : " [") << edge.selections[k].name << "="
        << bindings[static_cast<std::size_t>(edge.selections[k].binding)]
        << (k + 1 == edge.selections.size() ? "]" : "");
  return out.str();
}

std::vector<SourceLocation> strict_invariants(const CheckedSystem& system) {
  std::vector<SourceLocation> result;
  for (const auto& p : system.processes)
    for (const auto& l : p.locations)
      for (const auto& n : l.invariant.nodes)
        if (n.kind == ConstraintNode::Kind::clock && n.clock.strict) {
          result.push_back(n.clock.where);
          break;
        }
  return result;
}

}  // namespace gotiga::models::language
