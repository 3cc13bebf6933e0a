#pragma once
// The constraints compiled into observers on their own (`gotiga mtl`), as
// the synthesis game would compile them: with a platform, its global clocks
// are the plant clocks the observers may compare ({x > 3}), identifier atoms
// must be fluents or globals of it, and location atoms ({P.l}) are resolved
// by composing the observers with a copy of it. The template-local names that
// atoms read ({Arm.x > 3}) are moved to the platform's globals first, so the
// caller's platform is the one the observers fit.

#include <string>
#include <vector>

#include "gotiga/models/diagnostics.hpp"
#include "gotiga/models/document.hpp"
#include "gotiga/mtl2ta/formula.hpp"
#include "gotiga/mtl2ta/observer.hpp"
#include "gotiga/mtl2ta/vocabulary.hpp"

namespace gotiga::synthesis {

// `platform` may be null (no platform given); `platform_file` names it in
// diagnostics; `vocabulary` (the program's, possibly empty) names the fluents
// a misspelt identifier atom may have meant. Errors go to `diagnostics`; the
// set is then incomplete.
mtl2ta::ObserverSet compile_observers_for(std::vector<mtl2ta::Constraint>& constraints,
                                          models::Network* platform, const std::string& platform_file,
                                          const mtl2ta::Vocabulary& vocabulary,
                                          models::Diagnostics& diagnostics);

}  // namespace gotiga::synthesis
