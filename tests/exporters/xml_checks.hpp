#pragma once
// Test helpers: a structural check of exported UPPAAL XML with libxml2 (an
// independent strict parser), and a comparison of two imported models.

#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/tree.h>

#include <map>
#include <memory>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "gotiga/exporters/uppaal_xml.hpp"
#include "gotiga/models/document.hpp"

namespace gotiga::testing {

inline std::string attribute(xmlNodePtr n, const char* name) {
  xmlChar* v = xmlGetProp(n, reinterpret_cast<const xmlChar*>(name));
  if (!v) return "\x01<absent>";
  std::string s(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return s;
}
inline bool has_attribute(xmlNodePtr n, const char* name) {
  return xmlHasProp(n, reinterpret_cast<const xmlChar*>(name)) != nullptr;
}
inline std::string name_of(xmlNodePtr n) {
  return reinterpret_cast<const char*>(n->name);
}
inline std::vector<xmlNodePtr> element_children(xmlNodePtr n) {
  std::vector<xmlNodePtr> out;
  for (xmlNodePtr c = n->children; c; c = c->next)
    if (c->type == XML_ELEMENT_NODE) out.push_back(c);
  return out;
}
inline std::string child_sequence(xmlNodePtr n) {
  std::string s;
  for (xmlNodePtr c : element_children(n)) s += name_of(c) + " ";
  return s;
}
inline std::string text_of(xmlNodePtr n) {
  xmlChar* v = xmlNodeGetContent(n);
  std::string s = v ? reinterpret_cast<const char*>(v) : "";
  xmlFree(v);
  return s;
}

// Well-formed (strict libxml2, no recovery), the profile's DOCTYPE, element
// order of uppaal-format.md §1.2, ids unique document-wide (transition ids
// exactly for uppaal5), references resolving within their template, integer
// coordinates on every located element, valid location names, no comments.
inline void expect_valid_uppaal_xml(const std::string& xml, exporters::Profile profile,
                                    const std::string& context) {
  SCOPED_TRACE(context);
  xmlDocPtr doc = xmlReadMemory(xml.data(), static_cast<int>(xml.size()), "export.xml", nullptr,
                                XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
  // Freed on every return, the early ones of failed assertions too (LeakSanitizer).
  const std::unique_ptr<xmlDoc, void (*)(xmlDocPtr)> owner(doc, xmlFreeDoc);
  ASSERT_NE(doc, nullptr) << "libxml2 rejects the export as not well-formed";
  ASSERT_NE(doc->intSubset, nullptr) << "no DOCTYPE";
  const std::string public_id = reinterpret_cast<const char*>(doc->intSubset->ExternalID);
  const std::string system_id = reinterpret_cast<const char*>(doc->intSubset->SystemID);
  switch (profile) {
    case exporters::Profile::uppaal5:
      EXPECT_EQ(public_id, "-//Uppaal Team//DTD Flat System 1.6//EN");
      EXPECT_EQ(system_id, "http://www.it.uu.se/research/group/darts/uppaal/flat-1_6.dtd");
      break;
    case exporters::Profile::uppaal4:
      EXPECT_EQ(public_id, "-//Uppaal Team//DTD Flat System 1.1//EN");
      EXPECT_EQ(system_id, "http://www.it.uu.se/research/group/darts/uppaal/flat-1_2.dtd");
      break;
    case exporters::Profile::tiga017:
      EXPECT_EQ(public_id, "-//Uppaal Team//DTD Flat System 1.1//EN");
      EXPECT_EQ(system_id, "http://www.it.uu.se/research/group/darts/uppaal/flat-1_1.dtd");
      break;
  }
  xmlNodePtr nta = xmlDocGetRootElement(doc);
  ASSERT_EQ(name_of(nta), "nta");
  const std::regex nta_order("^(declaration )?(template )*(lsc )*(instantiation )?system (queries )?$");
  const std::regex template_order(
      "^name (parameter )?(declaration )?(location )*(branchpoint )*init (transition )*$");
  const std::regex location_order("^(name )?(label )*(urgent )?(committed )?$");
  const std::regex transition_order("^source target (label )*(nail )*$");
  const std::regex queries_order("^(option )*(query )*$");
  const std::regex query_order("^formula comment (option )*(expect |result )*$");
  const std::regex integer("^-?[0-9]+$");
  const std::regex identifier("^[A-Za-z_][A-Za-z0-9_$#]*$");
  EXPECT_TRUE(std::regex_match(child_sequence(nta), nta_order)) << child_sequence(nta);

  auto expect_position = [&](xmlNodePtr n, const std::string& where) {
    EXPECT_TRUE(std::regex_match(attribute(n, "x"), integer)) << where << " x=" << attribute(n, "x");
    EXPECT_TRUE(std::regex_match(attribute(n, "y"), integer)) << where << " y=" << attribute(n, "y");
  };
  std::set<std::string> ids;
  for (xmlNodePtr t : element_children(nta)) {
    if (name_of(t) == "queries") {
      EXPECT_TRUE(std::regex_match(child_sequence(t), queries_order)) << child_sequence(t);
      for (xmlNodePtr q : element_children(t))
        if (name_of(q) == "query") {
          EXPECT_TRUE(std::regex_match(child_sequence(q), query_order)) << child_sequence(q);
        }
    }
    if (name_of(t) != "template") continue;
    const std::string seq = child_sequence(t);
    EXPECT_TRUE(std::regex_match(seq, template_order)) << seq;
    std::set<std::string> local_nodes, locations, names;
    for (xmlNodePtr c : element_children(t)) {
      const std::string n = name_of(c);
      if (n == "name") expect_position(c, "template name");
      if (n == "location" || n == "branchpoint") {
        const std::string id = attribute(c, "id");
        EXPECT_TRUE(ids.insert(id).second) << "duplicate id " << id;
        local_nodes.insert(id);
        if (n == "location") locations.insert(id);
        expect_position(c, n + " " + id);
      }
      if (n == "location") {
        EXPECT_TRUE(std::regex_match(child_sequence(c), location_order)) << child_sequence(c);
        for (xmlNodePtr l : element_children(c)) {
          if (name_of(l) == "name" || name_of(l) == "label") expect_position(l, "location " + name_of(l));
          if (name_of(l) == "name") {
            std::string nm = text_of(l);
            EXPECT_TRUE(std::regex_match(nm, identifier)) << "location name " << nm;
            EXPECT_NE(nm, "X");  // reserved in today's UPPAAL
            EXPECT_TRUE(names.insert(nm).second) << "duplicate location name " << nm;
          }
        }
      }
    }
    for (xmlNodePtr c : element_children(t)) {
      const std::string n = name_of(c);
      if (n == "init") {
        EXPECT_TRUE(locations.count(attribute(c, "ref"))) << "init ref " << attribute(c, "ref");
      }
      if (n != "transition") continue;
      EXPECT_TRUE(std::regex_match(child_sequence(c), transition_order)) << child_sequence(c);
      if (profile == exporters::Profile::uppaal5) {
        ASSERT_TRUE(has_attribute(c, "id")) << "uppaal5 transitions need ids";
        EXPECT_TRUE(ids.insert(attribute(c, "id")).second) << "duplicate id " << attribute(c, "id");
      } else {
        EXPECT_FALSE(has_attribute(c, "id")) << "no transition ids before flat-1_5";
      }
      if (has_attribute(c, "controllable")) {
        EXPECT_EQ(attribute(c, "controllable"), "false");
      }
      for (xmlNodePtr l : element_children(c)) {
        const std::string ln = name_of(l);
        if (ln == "source" || ln == "target") {
          EXPECT_TRUE(local_nodes.count(attribute(l, "ref"))) << ln << " ref " << attribute(l, "ref");
        }
        if (ln == "label" || ln == "nail") expect_position(l, "transition " + ln);
      }
    }
  }
  // No comments or processing instructions anywhere in the body.
  std::vector<xmlNodePtr> stack{nta};
  while (!stack.empty()) {
    xmlNodePtr n = stack.back();
    stack.pop_back();
    EXPECT_NE(n->type, XML_COMMENT_NODE);
    EXPECT_NE(n->type, XML_PI_NODE);
    for (xmlNodePtr c = n->children; c; c = c->next) stack.push_back(c);
  }
}

// Same declarations, locations, edges, labels, queries and controllability.
// `renamed` maps location names of `a` to the names the exporter gave them.
inline void expect_same_model(const models::Network& a, const models::Network& b, const std::string& context,
                              const std::map<std::string, std::string>& renamed = {}) {
  SCOPED_TRACE(context);
  EXPECT_EQ(a.declarations.text, b.declarations.text);
  EXPECT_EQ(a.instantiation.text, b.instantiation.text);
  EXPECT_EQ(a.system.text, b.system.text);
  ASSERT_EQ(a.templates.size(), b.templates.size());
  for (std::size_t ti = 0; ti < a.templates.size(); ++ti) {
    const auto& ta = a.templates[ti];
    const auto& tb = b.templates[ti];
    EXPECT_EQ(ta.name.text, tb.name.text);
    EXPECT_EQ(ta.parameters.text, tb.parameters.text);
    EXPECT_EQ(ta.declarations.text, tb.declarations.text);
    ASSERT_EQ(ta.locations.size(), tb.locations.size());
    ASSERT_EQ(ta.branchpoints.size(), tb.branchpoints.size());
    // Ids may change; compare through node indices.
    auto index = [](const models::Template& t, const std::string& id) -> int {
      for (std::size_t i = 0; i < t.locations.size(); ++i)
        if (t.locations[i].id == id) return static_cast<int>(i);
      for (std::size_t i = 0; i < t.branchpoints.size(); ++i)
        if (t.branchpoints[i].id == id) return static_cast<int>(1000000 + i);
      return -1;
    };
    EXPECT_EQ(index(ta, ta.initial), index(tb, tb.initial));
    for (std::size_t li = 0; li < ta.locations.size(); ++li) {
      const auto& la = ta.locations[li];
      const auto& lb = tb.locations[li];
      ASSERT_EQ(la.name.has_value(), lb.name.has_value());
      if (la.name) {
        auto it = renamed.find(la.internal_name);
        EXPECT_EQ(it == renamed.end() ? la.internal_name : it->second, lb.internal_name);
      }
      EXPECT_EQ(la.invariant.text, lb.invariant.text);
      EXPECT_EQ(la.exponential_rate.text, lb.exponential_rate.text);
      EXPECT_EQ(la.comments.text, lb.comments.text);
      EXPECT_EQ(la.urgent, lb.urgent);
      EXPECT_EQ(la.committed, lb.committed);
      EXPECT_EQ(la.color, lb.color);
      ASSERT_EQ(la.other_labels.size(), lb.other_labels.size());
      for (std::size_t k = 0; k < la.other_labels.size(); ++k) {
        EXPECT_EQ(la.other_labels[k].kind, lb.other_labels[k].kind);
        EXPECT_EQ(la.other_labels[k].text.text, lb.other_labels[k].text.text);
      }
      EXPECT_EQ(la.extra_attributes, lb.extra_attributes);
      EXPECT_EQ(la.extra_elements, lb.extra_elements);
      if (la.position) {
        EXPECT_EQ(la.position, lb.position);
      }
    }
    ASSERT_EQ(ta.edges.size(), tb.edges.size());
    for (std::size_t ei = 0; ei < ta.edges.size(); ++ei) {
      const auto& ea = ta.edges[ei];
      const auto& eb = tb.edges[ei];
      EXPECT_EQ(index(ta, ea.source), index(tb, eb.source));
      EXPECT_EQ(index(ta, ea.target), index(tb, eb.target));
      EXPECT_EQ(ea.select.text, eb.select.text);
      EXPECT_EQ(ea.guard.text, eb.guard.text);
      EXPECT_EQ(ea.synchronisation.text, eb.synchronisation.text);
      EXPECT_EQ(ea.assignment.text, eb.assignment.text);
      EXPECT_EQ(ea.probability.text, eb.probability.text);
      EXPECT_EQ(ea.comments.text, eb.comments.text);
      EXPECT_EQ(ea.controllable, eb.controllable);
      EXPECT_EQ(ea.action, eb.action);
      EXPECT_EQ(ea.color, eb.color);
      if (!ea.nails.empty()) {
        EXPECT_EQ(ea.nails, eb.nails);
      }
      EXPECT_EQ(ea.extra_attributes, eb.extra_attributes);
      EXPECT_EQ(ea.extra_elements, eb.extra_elements);
    }
  }
  ASSERT_EQ(a.queries.size(), b.queries.size());
  for (std::size_t qi = 0; qi < a.queries.size(); ++qi) {
    EXPECT_EQ(a.queries[qi].formula.text, b.queries[qi].formula.text);
    EXPECT_EQ(a.queries[qi].comment.text, b.queries[qi].comment.text);
    ASSERT_EQ(a.queries[qi].options.size(), b.queries[qi].options.size());
    for (std::size_t k = 0; k < a.queries[qi].options.size(); ++k) {
      EXPECT_EQ(a.queries[qi].options[k].key, b.queries[qi].options[k].key);
      EXPECT_EQ(a.queries[qi].options[k].value, b.queries[qi].options[k].value);
    }
    EXPECT_EQ(a.queries[qi].extra_elements, b.queries[qi].extra_elements);
  }
  ASSERT_EQ(a.query_options.size(), b.query_options.size());
  for (std::size_t k = 0; k < a.query_options.size(); ++k)
    EXPECT_EQ(a.query_options[k].key, b.query_options[k].key);
  EXPECT_EQ(a.extra_elements, b.extra_elements);
}

}  // namespace gotiga::testing
