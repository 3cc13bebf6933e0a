#pragma once
// Small text helpers every module uses when it prints models, strategies and
// reports: joining, trimming, and quoting for JSON and Graphviz.

#include <string>
#include <vector>

namespace gotiga::models {

// parts[0] + separator + parts[1] + ... (empty for no parts).
std::string join(const std::vector<std::string>& parts, const std::string& separator);

// s without leading and trailing whitespace.
std::string trimmed(const std::string& s);

// s with each line break and tab replaced by a space.
std::string one_line(std::string s);

// A JSON string literal: quotes, backslashes and control characters escaped.
std::string json_quoted(const std::string& s);

// A Graphviz string literal: quotes and backslashes escaped, line breaks as \n.
std::string dot_quoted(const std::string& s);

// `s` as one word of a POSIX shell command line, for commands gotiga suggests:
// unchanged when it is only letters, digits and _ . / - + = : , @ %, else in
// single quotes (a ' inside as '\'').
std::string shell_word(const std::string& s);

}  // namespace gotiga::models
