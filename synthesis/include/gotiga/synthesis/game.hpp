#pragma once
// The synthesis pipeline behind `gotiga synth` and `gotiga simulate`:
// Golog program → PTA, platform models → templates, MTL constraints →
// observers, all in one network with the objective
//   control: A[ !(violated) U (program_final && settled && !(violated)) ]
// (docs/synthesis.md). Without a program the platform alone is the plant and
// the goal is the inputs' goal predicate (or safety only:
// `control: A[] !(violated)`).

#include <memory>
#include <string>
#include <vector>

#include "gotiga/golog/program.hpp"
#include "gotiga/golog/unfolding.hpp"
#include "gotiga/models/diagnostics.hpp"
#include "gotiga/models/document.hpp"
#include "gotiga/models/language/checked_system.hpp"
#include "gotiga/mtl2ta/composition.hpp"
#include "gotiga/mtl2ta/formula.hpp"
#include "gotiga/mtl2ta/observer.hpp"
#include "gotiga/synthesis/obligation_choice.hpp"

namespace gotiga::synthesis {

struct Inputs {
  std::string program_file;                 // empty: the platform alone is the plant
  std::vector<std::string> platform_files;  // UPPAAL XML, any version
  std::string constraints_file;             // empty: no constraints
  std::string goal;                         // only without a program; empty: safety only
  // What the goal's positions are reported in ("--goal:1:7" on the command line).
  std::string goal_origin = "<goal>";
  std::size_t max_program_locations = 1'000'000;
  // Slots of every bounded-obligation observer (mtl2ta::ObserverOptions::obligations).
  // 0: chosen per constraint by model checking the plant, from 1 up to
  // `obligations_cap` (obligation_choice.hpp), each check storing at most
  // `obligation_search_states` states (0: no limit). The budget is its own,
  // not the game's state limit, so that the same inputs get the same K.
  int obligations = 0;
  int obligations_cap = 4;
  std::size_t obligation_search_states = 50'000;
  // Replaces the objective derived from the inputs (tests: the controller's
  // independent re-check must catch a deliberately wrong one). Empty: derived.
  std::string objective_override;
};

// Where one template of the combined network came from.
enum class TemplateOrigin { program, platform, observer, protocol };

// Seconds spent building the game.
struct BuildTimes {
  double unfold = 0;   // the program automaton
  double compose = 0;  // platforms, observers, objective
};

// The game of one synthesis problem: the combined network, type-checked, and
// what it was built from. Movable (its parts live on the heap, so the checked
// system keeps pointing into its network).
class Game {
 public:
  Game(Game&&) noexcept;
  Game& operator=(Game&&) noexcept;
  ~Game();

  [[nodiscard]] const Inputs& inputs() const;
  [[nodiscard]] const golog::CheckedProgram* program() const;                // null without a program
  [[nodiscard]] const golog::Unfolding* unfolding() const;                   // null without a program
  [[nodiscard]] const std::vector<mtl2ta::Constraint>& constraints() const;  // ground
  [[nodiscard]] const mtl2ta::ObserverOptions& observer_options() const;  // how the observers were compiled
  [[nodiscard]] const mtl2ta::ObserverSet& observers() const;
  // The slots of each bounded-obligation observer and how they were chosen.
  [[nodiscard]] const ObligationChoice& obligation_choice() const;
  [[nodiscard]] const mtl2ta::CompositionReport& composition() const;
  // The combined network; its one query is the objective.
  [[nodiscard]] const models::Network& network() const;
  [[nodiscard]] const std::vector<TemplateOrigin>& template_origins()
      const;  // parallel to network().templates
  [[nodiscard]] const std::vector<std::string>& platform_globals()
      const;                                       // global variables the platforms declare
  [[nodiscard]] const std::string& query() const;  // the objective's text
  [[nodiscard]] const models::language::CheckedSystem& system() const;
  // Predicates compiled later (atoms of a run checker) only add to its
  // expression pool; compile them before a zone graph is built on it.
  [[nodiscard]] models::language::CheckedSystem& system();
  [[nodiscard]] const models::language::CheckedQuery& objective() const;
  [[nodiscard]] const BuildTimes& times() const;

  // The program, the platform or the observers alone, as given, for pictures.
  [[nodiscard]] models::Network part(TemplateOrigin origin) const;

 private:
  struct Parts;
  explicit Game(std::unique_ptr<Parts> parts);
  friend Game build_game(const Inputs& inputs, models::Diagnostics& diagnostics);
  std::unique_ptr<Parts> parts_;
};

// Builds and checks the game. Throws models::InputError (with every error
// found, positioned in the input files) if an input is bad; warnings (renamed
// templates, ...) are appended to `diagnostics`.
Game build_game(const Inputs& inputs, models::Diagnostics& diagnostics);

}  // namespace gotiga::synthesis
