#pragma once
// The report of `gotiga mtl`: per constraint the fragment rows it uses and
// its observer's size, then the synthesis query.

#include <string>
#include <vector>

#include "gotiga/mtl2ta/formula.hpp"
#include "gotiga/mtl2ta/observer.hpp"

namespace gotiga::report {

// `constraints[i]` is the constraint of `set.observers[i]`.
std::string observers_text(const mtl2ta::ObserverSet& set,
                           const std::vector<mtl2ta::Constraint>& constraints);
std::string observers_json(const mtl2ta::ObserverSet& set);

}  // namespace gotiga::report
