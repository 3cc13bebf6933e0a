#pragma once
// Why a synthesis game is lost (docs/synthesis.md, "When there is no
// controller"): one concrete counter-play, a timed word on which the
// environment's counter-strategy beats a controller, with the constraint it
// breaks (or `program_final` when the program does not finish) and the
// position where it breaks; and, when no run of the plant lets the program
// finish at all, the program step that can never be taken.
//
// A counter-play is printed only once the MTL reference evaluator (and the
// Golog interpreter, with a program) has confirmed it; the plays are
// seeded, so the same game always gets the same explanation.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gotiga/solver/game/counter_strategy_player.hpp"
#include "gotiga/synthesis/game.hpp"
#include "gotiga/synthesis/run_checker.hpp"

namespace gotiga::synthesis {

// One plant move into a position of the word.
struct CounterPlayMove {
  bool by_controller = false;
  std::string process;   // "Program", "Arm"
  std::string from, to;  // locations
  std::string action;    // the program action of a Program edge, else empty
};

// One position of the timed word, with how the play got there.
struct CounterPlayPosition {
  solver::game::Rational time;
  std::string action;                       // the program action of the step (mtl2ta::Position::action)
  std::vector<std::string> true_atoms;      // the constraints' propositions true here
  std::vector<CounterPlayMove> moves;       // the plant moves since the previous position
  std::vector<std::string> fluent_changes;  // "RAt(m1): true -> false"
};

// The name `violates` has when the play is lost because the program never
// gets to its final state (or, without a program, the goal is never reached).
inline constexpr const char* program_final_name = "program_final";
inline constexpr const char* goal_name = "goal";

struct CounterPlayExplanation {
  std::string violates;  // a constraint's name, program_final_name or goal_name
  std::size_t at = 0;    // the first position from which every prefix of the word violates it
  std::string where;     // the constraint's position in the .mtl file (empty for program_final / goal)
  std::vector<CounterPlayPosition> word;
  std::string ending;            // how the play ended ("objective violated at t=13")
  std::uint64_t seed = 0;        // of the play chosen
  bool program_checked = false;  // the Golog interpreter accepted the program actions
  solver::game::PlayedRun run;   // the play itself, for re-simulation
};

// The program can never finish: no run of the game reaches program_final.
struct NeverFinishes {
  std::string step;            // the ground program step ("e_goto(m1,m2)")
  std::string location;        // its statement in the .golog file, "file:line:column" (empty if unknown)
  std::string source, target;  // the program automaton's locations of the edge
  std::string reason;          // one sentence for people
};

struct LossExplanation {
  std::optional<CounterPlayExplanation> counter_play;
  std::size_t plays = 0;    // counter-plays tried
  std::string unconfirmed;  // no counter-play was confirmed: why (for people)
  // A counter-play let the controller win: "no controller" is wrong (a bug of gotiga's).
  bool refuted = false;
  std::optional<NeverFinishes> never_finishes;
};

struct ExplanationOptions {
  std::size_t plays = 128;  // counter-plays tried (seeds 1..plays)
  // Steps per counter-play: a play that long explains little, and checking
  // every position where it could end costs the evaluator the cube of its length.
  std::size_t max_steps = 300;
  // No further play once the plays so far took this many steps in all (a
  // budget in steps, not seconds, so that the choice is the same every run).
  std::size_t max_total_steps = 10'000;
  double controller_move = 0.5;      // how often the random controller moves now rather than waits
  std::size_t max_states = 200'000;  // per model-checking query of the never-finishes check
  std::size_t max_queries = 64;      // reachability queries of that check
};

// Explains a lost game (result.winning == false, no limit). `checker` must
// have been built on `game` before `graph`.
LossExplanation explain_loss(Game& game, RunChecker& checker, solver::ZoneGraph& graph,
                             const solver::game::Objective& objective, const solver::game::GameResult& result,
                             const ExplanationOptions& options = {});

// The first position from which every prefix of `word` violates `formula`
// (the word itself must violate it).
std::size_t violation_position(const mtl2ta::Formula& formula, const mtl2ta::TimedWord& word);

}  // namespace gotiga::synthesis
