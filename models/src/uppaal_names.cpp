#include "gotiga/models/uppaal_names.hpp"

#include <algorithm>
#include <array>

namespace gotiga::models {

bool is_uppaal_identifier(std::string_view name) {
  if (name.empty()) return false;
  auto alpha = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; };
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  if (!alpha(name.front())) return false;
  return std::all_of(name.begin() + 1, name.end(),
                     [&](char c) { return alpha(c) || digit(c) || c == '$' || c == '#'; });
}

bool is_uppaal_reserved_word(std::string_view name) {
  // Sorted, for binary search.
  static constexpr std::array<std::string_view, 135> words = {
      "Pmax",         "Pr",           "X",           "abs",       "acos",
      "acosh",        "after_update", "and",         "asin",      "asinh",
      "assign",       "atan",         "atan2",       "atanh",     "before_update",
      "bool",         "bounds",       "branchpoint", "break",     "broadcast",
      "case",         "cbrt",         "ceil",        "chan",      "clock",
      "commit",       "const",        "continue",    "control",   "control_t",
      "copysign",     "cos",          "cosh",        "deadlock",  "default",
      "do",           "double",       "dynamic",     "else",      "erf",
      "erfc",         "exists",       "exit",        "exp",       "exp2",
      "expm1",        "fabs",         "false",       "fdim",      "floor",
      "fma",          "fmax",         "fmin",        "fmod",      "for",
      "forall",       "foreach",      "fpclassify",  "frexp",     "guard",
      "hybrid",       "hypot",        "if",          "ilogb",     "imitate",
      "imply",        "inf",          "init",        "int",       "isfinite",
      "isinf",        "isnan",        "isnormal",    "ldexp",     "lgamma",
      "loadStrategy", "location",     "log",         "log10",     "log1p",
      "log2",         "logb",         "maxE",        "maxPr",     "meta",
      "minE",         "minPr",        "modf",        "nearbyint", "nextafter",
      "not",          "numOf",        "or",          "pow",       "priority",
      "probability",  "process",      "progress",    "query",     "random",
      "return",       "rint",         "round",       "sat",       "saveStrategy",
      "scalar",       "select",       "signbit",     "simulate",  "simulation",
      "sin",          "sinh",         "spawn",       "sqrt",      "state",
      "strategy",     "string",       "struct",      "sum",       "sup",
      "switch",       "sync",         "system",      "tan",       "tanh",
      "tgamma",       "trans",        "true",        "trunc",     "typedef",
      "under",        "urgent",       "void",        "while",     "xor"};
  return std::binary_search(words.begin(), words.end(), name);
}

}  // namespace gotiga::models
