#pragma once
// Template-local clocks and variables in expression atoms: `{Arm.x > 3}`,
// `{Arm.v == 2}`, as UPPAAL's query syntax allows. The observers are other
// templates and cannot read a process's locals, so the declaration of every
// local an atom reads moves from its template to the global declarations
// under a fresh name (`Arm_x`), the template's own uses are renamed with it,
// and the atoms read the global. For a template instantiated once this
// changes nothing else: one instance, one variable, the same updates; a
// moved clock is a plant clock like any global one.

#include <string>
#include <vector>

#include "gotiga/models/diagnostics.hpp"
#include "gotiga/models/document.hpp"
#include "gotiga/mtl2ta/formula.hpp"

namespace gotiga::mtl2ta {

struct MovedLocal {
  std::string process, member;  // `Arm`, `x`
  std::string global;           // its name in the global declarations
};

// Rewrites the expression atoms of `constraints` that read `P.m`, `m` a
// variable or clock of the template of process `P` of `plant` (a location
// `P.l` stays a location atom, a field of a global struct stays as written).
// Errors at the atom (file:line:column, with a "did you mean" where a name is
// close): an unknown process, a name its template does not declare, a
// template with several instances, a declaration that uses the template's
// parameters or other locals. Returns what was moved.
std::vector<MovedLocal> move_atom_locals(models::Network& plant, std::vector<Constraint>& constraints,
                                         models::Diagnostics& diagnostics);

}  // namespace gotiga::mtl2ta
