// TIGA 0.17 / UPPAAL 4 style .q files:
//
//   //This file was generated from UPPAAL ...      header lines: ignored
//   /*                                             a comment block: the comment
//   Property is satisfied.                         of the query that follows
//   */
//   control: A<> Main.goal                         one query per line; a line that
//   E<> p and \                                    ends with '\' continues on the
//       q                                          next (the newline is kept)
//   //NO_QUERY                                     an empty entry, kept as an
//                                                  empty query so that numbering
//                                                  matches the UPPAAL GUI's list
//   // reach the goal                              // lines directly above a query
//   E<> Main.goal                                  (no blank line between) are
//                                                  its comment too
//
// Blank lines separate entries. A comment block with no query after it is
// dropped with a warning; // lines followed by a blank line are dropped silently
// (they are how UPPAAL writes the file's header).

#include <algorithm>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "gotiga/importers/uppaal_xml.hpp"
#include "gotiga/models/file_io.hpp"

namespace gotiga::importers {

using models::Diagnostics;
using models::SourceLocation;

namespace {

std::string_view trim_view(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

class QueryFileParser {
 public:
  QueryFileParser(std::string_view text, const std::string& file, Diagnostics& diagnostics)
      : text_(text), file_(file), diags_(diagnostics) {}

  std::vector<models::Query> parse() {
    std::size_t pos = 0;
    int line_no = 0;
    while (pos <= text_.size()) {
      std::size_t end = text_.find('\n', pos);
      if (end == std::string_view::npos) end = text_.size();
      std::string_view line = text_.substr(pos, end - pos);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      ++line_no;
      handle_line(line, line_no);
      if (end == text_.size()) break;
      pos = end + 1;
    }
    if (in_comment_) {
      diags_.error(comment_origin_, "unterminated /* comment in query file");
    }
    if (in_formula_) finish_formula();
    if (has_comment_)
      diags_.warning(comment_origin_, "comment block at the end of the query file has no query; ignored");
    return std::move(queries_);
  }

 private:
  SourceLocation at(int line, std::size_t column) const {
    return SourceLocation{file_, line, static_cast<int>(column) + 1, {}};
  }

  void handle_line(std::string_view line, int line_no) {
    if (in_comment_) {
      std::size_t close = line.find("*/");
      if (close == std::string_view::npos) {
        comment_lines_.emplace_back(line);
        return;
      }
      // "*/" alone on its line ends the comment without adding a line.
      if (!trim_view(line.substr(0, close)).empty()) comment_lines_.emplace_back(line.substr(0, close));
      in_comment_ = false;
      finish_comment();
      std::string_view rest = line.substr(close + 2);
      if (!trim_view(rest).empty()) formula_line(rest, line_no, close + 2);
      return;
    }
    std::string_view t = trim_view(line);
    std::size_t indent = static_cast<std::size_t>(t.data() - line.data());
    if (in_formula_) {  // a continuation line is taken whatever it looks like
      formula_line(line, line_no, 0);
      return;
    }
    if (t.empty()) {
      line_comment_lines_.clear();
      return;
    }
    if (t.substr(0, 2) == "/*") {
      if (has_comment_) diags_.warning(comment_origin_, "comment block without a query; ignored");
      comment_origin_ = at(line_no, indent);
      comment_lines_.clear();
      std::string_view body = line.substr(indent + 2);
      std::size_t close = body.find("*/");
      if (close == std::string_view::npos) {
        in_comment_ = true;
        // Text on the opening line belongs to the comment; "/*" alone starts it.
        if (!trim_view(body).empty()) comment_lines_.emplace_back(body);
        return;
      }
      comment_lines_.emplace_back(body.substr(0, close));
      finish_comment();
      std::string_view rest = body.substr(close + 2);
      if (!trim_view(rest).empty()) formula_line(rest, line_no, indent + 2 + close + 2);
      return;
    }
    if (t.substr(0, 2) == "//") {
      if (t.substr(0, 10) == "//NO_QUERY") {
        models::Query q;
        q.origin = at(line_no, indent);
        q.formula.origin = q.origin;
        take_comment(q);
        queries_.push_back(std::move(q));
      } else if (!(line_no == 1 && t.substr(0, 25) == "//This file was generated")) {
        line_comment_lines_.emplace_back(trim_view(t.substr(2)));
      }
      return;
    }
    formula_line(line.substr(indent), line_no, indent);
  }

  void finish_comment() {
    // "/*\ntext\n*/" → "text": the lines between the markers, joined.
    std::string c;
    for (std::size_t i = 0; i < comment_lines_.size(); ++i) {
      if (i) c += '\n';
      c += comment_lines_[i];
    }
    comment_ = models::Text{};
    comment_.text = std::move(c);
    comment_.origin = comment_origin_;
    has_comment_ = true;
    comment_lines_.clear();
  }

  void take_comment(models::Query& q) {
    if (has_comment_)
      q.comment = std::move(comment_);
    else
      q.comment.origin = q.origin;
    // A comment block and // lines above the same query are joined, the block first.
    for (std::string& line : line_comment_lines_) {
      if (!q.comment.text.empty()) q.comment.text += '\n';
      q.comment.text += line;
    }
    line_comment_lines_.clear();
    has_comment_ = false;
    comment_ = {};
  }

  // `line` is the text to keep; `column` (0-based) where it starts in the file's line.
  void formula_line(std::string_view line, int line_no, std::size_t column) {
    if (!in_formula_) {
      in_formula_ = true;
      formula_ = {};
      formula_.origin = at(line_no, column);
    }
    std::string_view right = line;
    while (!right.empty() && (right.back() == ' ' || right.back() == '\t')) right.remove_suffix(1);
    if (!right.empty() && right.back() == '\\') {
      right.remove_suffix(1);
      formula_.text.append(right);
      formula_.text += '\n';
      return;  // continues on the next line
    }
    formula_.text.append(line);
    finish_formula();
  }

  void finish_formula() {
    models::Query q;
    q.origin = formula_.origin;
    q.formula = std::move(formula_);
    take_comment(q);
    queries_.push_back(std::move(q));
    in_formula_ = false;
    formula_ = {};
  }

  std::string_view text_;
  std::string file_;
  Diagnostics& diags_;
  std::vector<models::Query> queries_;
  bool in_comment_ = false;
  bool has_comment_ = false;
  std::vector<std::string> comment_lines_;
  std::vector<std::string> line_comment_lines_;  // // lines since the last blank line
  SourceLocation comment_origin_;
  models::Text comment_;
  bool in_formula_ = false;
  models::Text formula_;
};

}  // namespace

std::vector<models::Query> read_queries(std::string_view text, const std::string& file_name,
                                        Diagnostics& diagnostics) {
  return QueryFileParser(text, file_name, diagnostics).parse();
}

std::vector<models::Query> read_query_file(const std::string& path, Diagnostics& diagnostics) {
  std::string text = models::read_text_file(path);
  std::vector<models::Query> queries = read_queries(text, path, diagnostics);
  const bool any = std::any_of(queries.begin(), queries.end(), [](const models::Query& q) {
    return q.formula.text.find_first_not_of(" \t\r\n") != std::string::npos;
  });
  if (!any) diagnostics.warning(SourceLocation{path, 0, 0, {}}, "no queries in this query file");
  return queries;
}

std::string sibling_query_file(const std::string& model_path) {
  return std::filesystem::path(model_path).replace_extension(".q").string();
}

models::Network read_model(const std::string& model_path, const std::string& query_path,
                           Diagnostics& diagnostics) {
  models::Network network = read_uppaal_xml_file(model_path, diagnostics);
  if (!query_path.empty()) {
    if (!network.queries.empty())
      diagnostics.note(SourceLocation{query_path, 0, 0, {}}, "queries from this file replace the " +
                                                                 std::to_string(network.queries.size()) +
                                                                 " queries embedded in " + model_path);
    network.queries = read_query_file(query_path, diagnostics);
    return network;
  }
  if (!network.had_queries_element) {
    const std::filesystem::path guess = sibling_query_file(model_path);
    std::error_code ec;
    if (std::filesystem::is_regular_file(guess, ec)) {
      diagnostics.note(SourceLocation{guess.string(), 0, 0, {}},
                       "model has no <queries>; read queries from the sibling query file");
      network.queries = read_query_file(guess.string(), diagnostics);
    }
  }
  return network;
}

}  // namespace gotiga::importers
