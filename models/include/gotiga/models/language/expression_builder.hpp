#pragma once
// Factories of syntax trees for the expressions gotiga generates (guards and
// updates of composed models, predicates of queries); print them with
// printer.hpp.

#include <cstdint>
#include <string>
#include <vector>

#include "gotiga/models/language/ast.hpp"

namespace gotiga::models::language {

ExprPtr identifier(std::string name);
ExprPtr integer(std::int64_t value);
ExprPtr boolean(bool value);
// a op b, for a binary operator.
ExprPtr binary(Operator op, ExprPtr a, ExprPtr b);
// a op b, for a comparison (<, <=, ==, !=, >=, >).
ExprPtr comparison(Operator op, ExprPtr a, ExprPtr b);
// !e
ExprPtr negation(ExprPtr e);
// e1 && e2 && ... (true for none).
ExprPtr conjunction(std::vector<ExprPtr> operands);
// e1 || e2 || ... (false for none).
ExprPtr disjunction(std::vector<ExprPtr> operands);
// `process.location`: process is in location.
ExprPtr location_test(std::string process, std::string location);
// target = value
ExprPtr assignment(ExprPtr target, ExprPtr value);

}  // namespace gotiga::models::language
