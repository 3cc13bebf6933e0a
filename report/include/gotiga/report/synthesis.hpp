#pragma once
// What `gotiga synth` prints about a solved synthesis game: the parts of the
// game and their sizes, the verdict, the times, the files written, the
// controller's re-verification and the strategy; as text or as JSON.

#include <string>
#include <vector>

#include "gotiga/report/controller.hpp"
#include "gotiga/solver/game/time_optimal.hpp"
#include "gotiga/synthesis/exactness.hpp"
#include "gotiga/synthesis/game.hpp"
#include "gotiga/synthesis/loss_explanation.hpp"

namespace gotiga::report {

struct SynthReport {
  const synthesis::Game& game;
  bool winning = false;
  std::string limit;  // non-empty: undecided, past this resource limit
  std::size_t states = 0;
  struct Seconds {
    double unfold = 0, compose = 0, solve = 0, total = 0;
  } seconds;
  long peak_memory_kib = 0;
  const std::vector<std::string>& written;
  const ControllerReport& controller;
  std::string strategy_format;  // "", "text", "json" or "dot"
  const std::string& strategy;  // the strategy in that format
  std::size_t omitted = 0;      // text: states the strategy leaves out
  // Bounded-obligation observers: whether the verdict is exact (null: not decided).
  const synthesis::Exactness* exactness = nullptr;
  bool obligations_default = true;  // K was not given
  std::string advice;  // JSON: non-empty when the verdict is not final (the text says so as UNDECIDED)
  const solver::game::SolvedTimeOptimal* fastest = nullptr;  // the fastest controller's time-optimal game
  const synthesis::LossExplanation* loss = nullptr;          // a lost game: why (report/loss_explanation.hpp)
};

std::string synth_json(const SynthReport& report, int exit_code);

// The text in the order it is printed: `summary`, `errors` (stderr),
// `written`, `strategy` (stdout).
struct SynthText {
  std::string summary, errors, written, strategy;
};
SynthText synth_text(const SynthReport& report);

}  // namespace gotiga::report
