#pragma once
// Loading models for the solver tests: from the shared corpus or from small
// hand-written UPPAAL XML, then checking queries with the model checker.

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "gotiga/importers/uppaal_xml.hpp"
#include "gotiga/models/language/checked_system.hpp"
#include "gotiga/solver/checker/model_checker.hpp"

namespace gotiga::testing {

namespace lang = models::language;

inline std::string corpus_path(const std::string& rel) {
  return std::string(GOTIGA_SHARED_DIR) + "/uppaal-corpus/" + rel;
}

// A network, its checked system and its checked queries, kept together
// (the system points into the network).
struct LoadedModel {
  std::unique_ptr<models::Network> network;
  lang::CheckedSystem system;
  std::vector<lang::CheckedQuery> queries;
  models::Diagnostics diagnostics;
};

inline std::unique_ptr<LoadedModel> check_loaded(std::unique_ptr<LoadedModel> m) {
  m->system = lang::check_network(*m->network, m->diagnostics);
  if (!m->diagnostics.has_errors())
    m->queries = lang::check_queries(m->system, m->network->queries, m->diagnostics);
  return m;
}

inline std::unique_ptr<LoadedModel> load_file(const std::string& model, const std::string& queries = "") {
  auto m = std::make_unique<LoadedModel>();
  m->network = std::make_unique<models::Network>(importers::read_model(model, queries, m->diagnostics));
  return check_loaded(std::move(m));
}

// `queries`, if given, replace the embedded ones.
inline std::unique_ptr<LoadedModel> load_text(const std::string& xml,
                                              const std::vector<std::string>& queries = {}) {
  auto m = std::make_unique<LoadedModel>();
  m->network = std::make_unique<models::Network>(importers::read_uppaal_xml(xml, "test.xml", m->diagnostics));
  if (!queries.empty()) {
    m->network->queries.clear();
    for (const auto& q : queries) {
      models::Query query;
      query.formula.text = q;
      m->network->queries.push_back(query);
    }
  }
  return check_loaded(std::move(m));
}

inline std::string diagnostics_text(const models::Diagnostics& d) {
  std::string s;
  for (const auto& x : d.all()) s += x.format() + "\n";
  return s;
}

inline solver::CheckResult check(const LoadedModel& m, std::size_t k, solver::CheckOptions options = {}) {
  return solver::check_query(m.system, m.queries.at(k), options);
}

// "S" satisfied, "N" not satisfied, "L" limit.
inline std::string verdict_letter(const solver::CheckResult& r) {
  switch (r.verdict) {
    case solver::Verdict::satisfied:
      return "S";
    case solver::Verdict::not_satisfied:
      return "N";
    case solver::Verdict::limit_reached:
      return "L";
  }
  return "?";
}

// Verdicts of all queries, one letter each.
inline std::string verdicts(const LoadedModel& m, solver::CheckOptions options = {}) {
  std::string s;
  for (std::size_t k = 0; k < m.queries.size(); ++k) s += verdict_letter(check(m, k, options));
  return s;
}

// A small UPPAAL XML document builder for hand-made models.
struct Loc {
  std::string name;
  std::string invariant;
  bool urgent = false;
  bool committed = false;
};
struct Edge {
  std::string source, target;
  std::string guard, sync, assign, select;
  bool controllable = true;
};
struct Tmpl {
  std::string name;
  std::string declarations;
  std::vector<Loc> locations;  // the first is initial
  std::vector<Edge> edges;
  std::string parameters;
};

inline std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') {
      out += "&lt;";
    } else if (c == '>') {
      out += "&gt;";
    } else if (c == '&') {
      out += "&amp;";
    } else {
      out += c;
    }
  }
  return out;
}

inline std::string make_xml(const std::string& declarations, const std::vector<Tmpl>& templates,
                            const std::string& system) {
  std::string x = "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<nta>\n<declaration>" + escape(declarations) +
                  "</declaration>\n";
  for (const auto& t : templates) {
    x += "<template><name>" + t.name + "</name>";
    if (!t.parameters.empty()) x += "<parameter>" + escape(t.parameters) + "</parameter>";
    x += "<declaration>" + escape(t.declarations) + "</declaration>\n";
    for (std::size_t k = 0; k < t.locations.size(); ++k) {
      const auto& l = t.locations[k];
      x += "<location id=\"" + t.name + "_" + l.name + "\"><name>" + l.name + "</name>";
      if (!l.invariant.empty()) x += "<label kind=\"invariant\">" + escape(l.invariant) + "</label>";
      if (l.urgent) x += "<urgent/>";
      if (l.committed) x += "<committed/>";
      x += "</location>\n";
    }
    x += "<init ref=\"" + t.name + "_" + t.locations.front().name + "\"/>\n";
    for (const auto& e : t.edges) {
      x += std::string("<transition") + (e.controllable ? "" : " controllable=\"false\"") +
           "><source ref=\"" + t.name + "_" + e.source + "\"/><target ref=\"" + t.name + "_" + e.target +
           "\"/>";
      if (!e.select.empty()) x += "<label kind=\"select\">" + escape(e.select) + "</label>";
      if (!e.guard.empty()) x += "<label kind=\"guard\">" + escape(e.guard) + "</label>";
      if (!e.sync.empty()) x += "<label kind=\"synchronisation\">" + escape(e.sync) + "</label>";
      if (!e.assign.empty()) x += "<label kind=\"assignment\">" + escape(e.assign) + "</label>";
      x += "</transition>\n";
    }
    x += "</template>\n";
  }
  x += "<system>" + escape(system) + "</system>\n</nta>\n";
  return x;
}

// A hand-made model with its queries, expected to load without errors.
inline std::unique_ptr<LoadedModel> load_model(const std::string& declarations,
                                               const std::vector<Tmpl>& templates, const std::string& system,
                                               const std::vector<std::string>& queries) {
  auto m = load_text(make_xml(declarations, templates, system), queries);
  EXPECT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
  EXPECT_EQ(m->queries.size(), queries.size());
  return m;
}

}  // namespace gotiga::testing
