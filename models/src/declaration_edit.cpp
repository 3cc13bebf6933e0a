#include "gotiga/models/declaration_edit.hpp"

#include "gotiga/models/language/lexer.hpp"
#include "gotiga/models/text.hpp"

namespace gotiga::models {

namespace lang = language;

const lang::InstantiationSyntax* SystemSection::instantiation(std::string_view process) const {
  for (const auto& i : instantiations)
    if (i->name == process) return i.get();
  return nullptr;
}

std::string SystemSection::template_of(std::string_view process) const {
  if (const auto* i = instantiation(process)) return i->template_name;
  return std::string(process);
}

std::vector<std::string> SystemSection::processes() const {
  std::vector<std::string> out;
  if (!system_line) return out;
  for (const auto& level : system_line->levels)
    for (const auto& n : level) out.push_back(n.name);
  return out;
}

bool SystemSection::has_priorities() const {
  return system_line && system_line->levels.size() > 1;
}

SystemSection read_system_section(const Network& network, Diagnostics& diagnostics) {
  lang::TypeNames types;
  Diagnostics global_errors;  // the global declarations are the checker's to report
  lang::parse_declarations(network.declarations, lang::DeclarationContext::global, types, global_errors);
  SystemSection section;
  for (const auto& d :
       lang::parse_declarations(network.system, lang::DeclarationContext::system, types, diagnostics)) {
    if (d.kind == lang::Declaration::Kind::instantiation) section.instantiations.push_back(d.instantiation);
    if (d.kind == lang::Declaration::Kind::system_line && !section.system_line)
      section.system_line = d.system_line;
  }
  return section;
}

std::string without_system_line(const Text& system, const SystemSection& section) {
  if (!section.system_line) return system.text;
  const auto& line = *section.system_line;
  return system.text.substr(0, line.begin) + system.text.substr(line.end);
}

std::string system_line_text(const std::vector<std::vector<std::string>>& levels) {
  std::string out = "system ";
  for (std::size_t l = 0; l < levels.size(); ++l) {
    if (l) out += " < ";
    out += join(levels[l], ", ");
  }
  return out + ";";
}

bool add_processes(Text& system, const SystemSection& section, const std::vector<std::string>& processes) {
  if (!section.system_line) return false;
  if (processes.empty()) return true;
  const std::size_t semicolon = section.system_line->end - 1;
  system.text.insert(semicolon, ", " + join(processes, ", "));
  system.modified = true;
  return true;
}

namespace {

std::vector<lang::Token> tokens_of(std::string_view text) {
  Diagnostics ignored;  // a bad character is skipped; the checker reports it
  return lang::tokenize(text, {}, ignored);
}

}  // namespace

std::vector<NameToken> name_tokens(std::string_view text) {
  std::vector<NameToken> out;
  const auto tokens = tokens_of(text);
  for (std::size_t k = 0; k < tokens.size(); ++k) {
    const auto& t = tokens[k];
    if (t.kind != lang::TokenKind::identifier) continue;
    out.push_back({t.text, t.offset, t.offset + t.text.size(), k > 0 && tokens[k - 1].is(".")});
  }
  return out;
}

std::string renamed(std::string_view text, std::string_view from, std::string_view to) {
  std::string out;
  std::size_t copied = 0;
  for (const NameToken& n : name_tokens(text)) {
    if (n.is_member || n.name != from) continue;
    out.append(text.substr(copied, n.begin - copied));
    out.append(to);
    copied = n.end;
  }
  out.append(text.substr(copied));
  return out;
}

void rename(Text& text, std::string_view from, std::string_view to) {
  std::string result = renamed(text.text, from, to);
  if (result == text.text) return;
  text.text = std::move(result);
  text.modified = true;
}

std::vector<MemberReference> member_references(std::string_view text) {
  std::vector<MemberReference> out;
  const auto tokens = tokens_of(text);
  for (std::size_t k = 0; k + 2 < tokens.size(); ++k) {
    const auto& base = tokens[k];
    const auto& member = tokens[k + 2];
    if (base.kind != lang::TokenKind::identifier || !tokens[k + 1].is(".") ||
        member.kind != lang::TokenKind::identifier)
      continue;
    out.push_back(
        {std::string(base.text), std::string(member.text), base.offset, member.offset + member.text.size()});
    k += 2;
  }
  return out;
}

std::string with_member_replaced(std::string_view text, std::string_view base, std::string_view member,
                                 std::string_view replacement) {
  std::string out;
  std::size_t copied = 0;
  for (const MemberReference& r : member_references(text)) {
    if (r.base != base || r.member != member) continue;
    out.append(text.substr(copied, r.begin - copied));
    out.append(replacement);
    copied = r.end;
  }
  out.append(text.substr(copied));
  return out;
}

std::vector<DeclaredName> declared_names(const Text& text, lang::DeclarationContext context,
                                         lang::TypeNames& types) {
  Diagnostics ignored;
  std::vector<DeclaredName> out;
  for (const auto& d : lang::parse_declarations(text, context, types, ignored)) {
    for (const auto& v : d.variables) out.push_back({v.name, v.where});
    if (d.typedef_) out.push_back({d.typedef_->name, d.typedef_->where});
    if (d.function) out.push_back({d.function->name, d.function->where});
    if (d.instantiation) out.push_back({d.instantiation->name, d.instantiation->where});
  }
  return out;
}

}  // namespace gotiga::models
