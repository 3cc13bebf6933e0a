// End-to-end differential test of the whole pipeline (Golog program +
// platform + MTL constraints → verdict and controller), each verdict checked
// by witnesses that share none of the game's encoding:
//   - a controller exists ⇒ `gotiga simulate` plays the strategy against a
//     random environment on exact clocks (several seeds), and every run's
//     timed word keeps every constraint by the MTL reference evaluator, its
//     actions are a run of the program by the Golog interpreter; the closed
//     loop passes the re-check;
//   - no controller ⇒ `gotiga simulate` plays the environment's
//     counter-strategy against a random controller, and no run reaches a
//     position where the program is final and the reference evaluator finds
//     every constraint kept;
//   - both: the exported game solved from its XML, and the backward
//     algorithm, give the same verdict.
// 8 shards × 25 random instances in ctest; GOTIGA_PIPELINE_INSTANCES sets the
// number per shard and GOTIGA_PIPELINE_SEED the base seed for longer runs
// (tests/long/README.md).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "cli/pipeline_generator.hpp"
#include "support/run_command.hpp"

using gotiga::testing::PipelineGenerator;
using gotiga::testing::PipelineInstance;
using gotiga::testing::run_gotiga;

namespace {

std::size_t environment_number(const char* name, std::size_t fallback) {
  const char* v = std::getenv(name);
  return v && *v ? static_cast<std::size_t>(std::strtoull(v, nullptr, 10)) : fallback;
}

bool has(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

struct Tally {
  std::size_t won = 0, lost = 0;
};

class PipelineDifferential : public ::testing::TestWithParam<int> {};

// Writes the instance into `dir` and returns the synth inputs as arguments.
std::string write_instance(const std::string& dir, const PipelineInstance& instance) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/program.golog") << instance.program;
  std::ofstream(dir + "/platform.xml") << instance.platform;
  std::ofstream(dir + "/constraints.mtl") << instance.constraints;
  return "--program '" + dir + "/program.golog' --platform '" + dir + "/platform.xml' --constraints '" + dir +
         "/constraints.mtl'";
}

// A program that can never finish is refused as bad input, and a game
// beyond the state limit is not decided: the generator draws another
// instance then.
constexpr const char* state_limit = " --max-states 50000";
bool redraw(const gotiga::testing::CommandResult& r) {
  // --json reports rejected input on stdout, the log goes to stderr.
  const std::string said = r.err + r.out;
  return (r.exit_code == 2 && has(said, "the program can never finish")) ||
         (r.exit_code == 3 && (has(said, "resource limit") || has(r.out, "\"verdict\": \"undecided\"")));
}

// Checks one instance; returns "" or what went wrong. `won` is set to the
// verdict; `backward_undecided` when the backward algorithm (no covering, so
// far more states than the on-the-fly search) stopped at its state limit:
// that witness then says nothing, and the others still run.
std::string check_instance(const std::string& dir, const std::string& inputs, unsigned seed, bool& won,
                           bool& backward_undecided) {
  auto synth = run_gotiga("synth " + inputs + state_limit + " --json --recheck -o '" + dir + "/game.xml'");
  if (redraw(synth)) return "skip";
  if (synth.exit_code == 3 && has(synth.out, "\"recheck\": {\"status\": \"limit\""))
    return "recheck undecided";
  // A won game's controller is always re-verified, with strict invariants
  // where its strategy must act inside an open time interval
  // (docs/controller.md): only a file could be refused, and none is asked for.
  if (synth.exit_code != 0 && synth.exit_code != 1)
    return "synth exit " + std::to_string(synth.exit_code) + "\n" + synth.err + synth.out;
  won = synth.exit_code == 0;
  if (won && !has(synth.out, "\"recheck\": {\"status\": \"passed\""))
    return "the controller's re-check did not pass\n" + synth.out;
  const int verdict_code = won ? 0 : 1;

  auto solved = run_gotiga("solve '" + dir + "/game.xml'");
  if (solved.exit_code != verdict_code)
    return "the exported game solved from its XML: exit " + std::to_string(solved.exit_code) + "\n" +
           solved.err + solved.out;
  auto backward = run_gotiga("synth " + inputs + " --algorithm backward --max-states 500000");
  backward_undecided =
      backward.exit_code == 3 && has(backward.err + backward.out, "resource limit: more than");
  if (backward.exit_code != verdict_code && !backward_undecided)
    return "the backward algorithm: exit " + std::to_string(backward.exit_code) + "\n" + backward.err +
           backward.out;

  for (unsigned s : {seed, seed + 1}) {
    auto sim = run_gotiga("simulate " + inputs + " --runs 20 --max-steps 400 --seed " + std::to_string(s));
    if (sim.exit_code != verdict_code)
      return "simulate --seed " + std::to_string(s) + ": exit " + std::to_string(sim.exit_code) + "\n" +
             sim.err + sim.out;
  }
  return "";
}

}  // namespace

