#pragma once
// One printer of syntax trees as UPPAAL text, for generated labels and
// declarations. It parenthesises by operator_syntax()'s precedences only where
// the parser needs it, so that parse(print(e)) is e again (tested over every
// pair of operators). Trees read from a model keep their source text instead
// (Expr::begin/end): the printer is for text gotiga writes.

#include <string>

#include "gotiga/models/language/ast.hpp"

namespace gotiga::models::language {

std::string print(const Expr& e);
std::string print(const TypeSyntax& t);

}  // namespace gotiga::models::language
