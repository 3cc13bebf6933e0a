#pragma once
// Structured reading and editing of a network's declaration texts, for the
// generators that compose models (observers, platforms, controllers): the
// <system> section read by the declaration parser into instantiations and a
// system line; names renamed as tokens of the language (never inside a
// comment or a string, never part of a longer name); processes added to the
// system line. Text that is not edited stays verbatim, so that a model
// round-trips as it was written.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "gotiga/models/diagnostics.hpp"
#include "gotiga/models/document.hpp"
#include "gotiga/models/language/ast.hpp"
#include "gotiga/models/language/parser.hpp"

namespace gotiga::models {

// The <system> section: `P(const int i) = T(i, 2); ... system A, B < C;`.
struct SystemSection {
  std::vector<std::shared_ptr<const language::InstantiationSyntax>> instantiations;  // in source order
  std::shared_ptr<const language::SystemLineSyntax> system_line;  // null: the section has none

  // The instantiation declaring `process`, or null.
  [[nodiscard]] const language::InstantiationSyntax* instantiation(std::string_view process) const;
  // The template `process` instantiates: its instantiation's template, or
  // `process` itself (a template listed directly in the system line).
  [[nodiscard]] std::string template_of(std::string_view process) const;
  // The system line's names in order, lowest priority class first.
  [[nodiscard]] std::vector<std::string> processes() const;
  // The system line has more than one priority class (`system A < B;`).
  [[nodiscard]] bool has_priorities() const;
};

// Reads network.system (typedef names from network.declarations). Syntax
// errors go to `diagnostics`; the parser recovers at the next ';'.
SystemSection read_system_section(const Network& network, Diagnostics& diagnostics);

// The section's text without its system line; everything else verbatim.
std::string without_system_line(const Text& system, const SystemSection& section);

// `system A, B < C;` from priority classes, lowest first.
std::string system_line_text(const std::vector<std::vector<std::string>>& levels);

// Appends `processes` to the last (highest) priority class of the system
// line, before its ';'; the rest of the text stays verbatim. `section` is
// `system` as read by read_system_section. False if there is no system line.
bool add_processes(Text& system, const SystemSection& section, const std::vector<std::string>& processes);

// A name token of a text: an identifier outside comments and string literals.
struct NameToken {
  std::string_view name;
  std::size_t begin = 0;  // byte range in the text
  std::size_t end = 0;
  bool is_member = false;  // follows '.': a field, local or location of what precedes it
};
std::vector<NameToken> name_tokens(std::string_view text);

// `text` with every use of the name `from` renamed `to`. A member name
// (`P.Arm`) is not a use of `Arm`: it names something inside P.
std::string renamed(std::string_view text, std::string_view from, std::string_view to);
// Renames in place; marks `text` modified if anything changed.
void rename(Text& text, std::string_view from, std::string_view to);

// `base.member` (a location test `P.l`, a field `s.f`), as written in a text.
struct MemberReference {
  std::string base;
  std::string member;
  std::size_t begin = 0;  // byte range in the text, from `base` to `member`
  std::size_t end = 0;
};
// The references of a text, left to right; in `a.b.c` only `a.b`.
std::vector<MemberReference> member_references(std::string_view text);
// `text` with each reference `base.member` replaced by `replacement`.
std::string with_member_replaced(std::string_view text, std::string_view base, std::string_view member,
                                 std::string_view replacement);

// A name a declarations text declares at its top level, where.
struct DeclaredName {
  std::string name;
  SourceLocation where;
};
// Variables and constants, typedefs, functions; in the system section also
// instantiated processes. New typedef names are added to `types`. The text is
// expected to parse (syntax errors are ignored: the checker reports them).
std::vector<DeclaredName> declared_names(const Text& text, language::DeclarationContext context,
                                         language::TypeNames& types);

}  // namespace gotiga::models
