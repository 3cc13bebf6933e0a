#include "gotiga/synthesis/observers.hpp"

#include <set>

#include "gotiga/models/declaration_edit.hpp"
#include "gotiga/models/language/checked_system.hpp"
#include "gotiga/models/spelling.hpp"
#include "gotiga/mtl2ta/composition.hpp"
#include "gotiga/mtl2ta/grounding.hpp"
#include "gotiga/mtl2ta/local_atoms.hpp"

namespace gotiga::synthesis {

namespace {

// Identifier atoms must be fluents or globals of the platform (a misspelt one
// is told the closest). With `set`, its location atoms {P.l} must be
// locations of the platform.
void check_against_platform(const std::vector<mtl2ta::Constraint>& constraints,
                            const mtl2ta::ObserverSet* set, const models::Network& platform,
                            const std::string& platform_file, const mtl2ta::Vocabulary& vocabulary,
                            models::Diagnostics& diagnostics) {
  models::language::TypeNames types;
  std::set<std::string> globals;
  for (const auto& d :
       models::declared_names(platform.declarations, models::language::DeclarationContext::global, types))
    globals.insert(d.name);
  std::vector<std::string_view> known;
  for (const auto& f : vocabulary.fluents) known.push_back(f.name);
  known.insert(known.end(), globals.begin(), globals.end());
  for (const auto& c : constraints)
    for (const auto& a : mtl2ta::atoms_of(*c.formula)) {
      if (a.kind != mtl2ta::AtomKind::identifier) continue;
      if (!globals.count(a.name)) {
        const auto close = models::closest_name(a.name, known);
        diagnostics.error(a.where, "'" + a.name +
                                       "' is neither a fluent of the program nor a global of the platform " +
                                       platform_file + (close ? " (did you mean '" + *close + "'?)" : ""));
      }
    }
  if (!set) return;
  models::Network copy = platform;  // location atoms {P.l} are resolved (and checked) by the composition
  mtl2ta::compose_observers(copy, *set, diagnostics);
}

}  // namespace

mtl2ta::ObserverSet compile_observers_for(std::vector<mtl2ta::Constraint>& constraints,
                                          models::Network* platform, const std::string& platform_file,
                                          const mtl2ta::Vocabulary& vocabulary,
                                          models::Diagnostics& diagnostics) {
  if (!platform) return mtl2ta::compile_observers(constraints, diagnostics);
  mtl2ta::ObserverSet set;
  if (diagnostics.has_errors()) return set;
  // {Arm.x > 3}: the template-local names atoms read become globals.
  models::Diagnostics local_atoms;
  mtl2ta::move_atom_locals(*platform, constraints, local_atoms);
  if (local_atoms.has_errors()) {
    // The identifier atoms are still checked, so that every error is reported at once.
    check_against_platform(constraints, nullptr, *platform, platform_file, vocabulary, diagnostics);
    diagnostics.merge(local_atoms);
    return set;
  }
  diagnostics.merge(local_atoms);
  // Atoms comparing the platform's clocks ({x > 3}) become guards of the observers.
  mtl2ta::ObserverOptions observer_options;
  const models::language::CheckedSystem checked = models::language::check_network(*platform, diagnostics);
  for (std::size_t c = 1; c < checked.clocks.size(); ++c)
    if (checked.clocks[c].process < 0) observer_options.plant_clocks.insert(checked.clocks[c].name);
  set = mtl2ta::compile_observers(constraints, diagnostics, observer_options);
  if (!diagnostics.has_errors())
    check_against_platform(constraints, &set, *platform, platform_file, vocabulary, diagnostics);
  return set;
}

}  // namespace gotiga::synthesis
