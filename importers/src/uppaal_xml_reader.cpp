// UPPAAL XML → models::Network. The reader mirrors libutap's sequential
// reader: children must come in the order of uppaal-format.md §1.2, and a file
// libutap would reject is rejected here with a clear message. Unlike libutap it
// gathers every text node of an element and keeps what it does not interpret.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <pugixml.hpp>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "gotiga/importers/uppaal_xml.hpp"
#include "gotiga/models/file_io.hpp"
#include "gotiga/models/nesting.hpp"
#include "gotiga/models/spelling.hpp"
#include "gotiga/models/uppaal_names.hpp"

namespace gotiga::importers {

using models::Diagnostics;
using models::SourceLocation;

namespace {

// Offsets into the buffer → 1-based line and (byte) column.
class LineIndex {
 public:
  LineIndex(std::string_view text, std::string file) : file_(std::move(file)) {
    starts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') starts_.push_back(i + 1);
  }
  [[nodiscard]] SourceLocation at(std::ptrdiff_t offset, std::string element = {}) const {
    SourceLocation where{file_, 0, 0, std::move(element)};
    if (offset < 0) return where;
    auto off = static_cast<std::size_t>(offset);
    auto it = std::upper_bound(starts_.begin(), starts_.end(), off);
    std::size_t line = static_cast<std::size_t>(it - starts_.begin());
    where.line = static_cast<int>(line);
    where.column = static_cast<int>(off - starts_[line - 1] + 1);
    return where;
  }
  [[nodiscard]] const std::string& file() const { return file_.str(); }

 private:
  models::SharedString file_;  // one buffer for the file name of every position
  std::vector<std::size_t> starts_;
};

bool is_blank(std::string_view s) {
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; });
}

std::string trimmed(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\n' || s[b] == '\r')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\n' || s[e - 1] == '\r')) --e;
  return std::string(s.substr(b, e - b));
}

// The first invalid UTF-8 byte, or npos. Overlong forms and surrogates count as invalid.
std::size_t first_invalid_utf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t len = 0;
    unsigned min = 0;
    unsigned cp = 0;
    if ((c & 0xE0) == 0xC0) {
      len = 2, min = 0x80, cp = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      len = 3, min = 0x800, cp = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      len = 4, min = 0x10000, cp = c & 0x07;
    } else {
      return i;
    }
    if (i + len > s.size()) return i;
    for (std::size_t k = 1; k < len; ++k) {
      auto d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xC0) != 0x80) return i;
      cp = (cp << 6) | (d & 0x3F);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return i;
    i += len;
  }
  return std::string_view::npos;
}

// One permitted child of an element, in document order.
struct ChildRule {
  std::string_view name;
  bool repeatable;
};

std::string expected_order(const std::vector<ChildRule>& rules) {
  std::string s;
  for (const auto& r : rules) {
    if (!s.empty()) s += ", ";
    s.append("<").append(r.name).append(">");
    if (r.repeatable) s += "*";
  }
  return s;
}

class Reader {
 public:
  Reader(std::string_view text, const std::string& file, Diagnostics& diagnostics)
      : text_(text), lines_(text, file), diags_(diagnostics) {}

  models::Network read() {
    models::Network network;
    network.source_file = lines_.file();
    if (auto bad = first_invalid_utf8(text_); bad != std::string_view::npos) {
      std::ostringstream msg;
      msg << "input is not valid UTF-8 (byte 0x" << std::hex
          << static_cast<int>(static_cast<unsigned char>(text_[bad])) << "); UPPAAL files must be UTF-8";
      diags_.error(lines_.at(static_cast<std::ptrdiff_t>(bad)), msg.str());
      return network;
    }
    unsigned options = pugi::parse_full | pugi::parse_ws_pcdata;
    pugi::xml_parse_result result =
        doc_.load_buffer(text_.data(), text_.size(), options, pugi::encoding_utf8);
    if (!result) {
      diags_.error(lines_.at(result.offset), std::string("malformed XML: ") + result.description());
      return network;
    }

    if (!nesting_allowed() || !characters_allowed(doc_)) return network;

    pugi::xml_node root;
    for (pugi::xml_node n = doc_.first_child(); n; n = n.next_sibling()) {
      switch (n.type()) {
        case pugi::node_doctype:
          network.doctype = n.value();
          break;
        case pugi::node_element:
          if (root) {
            diags_.error(where(n, "/" + std::string(n.name())),
                         "malformed XML: more than one root element (expected a single <nta>)");
            return network;
          }
          root = n;
          break;
        case pugi::node_pcdata:
        case pugi::node_cdata:
          if (!is_blank(n.value())) {
            diags_.error(where(n, "/"), "malformed XML: text outside the root element");
            return network;
          }
          break;
        default:
          break;
      }
    }
    if (!root) {
      diags_.error(lines_.at(0), "malformed XML: no root element (expected <nta>)");
      return network;
    }
    network.format = format_of(network.doctype);
    std::string root_name = root.name();
    std::string root_path = "/" + root_name;
    if (root_name != "nta" && root_name != "project") {
      diags_.error(where(root, root_path), "expected the root element <nta>, found <" + root_name + ">");
      return network;
    }
    if (root_name == "project") diags_.note(where(root, root_path), "root element <project> read as <nta>");
    read_nta(root, root_path, network);
    return network;
  }

