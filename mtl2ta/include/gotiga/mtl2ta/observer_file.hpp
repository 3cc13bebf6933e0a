#pragma once
// The observers as a UPPAAL file that loads on its own (`gotiga mtl -o`,
// docs/observers.md, "The file gotiga mtl -o writes"). The observers read the
// program's and the platform's names; a file of observers alone would name
// them without declaring them. So:
//  - with a platform: the platform composed with the observers (every
//    platform step is observed), the program's names (if any) declared as
//    open inputs;
//  - without one: the observers, and as open inputs the program's
//    declarations (if any) and a plain global for every other name an atom
//    reads (`bool` for an identifier atom, `int` for a name in a `{...}`
//    atom).
// Open inputs are globals that nothing in the file writes: they stand for
// the program or platform, which `gotiga synth -o` composes for real.

#include <string>
#include <vector>

#include "gotiga/models/diagnostics.hpp"
#include "gotiga/models/document.hpp"
#include "gotiga/mtl2ta/observer.hpp"

namespace gotiga::mtl2ta {

struct ObserverFileInputs {
  std::string program_declarations;           // the program's global declarations ("" without a program)
  const models::Network* platform = nullptr;  // the platform (null without one)
};

// Location atoms `{P.l}` need the platform (UPPAAL has no location tests in
// guards; the composition tracks them): without one they are errors.
models::Network observer_file(const ObserverSet& observers, const std::vector<Constraint>& constraints,
                              const ObserverFileInputs& inputs, models::Diagnostics& diagnostics);

}  // namespace gotiga::mtl2ta
