#pragma once
// A ground program (the paper's delta, Definition 4) after the checker has
// inlined procedures, grounded `pick` into choices over the domain and
// desugared `if`/`while`/durative calls. Plain tree: the direct interpreter
// runs Definition 7 on it literally; the unfolder interns it (TermPool).

#include <map>
#include <memory>
#include <vector>

#include "gotiga/golog/ground_formula.hpp"
#include "gotiga/golog/theory.hpp"

namespace gotiga::golog {

enum class ProgramKind { nil, test, action, sequence, choice, concurrent, star };

struct ProgramNode;
using Program = std::shared_ptr<const ProgramNode>;

struct ProgramNode {
  ProgramKind kind = ProgramKind::nil;
  FormulaId test = 0;             // test
  StepId step = 0;                // action
  std::vector<Program> children;  // sequence / choice / concurrent: >= 0; star: 1
};

Program make_nil();
Program make_test(FormulaId f);
Program make_action(StepId s);
Program make_node(ProgramKind kind, std::vector<Program> children);

// The checked program: its theory and its main procedure, ground.
struct CheckedProgram {
  std::string file;
  std::shared_ptr<Theory> theory;
  Program main;
  models::SourceLocation main_where;
  // Per ground step: the statements (start, end or call) that perform it, in
  // the order grounding meets them; a step reached through a procedure is
  // positioned at the statement inside the procedure. Explanations name them.
  std::map<StepId, std::vector<models::SourceLocation>> step_statements;
};

}  // namespace gotiga::golog
