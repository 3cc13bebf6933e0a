// models::Network → UPPAAL XML. Written by hand (not through a DOM) so that
// the layout of the file is exactly the GUI's: tab indentation, one element
// per line, text verbatim between the tags, element order of
// uppaal-format.md §1.2, ids unique document-wide.

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "gotiga/exporters/uppaal_xml.hpp"
#include "gotiga/models/file_io.hpp"
#include "gotiga/models/text.hpp"
#include "gotiga/models/uppaal_names.hpp"
#include "layout.hpp"

namespace gotiga::exporters {

using models::Diagnostics;
using models::SourceLocation;

Profile parse_profile(const std::string& name) {
  if (name == "uppaal5") return Profile::uppaal5;
  if (name == "uppaal4") return Profile::uppaal4;
  if (name == "tiga017") return Profile::tiga017;
  throw models::InputError(SourceLocation{},
                           "unknown export profile '" + name + "' (expected uppaal5, uppaal4 or tiga017)");
}

namespace {

bool well_formed_id(const std::string& id) {
  if (id.empty()) return false;
  auto alpha = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; };
  if (!alpha(id[0])) return false;
  for (char c : id)
    if (!(alpha(c) || (c >= '0' && c <= '9') || c == '-' || c == '.')) return false;
  return true;
}

class Writer {
 public:
  Writer(const ExportOptions& options, Diagnostics& diagnostics) : options_(options), diags_(diagnostics) {}

  std::string write(models::Network net) {
    assign_ids(net);
    rename_locations(net);
    for (auto& t : net.templates) detail::complete_layout(t);
    emit(net);
    return std::move(out_);
  }

 private:
  // ---- preparation -----------------------------------------------------------

  [[nodiscard]] bool transition_ids() const { return options_.profile == Profile::uppaal5; }

  // Keeps every well-formed id that is unique in the document (so that an
  // exported file exports to itself); gives the others fresh "idN" names from
  // one counter, in document order, and rewrites the references.
  void assign_ids(models::Network& net) {
    std::set<std::string> used;
    struct Pending {
      std::size_t template_index;
      std::string* slot;
      bool referable;  // location/branchpoint: references must follow
    };
    std::vector<Pending> pending;
    std::vector<std::map<std::string, std::string>> remap(net.templates.size());
    for (std::size_t ti = 0; ti < net.templates.size(); ++ti) {
      auto& t = net.templates[ti];
      auto consider = [&](std::string& id, bool referable) {
        if (well_formed_id(id) && used.insert(id).second) {
          if (referable) remap[ti].emplace(id, id);
        } else {
          pending.push_back({ti, &id, referable});
        }
      };
      for (auto& l : t.locations) consider(l.id, true);
      for (auto& b : t.branchpoints) consider(b.id, true);
      if (transition_ids())
        for (auto& e : t.edges) consider(e.id, false);
    }
    std::size_t counter = 0;
    for (const auto& p : pending) {
      std::string fresh;
      do fresh = "id" + std::to_string(counter++);
      while (used.count(fresh));
      used.insert(fresh);
      if (p.referable) {
        if (!p.slot->empty() && remap[p.template_index].count(*p.slot))
          diags_.warning({}, "id \"" + *p.slot + "\" used twice in template \"" +
                                 net.templates[p.template_index].name.text +
                                 "\"; references go to the first, the second is now \"" + fresh + "\"");
        else
          remap[p.template_index].emplace(*p.slot, fresh);
      }
      *p.slot = fresh;
    }
    for (std::size_t ti = 0; ti < net.templates.size(); ++ti) {
      auto& t = net.templates[ti];
      auto resolve = [&](std::string& ref, const char* what) {
        auto it = remap[ti].find(ref);
        if (it == remap[ti].end()) {
          diags_.error(t.origin, std::string(what) + " \"" + ref + "\" in template \"" + t.name.text +
                                     "\" names no location or branchpoint");
          return;
        }
        ref = it->second;
      };
      resolve(t.initial, "initial location");
      for (auto& e : t.edges) {
        resolve(e.source, "edge source");
        resolve(e.target, "edge target");
      }
      if (!transition_ids())
        for (auto& e : t.edges) e.id.clear();
      for (auto& l : t.locations)
        if (!l.name) l.internal_name = "_" + l.id;
    }
  }