 private:
  // ---- helpers ---------------------------------------------------------------

  static std::size_t forbidden_control(std::string_view s) {
    for (std::size_t i = 0; i < s.size(); ++i) {
      auto c = static_cast<unsigned char>(s[i]);
      if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') return i;
    }
    return std::string_view::npos;
  }

  // Elements nested deeper than models::max_nesting_depth are an error at the
  // first such element (UPPAAL files are about six levels deep, and the walkers
  // below recurse once per level). Walks the tree without recursion.
  bool nesting_allowed() {
    int depth = 1;
    for (pugi::xml_node n = doc_.first_child(); n;) {
      if (n.type() == pugi::node_element && depth > models::max_nesting_depth) {
        diags_.error(where(n, "/" + std::string(doc_.document_element().name()) + "/.../" + n.name()),
                     "malformed model: " + models::nesting_too_deep_message("nested XML elements"));
        return false;
      }
      if (n.first_child()) {
        n = n.first_child();
        ++depth;
        continue;
      }
      while (n && !n.next_sibling()) {
        n = n.parent();
        --depth;
      }
      if (n) n = n.next_sibling();
    }
    return true;
  }

  // XML 1.0 forbids C0 control characters (raw or as &#N; references) and
  // names that do not start with a letter, '_' or ':'. pugixml accepts both;
  // libxml2 (and so UPPAAL) does not, and they could not be written back.
  bool characters_allowed(const pugi::xml_node& node, const std::string& path = {}) {
    auto name_ok = [](std::string_view n) {
      if (n.empty()) return false;
      auto c0 = static_cast<unsigned char>(n[0]);
      if (!(std::isalpha(c0) || c0 == '_' || c0 == ':' || c0 >= 0x80)) return false;
      return std::all_of(n.begin(), n.end(), [](char ch) {
        auto c = static_cast<unsigned char>(ch);
        return std::isalnum(c) || c == '_' || c == ':' || c == '.' || c == '-' || c >= 0x80;
      });
    };
    std::map<std::string, int> counts;
    std::string child;
    auto bad = [&](const pugi::xml_node& at, const std::string& what) {
      diags_.error(where(at, at.type() == pugi::node_element ? child : path), "malformed XML: " + what);
      return false;
    };
    for (pugi::xml_node n = node.first_child(); n; n = n.next_sibling()) {
      if (n.type() == pugi::node_element) {
        child = path + "/" + n.name() + "[" + std::to_string(++counts[n.name()]) + "]";
        if (!name_ok(n.name())) return bad(n, "invalid element name \"" + std::string(n.name()) + "\"");
        for (pugi::xml_attribute a = n.first_attribute(); a; a = a.next_attribute()) {
          if (!name_ok(a.name())) return bad(n, "invalid attribute name \"" + std::string(a.name()) + "\"");
          if (forbidden_control(a.value()) != std::string_view::npos)
            return bad(n,
                       "control character in attribute " + std::string(a.name()) + " (not allowed in XML)");
        }
        if (!characters_allowed(n, child)) return false;
      } else if (forbidden_control(n.value()) != std::string_view::npos) {
        return bad(n, "control character in text (not allowed in XML)");
      }
    }
    return true;
  }

