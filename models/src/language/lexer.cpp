#include "gotiga/models/language/lexer.hpp"

#include <array>
#include <cctype>
#include <cstdint>
#include <string>

namespace gotiga::models::language {

namespace {

constexpr std::array<std::string_view, 26> punctuators = {
    "-->", "<<=", ">>=", "<>", "<?", ">?", "==", "!=", "<=", ">=", "&&", "||", "++",
    "--",  "+=",  "-=",  "*=", "/=", "%=", "&=", "|=", "^=", "<<", ">>", ":=", "->"};
constexpr std::string_view single_punctuators = "+-*/%&|^~!<>=?:;,.()[]{}'#@";

bool word_start(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool word_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '$' || c == '#';
}

}  // namespace

bool is_reserved_word(std::string_view w) {
  static constexpr std::array<std::string_view, 38> words = {
      "const",   "int",      "bool",    "clock",   "chan",   "urgent", "broadcast", "meta",
      "typedef", "struct",   "void",    "double",  "scalar", "hybrid", "string",    "if",
      "else",    "for",      "while",   "do",      "return", "break",  "continue",  "true",
      "false",   "and",      "or",      "not",     "imply",  "forall", "exists",    "sum",
      "system",  "priority", "default", "process", "commit", "assert"};
  for (auto k : words)
    if (k == w) return true;
  return false;
}

bool is_query_keyword(std::string_view w) {
  static constexpr std::array<std::string_view, 27> words = {
      "X",        "Pr",      "sup",       "inf",        "bounds",       "sat",          "simulate",
      "deadlock", "control", "control_t", "simulation", "strategy",     "under",        "imitate",
      "minE",     "maxE",    "minPr",     "maxPr",      "loadStrategy", "saveStrategy", "Pmax",
      "numOf",    "foreach", "E2",        "A2",         "inf",          "refinement"};
  for (auto k : words)
    if (k == w) return true;
  return false;
}

std::vector<Token> tokenize(std::string_view text, const SourceLocation& origin, Diagnostics& diagnostics) {
  std::vector<Token> tokens;
  // Labels average more than four bytes a token; one allocation for most of them.
  tokens.reserve(text.size() / 4 + 2);
  int line = origin.line > 0 ? origin.line : 1;
  int column = origin.line > 0 && origin.column > 0 ? origin.column : 1;
  std::size_t i = 0;
  auto advance = [&](std::size_t n) {
    for (std::size_t k = 0; k < n && i < text.size(); ++k, ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
  };
  auto here = [&]() {
    SourceLocation loc = origin;
    loc.line = line;
    loc.column = column;
    return loc;
  };
  while (i < text.size()) {
    char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      advance(1);
      continue;
    }
    if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
      while (i < text.size() && text[i] != '\n') advance(1);
      continue;
    }
    if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
      SourceLocation start = here();
      advance(2);
      bool closed = false;
      while (i < text.size()) {
        if (text[i] == '*' && i + 1 < text.size() && text[i + 1] == '/') {
          advance(2);
          closed = true;
          break;
        }
        advance(1);
      }
      if (!closed) diagnostics.error(start, "unterminated comment: expected '*/'");
      continue;
    }
    Token t;
    t.offset = i;
    t.line = line;
    t.column = column;
    std::size_t start = i;
    if (word_start(c)) {
      std::size_t j = i;
      while (j < text.size() && word_char(text[j])) ++j;
      t.kind = TokenKind::identifier;
      t.text = text.substr(start, j - start);
      advance(j - start);
    } else if (std::isdigit(static_cast<unsigned char>(c))) {
      std::size_t j = i;
      while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) ++j;
      bool real = false;
      if (j + 1 < text.size() && text[j] == '.' && std::isdigit(static_cast<unsigned char>(text[j + 1]))) {
        real = true;
        ++j;
        while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) ++j;
      }
      if (j < text.size() && (text[j] == 'e' || text[j] == 'E')) {
        std::size_t k = j + 1;
        if (k < text.size() && (text[k] == '+' || text[k] == '-')) ++k;
        if (k < text.size() && std::isdigit(static_cast<unsigned char>(text[k]))) {
          real = true;
          j = k;
          while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) ++j;
        }
      }
      t.text = text.substr(start, j - start);
      if (real) {
        t.kind = TokenKind::real;
      } else {
        t.kind = TokenKind::integer;
        // Decimal, also with leading zeros (`const int PLATES = 05;` in the TIGA demos).
        // Integers are 32-bit: accumulation stops at the first digit beyond that.
        std::int64_t v = 0;
        bool overflow = false;
        for (char d : t.text) {
          v = v * 10 + (d - '0');
          if (v > INT32_MAX) {
            overflow = true;
            break;
          }
        }
        if (overflow)
          diagnostics.error(here(), "integer constant '" + std::string(t.text) +
                                        "' is out of range (the largest is " + std::to_string(INT32_MAX) +
                                        ")");
        t.value = overflow ? 0 : v;
      }
      advance(j - start);
    } else if (c == '"') {
      std::size_t j = i + 1;
      while (j < text.size() && text[j] != '"' && text[j] != '\n') {
        if (text[j] == '\\') ++j;
        ++j;
      }
      if (j >= text.size() || text[j] != '"') {
        diagnostics.error(here(), "unterminated string: expected '\"'");
        t.text = text.substr(start, j - start);
        advance(j - start);
      } else {
        t.text = text.substr(start, j + 1 - start);
        advance(j + 1 - start);
      }
      t.kind = TokenKind::string;
    } else {
      std::string_view rest = text.substr(i);
      std::size_t length = 0;
      for (auto p : punctuators)
        if (p[0] == c && rest.substr(0, p.size()) == p) {
          length = p.size();
          break;
        }
      if (length == 0 && single_punctuators.find(c) != std::string_view::npos) length = 1;
      if (length == 0) {
        unsigned char u = static_cast<unsigned char>(c);
        std::string shown = u >= 32 && u < 127 ? std::string("'") + c + "'" : "byte " + std::to_string(u);
        diagnostics.error(here(), "unexpected character " + shown);
        advance(1);
        continue;
      }
      t.kind = TokenKind::punctuator;
      t.text = text.substr(start, length);
      advance(length);
    }
    tokens.push_back(t);
  }
  Token end;
  end.kind = TokenKind::end;
  end.offset = text.size();
  end.line = line;
  end.column = column;
  tokens.push_back(end);
  return tokens;
}

}  // namespace gotiga::models::language