  // Location names must be valid, non-reserved and unique per template.
  void rename_locations(models::Network& net) {
    for (auto& t : net.templates) {
      std::string tname = models::trimmed(t.name.text);
      if (!models::is_uppaal_identifier(tname) || models::is_uppaal_reserved_word(tname))
        diags_.warning(t.name.origin, "template name \"" + tname +
                                          "\" is not a valid UPPAAL identifier; UPPAAL will reject the file "
                                          "(not renamed: the system declaration refers to it)");
      std::set<std::string> taken;
      for (auto& l : t.locations) {
        if (!l.name) continue;
        std::string name = models::trimmed(l.name->text);
        if (models::is_uppaal_identifier(name) && !models::is_uppaal_reserved_word(name) &&
            taken.insert(name).second)
          continue;
        std::string fresh;
        for (char c : name) {
          bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
          fresh += ok ? c : '_';
        }
        if (fresh.empty() || (fresh[0] >= '0' && fresh[0] <= '9')) fresh.insert(fresh.begin(), '_');
        while (models::is_uppaal_reserved_word(fresh) || taken.count(fresh)) fresh += '_';
        taken.insert(fresh);
        diags_.warning(l.name->origin, "location \"" + name + "\" of template \"" + tname +
                                           "\" renamed to \"" + fresh +
                                           "\" (UPPAAL needs a unique, non-reserved identifier); "
                                           "queries that mention it must use the new name");
        l.name->text = fresh;
        l.name->modified = true;
        l.internal_name = fresh;
      }
    }
  }

  // ---- output ----------------------------------------------------------------

  void escape_into(std::string& s, const std::string& text, bool attribute) {
    for (char ch : text) {
      auto c = static_cast<unsigned char>(ch);
      switch (ch) {
        case '&':
          s += "&amp;";
          break;
        case '<':
          s += "&lt;";
          break;
        case '>':
          s += "&gt;";
          break;
        case '\r':
          s += "&#13;";
          break;  // a raw CR would be normalised away on reading
        case '"':
          if (attribute)
            s += "&quot;";
          else
            s += ch;
          break;
        case '\n':
          if (attribute)
            s += "&#10;";
          else
            s += ch;
          break;
        case '\t':
          if (attribute)
            s += "&#9;";
          else
            s += ch;
          break;
        default:
          if (c < 0x20) {
            if (!warned_control_) diags_.warning({}, "control characters cannot be written in XML; dropped");
            warned_control_ = true;
          } else {
            s += ch;
          }
      }
    }
  }

  void indent(int depth) { out_.append(static_cast<std::size_t>(depth), '\t'); }

  void attr(const char* name, const std::string& value) {
    out_ += ' ';
    out_ += name;
    out_ += "=\"";
    escape_into(out_, value, true);
    out_ += '"';
  }
  void attr(const char* name, int value) { attr(name, std::to_string(value)); }
  void position(const std::optional<models::Point>& p) {
    if (!p) return;
    attr("x", p->x);
    attr("y", p->y);
  }
  void extras(const std::vector<models::OpaqueAttribute>& as) {
    for (const auto& a : as) attr(a.name.c_str(), a.value);
  }
  void opaque(int depth, const std::vector<models::OpaqueElement>& es) {
    for (const auto& e : es) {
      indent(depth);
      out_ += e.xml;
      out_ += '\n';
    }
  }

  // <tag x y>text</tag>, or <tag/> when `empty_as_tag` and the text is empty.
  void text_element(int depth, const char* tag, const models::Text& t, bool with_position,
                    const char* kind = nullptr, bool empty_as_tag = false) {
    indent(depth);
    out_ += '<';
    out_ += tag;
    if (kind) attr("kind", kind);
    if (with_position) position(t.position);
    if (empty_as_tag && t.text.empty()) {
      out_ += "/>\n";
      return;
    }
    out_ += '>';
    escape_into(out_, t.text, false);
    out_ += "</";
    out_ += tag;
    out_ += ">\n";
  }

  void label(int depth, const char* kind, const models::Text& t) {
    if (t.empty()) return;
    text_element(depth, "label", t, true, kind);
  }

  void emit(const models::Network& net) {
    out_ += "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n";
    switch (options_.profile) {
      case Profile::uppaal5:
        out_ +=
            "<!DOCTYPE nta PUBLIC '-//Uppaal Team//DTD Flat System 1.6//EN' "
            "'http://www.it.uu.se/research/group/darts/uppaal/flat-1_6.dtd'>\n";
        break;
      case Profile::uppaal4:
        out_ +=
            "<!DOCTYPE nta PUBLIC '-//Uppaal Team//DTD Flat System 1.1//EN' "
            "'http://www.it.uu.se/research/group/darts/uppaal/flat-1_2.dtd'>\n";
        break;
      case Profile::tiga017:
        out_ +=
            "<!DOCTYPE nta PUBLIC '-//Uppaal Team//DTD Flat System 1.1//EN' "
            "'http://www.it.uu.se/research/group/darts/uppaal/flat-1_1.dtd'>\n";
        break;
    }
    out_ += "<nta";
    extras(net.extra_attributes);
    out_ += ">\n";
    text_element(1, "declaration", net.declarations, false);
    for (const auto& t : net.templates) emit_template(t);
    opaque(1, net.extra_elements);  // <lsc> and unknown elements: after the templates
    if (!net.instantiation.empty()) text_element(1, "instantiation", net.instantiation, false);
    text_element(1, "system", net.system, false);
    if (net.had_queries_element || !net.queries.empty() || !net.query_options.empty()) {
      indent(1);
      out_ += "<queries>\n";
      for (const auto& o : net.query_options) option(2, o);
      for (const auto& q : net.queries) {
        indent(2);
        out_ += "<query>\n";
        text_element(3, "formula", q.formula, false, nullptr, true);
        text_element(3, "comment", q.comment, false, nullptr, true);
        for (const auto& o : q.options) option(3, o);
        opaque(3, q.extra_elements);
        indent(2);
        out_ += "</query>\n";
      }
      indent(1);
      out_ += "</queries>\n";
    }
    out_ += "</nta>\n";
  }