  SourceLocation where(const pugi::xml_node& n, std::string path) const {
    std::ptrdiff_t off = n.offset_debug();
    // For elements pugixml points at the name; report the '<'.
    if (n.type() == pugi::node_element && off > 0) --off;
    return lines_.at(off, std::move(path));
  }

  static models::FormatVersion format_of(const std::string& doctype) {
    if (doctype.empty()) return models::FormatVersion::unknown;
    // The system URL decides (UPPAAL 4.1 writes public id 1.1 with flat-1_2.dtd).
    static const std::pair<const char*, models::FormatVersion> urls[] = {
        {"flat-1_0", models::FormatVersion::flat_1_0},
        {"flat-1_1", models::FormatVersion::flat_1_1},
        {"flat-1_2", models::FormatVersion::flat_1_2},
        {"flat-1_5", models::FormatVersion::flat_1_5},
        {"flat-1_6", models::FormatVersion::flat_1_6}};
    for (const auto& [key, version] : urls)
      if (doctype.find(key) != std::string::npos) return version;
    static const std::pair<const char*, models::FormatVersion> ids[] = {
        {"Flat System 1.0", models::FormatVersion::flat_1_0},
        {"Flat System 1.1", models::FormatVersion::flat_1_1},
        {"Flat System 1.2", models::FormatVersion::flat_1_2},
        {"Flat System 1.5", models::FormatVersion::flat_1_5},
        {"Flat System 1.6", models::FormatVersion::flat_1_6}};
    for (const auto& [key, version] : ids)
      if (doctype.find(key) != std::string::npos) return version;
    return models::FormatVersion::unknown;
  }

  static std::string outer_xml(const pugi::xml_node& n) {
    std::ostringstream out;
    n.print(out, "", pugi::format_raw | pugi::format_no_declaration);
    // pugixml writes a CR in text raw, and reading normalises it to LF; a
    // CR can only come from "&#13;" here (line ends are normalised), so
    // write it back as that.
    std::string xml = out.str();
    std::string result;
    result.reserve(xml.size());
    for (char c : xml) {
      if (c == '\r')
        result += "&#13;";
      else
        result += c;
    }
    return result;
  }

  // Child path: repeatable elements get their 1-based index among same-named
  // siblings, labels their kind.
  static std::string child_path(const std::string& parent, const pugi::xml_node& child, int index) {
    std::string name = child.name();
    if (name == "label") return parent + "/label[" + std::string(child.attribute("kind").value()) + "]";
    if (index > 0) return parent + "/" + name + "[" + std::to_string(index) + "]";
    return parent + "/" + name;
  }

  std::optional<int> coordinate(const pugi::xml_node& n, const char* attr, const std::string& path) {
    pugi::xml_attribute a = n.attribute(attr);
    if (!a) return std::nullopt;
    std::string v = trimmed(a.value());
    char* end = nullptr;
    errno = 0;
    long value = std::strtol(v.c_str(), &end, 10);
    if (!v.empty() && end && *end == '\0' && errno == 0 && value >= -1000000000L && value <= 1000000000L)
      return static_cast<int>(value);
    double d = std::strtod(v.c_str(), &end);
    if (!v.empty() && end && *end == '\0' && std::isfinite(d) && std::fabs(d) <= 1e9) {
      diags_.warning(where(n, path),
                     std::string("coordinate ") + attr + "=\"" + v + "\" is not an integer; rounded");
      return static_cast<int>(std::lround(d));
    }
    diags_.warning(where(n, path),
                   std::string("coordinate ") + attr + "=\"" + v + "\" is not a number; ignored");
    return std::nullopt;
  }

  std::optional<models::Point> position(const pugi::xml_node& n, const std::string& path) {
    auto x = coordinate(n, "x", path);
    auto y = coordinate(n, "y", path);
    if (x && y) return models::Point{*x, *y};
    if (x || y) diags_.warning(where(n, path), "element has only one of x/y; position ignored");
    return std::nullopt;
  }

