#pragma once
// Re-using the syntax tree of one label for another label with the same text
// (internal). Generated controllers repeat the same guards and updates on many
// edges of one template; parsing each distinct text once and copying its tree
// with the positions moved is much cheaper than tokenising and parsing again.

#include "gotiga/models/language/ast.hpp"

namespace gotiga::models::language {

// A copy of `tree`, parsed from a text that started at `from`, with every
// position moved to where the same parse of an identical text starting at `to`
// puts it (line, column, file and XML element). Null when the tree holds
// syntax the copy does not cover (quantifier bound types): parse that label.
ExprPtr relocated(const Expr& tree, const SourceLocation& from, const SourceLocation& to);

}  // namespace gotiga::models::language