TEST_P(PipelineDifferential, VerdictsAgreeWithIndependentWitnesses) {
  const std::size_t instances = environment_number("GOTIGA_PIPELINE_INSTANCES", 25);
  const unsigned base = static_cast<unsigned>(environment_number("GOTIGA_PIPELINE_SEED", 20261218));
  const unsigned shard_seed = base + 1000003u * static_cast<unsigned>(GetParam());
  PipelineGenerator generator(shard_seed);
  const std::string root = std::string(::testing::TempDir()) + "pipeline_" + std::to_string(::getpid()) +
                           "_" + std::to_string(GetParam());
  Tally tally;
  std::size_t skipped = 0, undecided = 0, backward_limits = 0;
  for (std::size_t k = 0; k < instances; ++k) {
    const PipelineInstance instance = generator.next();
    const std::string dir = root + "/" + std::to_string(k);
    const std::string inputs = write_instance(dir, instance);
    bool won = false, backward_undecided = false;
    const std::string problem =
        check_instance(dir, inputs, shard_seed + static_cast<unsigned>(k), won, backward_undecided);
    backward_limits += backward_undecided ? 1 : 0;
    if (problem == "skip" && skipped < 4 * instances) {
      ++skipped;
      --k;
      continue;
    }
    if (problem == "recheck undecided") {
      ++undecided;
      std::filesystem::remove_all(dir);
      continue;
    }
    if (!problem.empty()) {
      ADD_FAILURE() << "instance " << k << " of shard " << GetParam() << " (base seed " << base
                    << "), kept in " << dir << ":\n"
                    << problem << "\n--- program.golog\n"
                    << instance.program << "--- platform.xml\n"
                    << instance.platform << "--- constraints.mtl\n"
                    << instance.constraints;
      continue;
    }
    (won ? tally.won : tally.lost)++;
    if (!std::getenv("GOTIGA_PIPELINE_KEEP")) std::filesystem::remove_all(dir);
  }
  std::printf(
      "shard %d: %zu won, %zu lost, %zu redrawn (a program that cannot finish, or over the state limit), %zu "
      "re-checks undecided, %zu backward runs over their state limit\n",
      GetParam(), tally.won, tally.lost, skipped, undecided, backward_limits);
  // Both verdicts occur, so neither witness is idle.
  EXPECT_GE(tally.won, instances / 8) << "won " << tally.won << ", lost " << tally.lost;
  EXPECT_GE(tally.lost, instances / 8) << "won " << tally.won << ", lost " << tally.lost;
  std::error_code ignored;  // failed instances stay for inspection
  if (!std::getenv("GOTIGA_PIPELINE_KEEP")) std::filesystem::remove(root, ignored);
}

INSTANTIATE_TEST_SUITE_P(Shards, PipelineDifferential, ::testing::Range(0, 8));