  // Every text node of `n` in order (libutap reads only the first, see §1.2).
  models::Text text_of(const pugi::xml_node& n, const std::string& path) {
    models::Text t;
    t.position = position(n, path);
    bool have_origin = false;
    bool split = false;
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling()) {
      switch (c.type()) {
        case pugi::node_pcdata:
        case pugi::node_cdata:
          if (!have_origin) {
            t.origin = where(c, path);
            have_origin = true;
          }
          t.text += c.value();
          break;
        case pugi::node_comment:
        case pugi::node_pi:
          split = true;
          break;
        case pugi::node_element:
          diags_.warning(where(c, path + "/" + c.name()),
                         "element <" + std::string(c.name()) + "> inside text of <" + n.name() + "> ignored");
          break;
        default:
          break;
      }
    }
    if (!have_origin) t.origin = where(n, path);
    if (split)
      diags_.warning(where(n, path), "XML comment or processing instruction inside the text of <" +
                                         std::string(n.name()) +
                                         ">: UPPAAL reads only the text before it; gotiga reads all of it");
    return t;
  }

  void warn_stray_text(const pugi::xml_node& n, const std::string& path) {
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling()) {
      if ((c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) && !is_blank(c.value()))
        diags_.warning(where(c, path), "text directly inside <" + std::string(n.name()) + "> ignored");
    }
  }

  void register_id(const std::string& id, const SourceLocation& at) {
    auto [it, inserted] = ids_.emplace(id, at);
    if (!inserted)
      diags_.error(at, "duplicate id \"" + id +
                           "\" (ids must be unique in the whole document; first used at " +
                           it->second.to_string() +
                           (it->second.element.empty() ? "" : " " + it->second.element) + ")");
  }

  // Walks the element children of `parent`, checking them against `rules` in
  // order and calling `handle(child, rule index, path)` for each known one.
  // Unknown elements go to `unknown(child, path)`.
  template <class Handle, class Unknown>
  void walk_children(const pugi::xml_node& parent, const std::string& parent_path,
                     const std::vector<ChildRule>& rules, Handle handle, Unknown unknown) {
    std::size_t position_in_order = 0;
    std::vector<int> seen(rules.size(), 0);
    std::map<std::string, int> name_counts;
    bool order_broken = false;
    for (pugi::xml_node c = parent.first_child(); c; c = c.next_sibling()) {
      if (c.type() != pugi::node_element) continue;
      std::string name = c.name();
      auto rule =
          std::find_if(rules.begin(), rules.end(), [&](const ChildRule& r) { return r.name == name; });
      int index = 0;
      if (rule != rules.end() && rule->repeatable) index = ++name_counts[name];
      std::string path = child_path(parent_path, c, index);
      if (rule == rules.end()) {
        warn_if_misspelt(c, path, rules);
        unknown(c, path);
        continue;
      }
      auto r = static_cast<std::size_t>(rule - rules.begin());
      if (!order_broken) {
        if (r < position_in_order) {
          diags_.error(where(c, path), "element <" + name + "> is out of order in <" + parent.name() +
                                           ">: UPPAAL expects its children in the order " +
                                           expected_order(rules));
          order_broken = true;
        } else if (seen[r] > 0 && !rule->repeatable) {
          diags_.error(where(c, path), "element <" + name + "> appears twice in <" + parent.name() + ">");
          order_broken = true;
        }
      }
      position_in_order = std::max(position_in_order, r);
      ++seen[r];
      handle(c, r, path);
    }
  }

  void unknown_element(const pugi::xml_node& c, const std::string& path,
                       std::vector<models::OpaqueElement>& keep) {
    diags_.note(where(c, path),
                "unknown element <" + std::string(c.name()) + "> kept for round trip, not interpreted");
    keep.push_back({outer_xml(c)});
  }

  // An unknown element that is a near miss of a known one (<transiton>) is
  // probably meant as it: a warning, since kept-but-unread it changes the model.
  void warn_if_misspelt(const pugi::xml_node& c, const std::string& path,
                        const std::vector<ChildRule>& rules) {
    std::vector<std::string_view> known;
    for (const ChildRule& r : rules) known.push_back(r.name);
    if (auto meant = models::closest_name(c.name(), known))
      diags_.warning(where(c, path), "unknown element <" + std::string(c.name()) + "> in <" +
                                         c.parent().name() + ">: did you mean <" + *meant +
                                         ">? It is not interpreted (kept for round trip)");
  }

  // Unknown attributes are kept for round trip; a near miss of a known one
  // (controlable="false") is warned about, as the known one's default applies.
  std::vector<models::OpaqueAttribute> other_attributes(const pugi::xml_node& n, const std::string& path,
                                                        std::initializer_list<std::string_view> known) {
    std::vector<models::OpaqueAttribute> result;
    for (pugi::xml_attribute a = n.first_attribute(); a; a = a.next_attribute()) {
      std::string_view name = a.name();
      if (std::find(known.begin(), known.end(), name) != known.end()) continue;
      result.push_back({a.name(), a.value()});
      if (auto meant = models::closest_name(name, known))
        diags_.warning(where(n, path), "unknown attribute " + std::string(name) + "=\"" + a.value() +
                                           "\" on <" + n.name() + ">: did you mean " + *meant +
                                           "? It is not interpreted (kept for round trip)");
    }
    return result;
  }

  // ---- elements --------------------------------------------------------------

  void read_nta(const pugi::xml_node& nta, const std::string& path, models::Network& network) {
    static const std::vector<ChildRule> rules = {
        {"imports", false},       {"declaration", false}, {"template", true}, {"lsc", true},
        {"instantiation", false}, {"system", false},      {"queries", false}};
    network.extra_attributes = other_attributes(nta, path, {});
    warn_stray_text(nta, path);
    bool have_system = false;
    walk_children(
        nta, path, rules,
        [&](const pugi::xml_node& c, std::size_t rule, const std::string& p) {
          switch (rule) {
            case 0:
              diags_.error(where(c, p),
                           "<imports> is not supported by UPPAAL (libutap fails on it); remove it");
              break;
            case 1:
              network.declarations = text_of(c, p);
              break;
            case 2:
              network.templates.push_back(read_template(c, p));
              break;
            case 3:
              diags_.note(where(c, p), "live sequence chart <lsc> kept for round trip, not analysed");
              network.extra_elements.push_back({outer_xml(c)});
              break;
            case 4:
              network.instantiation = text_of(c, p);
              break;
            case 5:
              network.system = text_of(c, p);
              have_system = true;
              break;
            case 6:
              network.had_queries_element = true;
              read_queries(c, p, network);
              break;
          }
        },
        [&](const pugi::xml_node& c, const std::string& p) {
          unknown_element(c, p, network.extra_elements);
        });
    if (!have_system) diags_.error(where(nta, path), "missing <system> element (UPPAAL requires one)");

    std::set<std::string> template_names;
    for (const auto& t : network.templates) {
      std::string name = trimmed(t.name.text);
      if (name.empty()) continue;
      if (!template_names.insert(name).second)
        diags_.error(t.name.origin, "duplicate template name \"" + name + "\"");
    }
  }

  void read_queries(const pugi::xml_node& queries, const std::string& path, models::Network& network) {
    static const std::vector<ChildRule> rules = {{"option", true}, {"query", true}};
    warn_stray_text(queries, path);
    walk_children(
        queries, path, rules,
        [&](const pugi::xml_node& c, std::size_t rule, const std::string& p) {
          if (rule == 0)
            network.query_options.push_back({c.attribute("key").value(), c.attribute("value").value()});
          else
            network.queries.push_back(read_query(c, p));
        },
        [&](const pugi::xml_node& c, const std::string& p) {
          unknown_element(c, p, network.extra_elements);
        });
  }

  models::Query read_query(const pugi::xml_node& query, const std::string& path) {
    models::Query q;
    q.origin = where(query, path);
    q.formula.origin = q.origin;
    q.comment.origin = q.origin;
    warn_stray_text(query, path);
    // formula? comment? then options and kept elements (<expect>, <result>, ...).
    static const std::vector<ChildRule> rules = {{"formula", false}, {"comment", false}, {"option", true}};
    walk_children(
        query, path, rules,
        [&](const pugi::xml_node& c, std::size_t rule, const std::string& p) {
          if (rule == 0)
            q.formula = text_of(c, p);
          else if (rule == 1)
            q.comment = text_of(c, p);
          else
            q.options.push_back({c.attribute("key").value(), c.attribute("value").value()});
        },
        [&](const pugi::xml_node& c, const std::string&) {
          // <expect>, <result> are known and kept silently; anything else is noted.
          std::string name = c.name();
          if (name != "expect" && name != "result")
            diags_.note(where(c, path + "/" + name),
                        "unknown element <" + name + "> in <query> kept for round trip, not interpreted");
          q.extra_elements.push_back({outer_xml(c)});
        });
    return q;
  }

  models::Template read_template(const pugi::xml_node& tpl, const std::string& path) {
    static const std::vector<ChildRule> rules = {
        {"name", false},       {"parameter", false}, {"declaration", false}, {"location", true},
        {"branchpoint", true}, {"init", false},      {"transition", true}};
    models::Template t;
    t.origin = where(tpl, path);
    t.name.origin = t.origin;
    t.extra_attributes = other_attributes(tpl, path, {});
    warn_stray_text(tpl, path);
    bool have_name = false;
    bool have_init = false;
    SourceLocation init_where;
    std::vector<std::pair<SourceLocation, SourceLocation>> ref_where;  // <source>, <target> of each edge
    // Exact capacities: a template may have millions of locations, and growing
    // the vectors would briefly hold them one and a half times.
    std::size_t location_count = 0, transition_count = 0;
    for (pugi::xml_node c = tpl.first_child(); c; c = c.next_sibling()) {
      location_count += std::string_view(c.name()) == "location" ? 1 : 0;
      transition_count += std::string_view(c.name()) == "transition" ? 1 : 0;
    }
    t.locations.reserve(location_count);
    t.edges.reserve(transition_count);
    ref_where.reserve(transition_count);
    walk_children(
        tpl, path, rules,
        [&](const pugi::xml_node& c, std::size_t rule, const std::string& p) {
          switch (rule) {
            case 0:
              t.name = text_of(c, p);
              have_name = true;
              break;
            case 1:
              t.parameters = text_of(c, p);
              break;
            case 2:
              t.declarations = text_of(c, p);
              break;
            case 3:
              t.locations.push_back(read_location(c, p));
              break;
            case 4:
              t.branchpoints.push_back(read_branchpoint(c, p));
              break;
            case 5:
              have_init = true;
              init_where = where(c, p);
              t.initial = c.attribute("ref").value();
              if (!c.attribute("ref")) diags_.error(init_where, "<init> has no ref attribute");
              break;
            case 6:
              ref_where.emplace_back();
              t.edges.push_back(read_transition(c, p, ref_where.back().first, ref_where.back().second));
              break;
          }
        },
        [&](const pugi::xml_node& c, const std::string& p) { unknown_element(c, p, t.extra_elements); });

    std::string tname = trimmed(t.name.text);
    if (!have_name || tname.empty()) {
      diags_.error(t.origin, "template has no <name>");
    } else if (!models::is_uppaal_identifier(tname)) {
      diags_.error(t.name.origin, "template name \"" + tname + "\" is not a valid identifier");
    } else if (models::is_uppaal_reserved_word(tname)) {
      diags_.warning(t.name.origin, "template name \"" + tname +
                                        "\" is a reserved word of today's UPPAAL; accepted as in old files");
    }

    // Location names unique within the template.
    std::map<std::string, const models::Location*> by_name;
    for (const auto& l : t.locations) {
      auto [it, inserted] = by_name.emplace(l.internal_name, &l);
      if (!inserted)
        diags_.error(l.name ? l.name->origin : l.origin,
                     "duplicate location name \"" + l.internal_name + "\" in template \"" + tname + "\"");
    }
    // References resolve within this template.
    std::set<std::string> node_ids;
    for (const auto& l : t.locations) node_ids.insert(l.id);
    for (const auto& b : t.branchpoints) node_ids.insert(b.id);
    auto elsewhere = [&](const std::string& id) -> std::string {
      auto it = ids_.find(id);
      if (it == ids_.end()) return "";
      return " (that id belongs to " + it->second.element + ")";
    };
    if (!have_init) {
      diags_.error(t.origin, "template \"" + tname + "\" has no <init> (initial location)");
    } else if (!t.initial.empty() && !t.find_location_by_id(t.initial)) {
      diags_.error(init_where, "<init ref=\"" + t.initial + "\"> does not name a location of template \"" +
                                   tname + "\"" + elsewhere(t.initial));
    }
    for (std::size_t i = 0; i < t.edges.size(); ++i) {
      const auto& e = t.edges[i];
      for (const auto* end : {&e.source, &e.target}) {
        const bool is_source = end == &e.source;
        if (end->empty()) continue;  // reported when read
        if (!node_ids.count(*end)) {
          const SourceLocation& at = is_source ? ref_where[i].first : ref_where[i].second;
          diags_.error(at, std::string("<") + (is_source ? "source" : "target") + " ref=\"" + *end +
                               "\"> does not name a location or branchpoint of template \"" + tname + "\"" +
                               elsewhere(*end));
        }
      }
    }
    return t;
  }

  models::Location read_location(const pugi::xml_node& loc, const std::string& path) {
    static const std::vector<ChildRule> rules = {
        {"name", false}, {"label", true}, {"urgent", false}, {"committed", false}};
    models::Location l;
    l.origin = where(loc, path);
    pugi::xml_attribute id = loc.attribute("id");
    l.id = id.value();
    if (!id || l.id.empty())
      diags_.error(l.origin, "<location> has no id attribute");
    else
      register_id(l.id, l.origin);
    l.position = position(loc, path);
    l.color = loc.attribute("color").value();
    l.extra_attributes = other_attributes(loc, path, {"id", "x", "y", "color"});
    // Absent labels keep an empty origin: copying the element's location into
    // each of them would dominate the import time of large models.
    std::set<std::string> seen;
    warn_stray_text(loc, path);
    walk_children(
        loc, path, rules,
        [&](const pugi::xml_node& c, std::size_t rule, const std::string& p) {
          switch (rule) {
            case 0:
              l.name = text_of(c, p);
              break;
            case 1: {
              std::string kind = c.attribute("kind").value();
              models::Text text = text_of(c, p);
              if (kind == "invariant")
                set_label(seen, l.invariant, std::move(text), kind, c, p);
              else if (kind == "exponentialrate")
                set_label(seen, l.exponential_rate, std::move(text), kind, c, p);
              else if (kind == "comments")
                set_label(seen, l.comments, std::move(text), kind, c, p);
              else
                l.other_labels.push_back(extra_label(kind, std::move(text), c, p, true));
              break;
            }
            case 2:
              l.urgent = true;
              break;
            case 3:
              l.committed = true;
              break;
          }
        },
        [&](const pugi::xml_node& c, const std::string& p) { unknown_element(c, p, l.extra_elements); });
    if (l.urgent && l.committed) diags_.error(l.origin, "a location cannot be both urgent and committed");
    // Reserved words (e.g. "X", new in UPPAAL 4.1+) are accepted as old files have them; the
    // declaration checker warns about them and the exporter renames them.
    if (l.name) {
      std::string name = trimmed(l.name->text);
      if (name.empty()) {
        l.name.reset();  // an empty <name/> is an anonymous location
      } else if (!models::is_uppaal_identifier(name)) {
        diags_.error(l.name->origin, "location name \"" + name + "\" is not a valid identifier");
      }
      if (l.name) l.internal_name = name;
    }
    if (!l.name) l.internal_name = "_" + l.id;  // as libutap names anonymous locations
    return l;
  }

  models::Branchpoint read_branchpoint(const pugi::xml_node& bp, const std::string& path) {
    models::Branchpoint b;
    b.origin = where(bp, path);
    b.id = bp.attribute("id").value();
    if (b.id.empty())
      diags_.error(b.origin, "<branchpoint> has no id attribute");
    else
      register_id(b.id, b.origin);
    b.position = position(bp, path);
    for (pugi::xml_node c = bp.first_child(); c; c = c.next_sibling())
      if (c.type() == pugi::node_element)
        diags_.warning(where(c, path + "/" + c.name()),
                       "element <" + std::string(c.name()) + "> inside <branchpoint> ignored");
    return b;
  }

  void set_label(std::set<std::string>& seen, models::Text& slot, models::Text text, const std::string& kind,
                 const pugi::xml_node& c, const std::string& path) {
    if (!seen.insert(kind).second) {
      diags_.error(where(c, path), "second label of kind \"" + kind + "\" on the same element");
      return;
    }
    slot = std::move(text);
  }

  models::ExtraLabel extra_label(const std::string& kind, models::Text text, const pugi::xml_node& c,
                                 const std::string& path, bool on_location) {
    if (!c.attribute("kind")) {
      diags_.error(where(c, path), "<label> has no kind attribute");
    } else {
      static const std::set<std::string> known_location = {"testcodeEnter", "testcodeExit"};
      static const std::set<std::string> known_edge = {"testcode"};
      const auto& known = on_location ? known_location : known_edge;
      if (!known.count(kind))
        diags_.note(where(c, path),
                    "unknown label kind \"" + kind + "\" kept for round trip, not interpreted");
    }
    return {kind, std::move(text)};
  }

  models::Edge read_transition(const pugi::xml_node& tr, const std::string& path,
                               SourceLocation& source_where, SourceLocation& target_where) {
    static const std::vector<ChildRule> rules = {
        {"source", false}, {"target", false}, {"label", true}, {"nail", true}};
    models::Edge e;
    e.origin = where(tr, path);
    e.id = tr.attribute("id").value();
    if (!e.id.empty()) register_id(e.id, e.origin);
    if (pugi::xml_attribute a = tr.attribute("controllable")) {
      std::string v = a.value();
      e.controllable_attribute = v;
      e.controllable = v == "true";  // libutap: absent or "true" is controllable
      if (v != "true" && v != "false")
        diags_.warning(e.origin,
                       "controllable=\"" + v +
                           "\" is neither \"true\" nor \"false\"; read as uncontrollable, as UPPAAL does");
    }
    if (pugi::xml_attribute a = tr.attribute("action")) e.action = a.value();
    e.color = tr.attribute("color").value();
    e.extra_attributes = other_attributes(tr, path, {"id", "controllable", "action", "color"});
    warn_stray_text(tr, path);
    bool have_source = false, have_target = false;
    std::set<std::string> seen;
    walk_children(
        tr, path, rules,
        [&](const pugi::xml_node& c, std::size_t rule, const std::string& p) {
          switch (rule) {
            case 0:
            case 1: {
              std::string ref = c.attribute("ref").value();
              if (ref.empty())
                diags_.error(where(c, p), "<" + std::string(c.name()) + "> has no ref attribute");
              if (rule == 0) {
                e.source = ref;
                have_source = true;
                source_where = where(c, p);
              } else {
                e.target = ref;
                have_target = true;
                target_where = where(c, p);
              }
              break;
            }
            case 2: {
              std::string kind = c.attribute("kind").value();
              models::Text text = text_of(c, p);
              if (kind == "select")
                set_label(seen, e.select, std::move(text), kind, c, p);
              else if (kind == "guard")
                set_label(seen, e.guard, std::move(text), kind, c, p);
              else if (kind == "synchronisation")
                set_label(seen, e.synchronisation, std::move(text), kind, c, p);
              else if (kind == "assignment")
                set_label(seen, e.assignment, std::move(text), kind, c, p);
              else if (kind == "probability")
                set_label(seen, e.probability, std::move(text), kind, c, p);
              else if (kind == "comments")
                set_label(seen, e.comments, std::move(text), kind, c, p);
              else
                e.other_labels.push_back(extra_label(kind, std::move(text), c, p, false));
              break;
            }
            case 3: {
              auto pt = position(c, p);
              if (pt)
                e.nails.push_back(*pt);
              else
                diags_.warning(where(c, p), "<nail> without x/y ignored");
              break;
            }
          }
        },
        [&](const pugi::xml_node& c, const std::string& p) { unknown_element(c, p, e.extra_elements); });
    if (!have_source) diags_.error(e.origin, "<transition> has no <source>");
    if (!have_target) diags_.error(e.origin, "<transition> has no <target>");
    return e;
  }

  std::string_view text_;
  LineIndex lines_;
  Diagnostics& diags_;
  pugi::xml_document doc_;
  std::map<std::string, SourceLocation> ids_;
};

}  // namespace

models::Network read_uppaal_xml(std::string_view text, const std::string& file_name,
                                Diagnostics& diagnostics) {
  Reader reader(text, file_name, diagnostics);
  return reader.read();
}

models::Network read_uppaal_xml_file(const std::string& path, Diagnostics& diagnostics) {
  std::string text = models::read_text_file(path, "a UPPAAL model (XML)");
  return read_uppaal_xml(text, path, diagnostics);
}

}  // namespace gotiga::importers