  void option(int depth, const models::QueryOption& o) {
    indent(depth);
    out_ += "<option";
    attr("key", o.key);
    attr("value", o.value);
    out_ += "/>\n";
  }

  void emit_template(const models::Template& t) {
    indent(1);
    out_ += "<template";
    extras(t.extra_attributes);
    out_ += ">\n";
    text_element(2, "name", t.name, true);
    if (!t.parameters.empty()) text_element(2, "parameter", t.parameters, true);
    if (!t.declarations.empty()) text_element(2, "declaration", t.declarations, false);
    for (const auto& l : t.locations) emit_location(l);
    for (const auto& b : t.branchpoints) {
      indent(2);
      out_ += "<branchpoint";
      attr("id", b.id);
      position(b.position);
      out_ += "/>\n";
    }
    indent(2);
    out_ += "<init";
    attr("ref", t.initial);
    out_ += "/>\n";
    for (const auto& e : t.edges) emit_edge(e);
    opaque(2, t.extra_elements);
    indent(1);
    out_ += "</template>\n";
  }

  void emit_location(const models::Location& l) {
    indent(2);
    out_ += "<location";
    attr("id", l.id);
    position(l.position);
    if (!l.color.empty()) attr("color", l.color);
    extras(l.extra_attributes);
    out_ += ">\n";
    if (l.name) text_element(3, "name", *l.name, true);
    label(3, "invariant", l.invariant);
    label(3, "exponentialrate", l.exponential_rate);
    for (const auto& x : l.other_labels) label(3, x.kind.c_str(), x.text);
    if (!l.comment.empty()) {
      models::Text c = l.comments;
      if (!c.text.empty()) c.text += "\n";
      c.text += l.comment;
      label(3, "comments", c);
    } else {
      label(3, "comments", l.comments);
    }
    if (l.urgent) {
      indent(3);
      out_ += "<urgent/>\n";
    }
    if (l.committed) {
      indent(3);
      out_ += "<committed/>\n";
    }
    opaque(3, l.extra_elements);
    indent(2);
    out_ += "</location>\n";
  }

  void emit_edge(const models::Edge& e) {
    indent(2);
    out_ += "<transition";
    if (!e.id.empty()) attr("id", e.id);
    if (!e.controllable) attr("controllable", "false");
    if (e.action) attr("action", *e.action);
    if (!e.color.empty()) attr("color", e.color);
    extras(e.extra_attributes);
    out_ += ">\n";
    indent(3);
    out_ += "<source";
    attr("ref", e.source);
    out_ += "/>\n";
    indent(3);
    out_ += "<target";
    attr("ref", e.target);
    out_ += "/>\n";
    label(3, "select", e.select);
    label(3, "guard", e.guard);
    label(3, "synchronisation", e.synchronisation);
    label(3, "assignment", e.assignment);
    label(3, "probability", e.probability);
    for (const auto& x : e.other_labels) label(3, x.kind.c_str(), x.text);
    label(3, "comments", e.comments);
    for (const auto& n : e.nails) {
      indent(3);
      out_ += "<nail";
      attr("x", n.x);
      attr("y", n.y);
      out_ += "/>\n";
    }
    opaque(3, e.extra_elements);
    indent(2);
    out_ += "</transition>\n";
  }

  const ExportOptions& options_;
  Diagnostics& diags_;
  std::string out_;
  bool warned_control_ = false;
};

}  // namespace

std::string to_uppaal_xml(const models::Network& network, const ExportOptions& options,
                          Diagnostics& diagnostics) {
  return Writer(options, diagnostics).write(network);
}

void write_uppaal_xml(const std::string& path, const models::Network& network, const ExportOptions& options,
                      Diagnostics& diagnostics) {
  Diagnostics local;
  std::string xml = to_uppaal_xml(network, options, local);
  diagnostics.merge(local);
  local.throw_if_errors();  // nothing is written for a model that cannot be exported
  std::vector<models::OutputFile> files{{path, std::move(xml)}};
  const std::string query_path = query_file_beside(path, options.profile);
  if (!query_path.empty()) files.push_back({query_path, to_query_file(network)});
  models::write_files_atomically(files);  // both or neither
}

std::string query_file_beside(const std::string& path, Profile profile) {
  if (profile != Profile::tiga017) return {};
  return std::filesystem::path(path).replace_extension(".q").string();
}

}  // namespace gotiga::exporters
