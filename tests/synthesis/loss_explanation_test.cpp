// synthesis::explain_loss (synthesis/loss_explanation.hpp): the counter-play
// of a lost game names the constraint the environment breaks and where, and
// every printed counter-play is a violating timed word by the MTL reference
// evaluator (rebuilt here from what is printed) and a run of the plant
// (re-simulated here on exact clocks); a program that can never finish is
// named by its step and the step's statement in the .golog file.

#include "gotiga/synthesis/loss_explanation.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "cli/pipeline_generator.hpp"
#include "gotiga/golog/interpreter.hpp"
#include "gotiga/mtl2ta/grounding.hpp"
#include "gotiga/mtl2ta/parser.hpp"
#include "gotiga/synthesis/run.hpp"
#include "gotiga/synthesis/strategy_reach.hpp"
#include "support/never_finishes.hpp"

namespace gotiga::synthesis {
namespace {

namespace game = solver::game;

const std::string examples = std::string(GOTIGA_SOURCE_DIR) + "/examples/";

struct Lost {
  std::unique_ptr<Game> game;
  Outcome outcome;
};

Lost solve_explained(const Inputs& inputs, std::size_t max_states = 0) {
  Lost l;
  models::Diagnostics diagnostics;
  l.game = std::make_unique<Game>(build_game(inputs, diagnostics));
  Request request;
  request.options.solver.max_states = max_states;
  request.explain_loss = true;
  l.outcome = run(*l.game, request);
  return l;
}

mtl2ta::TimedWord word_of(const CounterPlayExplanation& e) {
  mtl2ta::TimedWord word;
  for (const auto& p : e.word)
    word.push_back(
        {mtl2ta::Time(p.time.num, p.time.den), {p.true_atoms.begin(), p.true_atoms.end()}, p.action});
  return word;
}

mtl2ta::TimedWord prefix(const mtl2ta::TimedWord& word, std::size_t last) {
  return {word.begin(), word.begin() + static_cast<long>(last + 1)};
}

game::Rational sum(const game::Rational& a, const game::Rational& b) {
  return game::Rational::of(a.num * b.den + b.num * a.den, a.den * b.den);
}

// `v` after `delay` time units, on a common power-of-two denominator.
game::ClockValuation delayed(const game::ClockValuation& v, const game::Rational& delay) {
  game::ClockValuation out;
  out.denominator = std::max(v.denominator, delay.den);
  const std::int64_t scale = out.denominator / v.denominator;
  const std::int64_t step = delay.num * (out.denominator / delay.den);
  for (std::size_t k = 0; k < v.numerators.size(); ++k)
    out.numerators.push_back(k == 0 ? 0 : v.numerators[k] * scale + step);
  return out;
}

// Re-plays `run` on the plant: every step leaves the state the previous one
// reached, after its delay within the source's invariant, by a transition
// enabled there, into a valuation where each clock kept its value or was
// reset to an integer, inside the target's invariant. "" or what is wrong.
std::string resimulate(solver::ZoneGraph& graph, const game::PlayedRun& run) {
  solver::DiscreteId state = run.initial;
  game::ClockValuation v = run.initial_valuation;
  game::Rational time;
  if (!game::contains(graph.invariant(state), v)) return "the initial valuation breaks the invariant";
  for (std::size_t k = 0; k < run.steps.size(); ++k) {
    const game::PlayedStep& step = run.steps[k];
    const std::string at = "step " + std::to_string(k + 1) + ": ";
    if (step.source != state) return at + "does not leave the state the previous step reached";
    time = sum(time, step.delay);
    if (!(time == step.time)) return at + "its time is not the sum of the delays";
    const game::ClockValuation before = delayed(v, step.delay);
    if (!game::contains(graph.invariant(state), before)) return at + "the delay breaks the invariant";
    const auto& transitions = graph.transitions(state);
    if (step.transition >= transitions.size()) return at + "no such transition";
    const solver::Transition& t = transitions[step.transition];
    if (!game::contains(graph.enabled(t), before)) return at + "the transition is not enabled";
    if (t.target != step.target) return at + "the target is not the transition's";
    const game::ClockValuation& after = step.valuation;
    if (after.numerators.size() != before.numerators.size()) return at + "clock count changed";
    for (std::size_t c = 1; c < after.numerators.size(); ++c) {
      const game::Rational kept = before.clock(c), now = after.clock(c);
      if (!(now == kept) && now.den != 1)
        return at + "clock " + std::to_string(c) + " jumped to a non-integer";
    }
    if (!game::contains(graph.invariant(step.target), after)) return at + "the target invariant fails";
    state = step.target;
    v = after;
  }
  return "";
}

// Checks one printed counter-play against the reference evaluator, the Golog
// interpreter and the plant. "" or what is wrong.
std::string check_counter_play(Lost& l) {
  const CounterPlayExplanation& e = *l.outcome.loss->counter_play;
  const mtl2ta::TimedWord word = word_of(e);
  if (word.empty() || e.at >= word.size()) return "position out of the word";
  // The environment won the play: the objective failed, or nobody can move
  // (a play cut at the step limit, with an obligation still open, proves nothing).
  if (e.run.outcome != game::RunOutcome::objective_violated && e.run.outcome != game::RunOutcome::deadlock)
    return std::string("the play ended ") + game::run_outcome_name(e.run.outcome);
  for (std::size_t k = 1; k < word.size(); ++k)
    if (word[k].time < word[k - 1].time) return "time decreases";
  if (e.violates == program_final_name) {
    const golog::Interpreter interpreter(*l.game->program());
    std::vector<golog::StepId> trace;
    for (const auto& p : e.word)
      for (const auto& m : p.moves)
        if (!m.action.empty()) trace.push_back(*interpreter.find_step(m.action));
    const auto r = interpreter.run(trace);
    if (!r.executable || r.trace)
      return "program_final: the actions are not an unfinished run of the program";
    if (e.at + 1 != word.size()) return "program_final is named at a position before the last";
  } else if (e.violates != goal_name) {
    const mtl2ta::Constraint* c = nullptr;
    for (const auto& k : l.game->constraints())
      if (k.name == e.violates) c = &k;
    if (!c) return "no constraint " + e.violates;
    if (mtl2ta::holds(*c->formula, word)) return e.violates + " holds on the word (reference evaluator)";
    for (std::size_t k = e.at; k < word.size(); ++k)
      if (mtl2ta::holds(*c->formula, prefix(word, k)))
        return e.violates + " holds on the prefix up to " + std::to_string(k) + ", after the named position";
    if (e.at > 0 && !mtl2ta::holds(*c->formula, prefix(word, e.at - 1)))
      return e.violates + " already fails on the prefix before the named position";
  }
  return resimulate(*l.outcome.solved.graph, e.run);
}

Inputs slow_arm() {
  Inputs in;
  in.program_file = examples + "carrier-bot/program.golog";
  in.platform_files = {examples + "carrier-bot-slow-arm/arm.xml",
                       examples + "carrier-bot-deadline/watchdog.xml"};
  in.constraints_file = examples + "carrier-bot-deadline/constraints.mtl";
  return in;
}

TEST(ExplainLoss, TheSlowArmLosesTheDeadline) {
  Lost l = solve_explained(slow_arm());
  ASSERT_FALSE(l.outcome.solved.result.winning);
  ASSERT_TRUE(l.outcome.loss);
  ASSERT_TRUE(l.outcome.loss->counter_play) << l.outcome.loss->unconfirmed;
  const CounterPlayExplanation& e = *l.outcome.loss->counter_play;
  EXPECT_EQ(e.violates, "deadline");
  EXPECT_TRUE(e.program_checked);
  // The watchdog expires at 13, the environment's move, at the named position.
  EXPECT_EQ(e.word[e.at].time, game::Rational::of(13, 1));
  ASSERT_FALSE(e.word[e.at].moves.empty());
  EXPECT_FALSE(e.word[e.at].moves.back().by_controller);
  EXPECT_EQ(e.word[e.at].moves.back().process, "Watchdog");
  EXPECT_EQ(check_counter_play(l), "");
  // The program can finish (the slow arm only makes it late).
  EXPECT_FALSE(l.outcome.loss->never_finishes);
}

// What is kept of the slow arm's counter-strategy: the initial state, and
// states entered from a kept one; the rest is counted as left out.
TEST(ReachableStatesOnly, KeepsTheInitialStateAndWhatKeptStatesEnter) {
  Lost l = solve_explained(slow_arm());
  solver::ZoneGraph& graph = *l.outcome.solved.graph;
  const game::Strategy strategy = game::extract_strategy(graph, l.outcome.solved.result);
  std::size_t omitted = 0;
  const game::Strategy kept = reachable_states_only(graph, strategy, omitted);
  EXPECT_EQ(kept.states.size() + omitted, strategy.states.size());
  std::set<solver::DiscreteId> ids;
  for (const auto& s : kept.states) ids.insert(s.discrete);
  EXPECT_TRUE(ids.count(graph.initial_discrete()));
  for (const auto& s : kept.states) {
    if (s.discrete == graph.initial_discrete()) continue;
    bool entered = false;
    for (const auto& from : kept.states)
      for (const auto& t : graph.transitions(from.discrete)) entered |= t.target == s.discrete;
    EXPECT_TRUE(entered) << graph.describe_discrete(s.discrete);
  }
}

TEST(ExplainLoss, IsTheSameEveryRun) {
  Lost a = solve_explained(slow_arm()), b = solve_explained(slow_arm());
  ASSERT_TRUE(a.outcome.loss->counter_play && b.outcome.loss->counter_play);
  EXPECT_EQ(a.outcome.loss->counter_play->seed, b.outcome.loss->counter_play->seed);
  EXPECT_EQ(a.outcome.loss->counter_play->word.size(), b.outcome.loss->counter_play->word.size());
}

TEST(ExplainLoss, AWonGameHasNoExplanation) {
  Inputs in = slow_arm();
  in.platform_files[0] = examples + "carrier-bot/arm.xml";
  Lost l = solve_explained(in);
  ASSERT_TRUE(l.outcome.solved.result.winning);
  EXPECT_FALSE(l.outcome.loss);
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path =
      std::string(::testing::TempDir()) + "loss_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(ExplainLoss, AProgramThatCanNeverFinishNamesTheStepAndItsStatement) {
  Inputs in;
  in.program_file = write_file("drive.golog", gotiga::testing::drive_program);
  in.platform_files = {write_file("battery.xml", gotiga::testing::battery)};
  in.constraints_file = write_file("cool.mtl", "cool: G !Hot\n");
  Lost l = solve_explained(in);
  ASSERT_FALSE(l.outcome.solved.result.winning);
  ASSERT_TRUE(l.outcome.loss && l.outcome.loss->never_finishes);
  const NeverFinishes& never = *l.outcome.loss->never_finishes;
  EXPECT_EQ(never.step, "e_goto(m1,m2)");
  EXPECT_EQ(never.location, in.program_file + ":20:5");
  ASSERT_TRUE(l.outcome.loss->counter_play) << l.outcome.loss->unconfirmed;
  EXPECT_EQ(l.outcome.loss->counter_play->violates, program_final_name);
  EXPECT_EQ(check_counter_play(l), "");
}

TEST(ExplainLoss, ABatteryThatLastsLetsTheProgramFinish) {
  Inputs in;
  in.program_file = write_file("drive2.golog", gotiga::testing::drive_program);
  std::string lasting = gotiga::testing::battery;
  lasting.replace(lasting.find("b &lt;= 4"), 9, "b &lt;= 9");
  in.platform_files = {write_file("battery2.xml", lasting)};
  // Lost only by the constraint: the drive must not end.
  in.constraints_file = write_file("stay.mtl", "stay: G (RAt(m1) | Perf(goto(m1,m2)))\n");
  Lost l = solve_explained(in);
  ASSERT_FALSE(l.outcome.solved.result.winning);
  ASSERT_TRUE(l.outcome.loss);
  EXPECT_FALSE(l.outcome.loss->never_finishes);
  ASSERT_TRUE(l.outcome.loss->counter_play) << l.outcome.loss->unconfirmed;
  EXPECT_EQ(l.outcome.loss->counter_play->violates, "stay");
  EXPECT_EQ(check_counter_play(l), "");
}

mtl2ta::FormulaPtr formula(const std::string& text) {
  models::Diagnostics d;
  mtl2ta::FormulaPtr f = mtl2ta::ground(mtl2ta::parse_formula(text), {}, d);
  d.throw_if_errors();
  return f;
}

mtl2ta::Position at(mtl2ta::Time t, std::set<std::string> atoms) {
  return {t, std::move(atoms), ""};
}

TEST(ViolationPosition, EqualTimeStampsAndTheLastPosition) {
  // The evaluator's G and F are strict (they look at later positions), so
  // each word starts with an empty position 0.
  // Positions at the same instant; q first holds at the last one.
  const mtl2ta::TimedWord same_instant{at(0, {}), at(0, {}), at(0, {}), at(0, {"q"})};
  EXPECT_EQ(violation_position(*formula("G !q"), same_instant), 3u);
  // p at 0 and at 5: the first is answered by q at 1, the last has no future,
  // so only the whole word fails, although the prefix up to 1 fails as well.
  const mtl2ta::TimedWord answered{at(0, {}), at(0, {"p"}), at(1, {"q"}), at(5, {"p"})};
  EXPECT_FALSE(mtl2ta::holds(*formula("G (p -> F[0,2] q)"), prefix(answered, 1)));
  EXPECT_EQ(violation_position(*formula("G (p -> F[0,2] q)"), answered), 3u);
  // Answered too late: every prefix from the p on fails.
  const mtl2ta::TimedWord late{at(0, {}), at(0, {"p"}), at(3, {"q"}), at(3, {})};
  EXPECT_EQ(violation_position(*formula("G (p -> F[0,2] q)"), late), 1u);
  // A bound met exactly (closed) holds; against an open bound it fails from the p on.
  const mtl2ta::TimedWord bound{at(0, {}), at(0, {"p"}), at(2, {"q"}), at(2, {"r"})};
  EXPECT_TRUE(mtl2ta::holds(*formula("G (p -> F[0,2] q)"), bound));
  EXPECT_EQ(violation_position(*formula("G (p -> F[0,2) q)"), bound), 1u);
  EXPECT_EQ(violation_position(*formula("G !r"), bound), 3u);
}

// Random small problems (the pipeline differential test's generator): every
// counter-play printed for a lost one is confirmed by the reference
// evaluator and is a run of the plant.
TEST(ExplainLoss, EveryCounterPlayOfRandomLostProblemsIsConfirmedAndARunOfThePlant) {
  gotiga::testing::PipelineGenerator generator(20261218u);
  const std::string root = std::string(::testing::TempDir()) + "loss_random_" + std::to_string(::getpid());
  std::size_t lost = 0, explained = 0, program_final = 0;
  for (std::size_t k = 0; k < 60 && lost < 20; ++k) {
    const auto instance = generator.next();
    const std::string dir = root + "/" + std::to_string(k);
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/program.golog") << instance.program;
    std::ofstream(dir + "/platform.xml") << instance.platform;
    std::ofstream(dir + "/constraints.mtl") << instance.constraints;
    Inputs in;
    in.program_file = dir + "/program.golog";
    in.platform_files = {dir + "/platform.xml"};
    in.constraints_file = dir + "/constraints.mtl";
    std::optional<Lost> l;
    try {
      l.emplace(solve_explained(in, 50'000));
    } catch (const models::InputError&) {
      continue;  // e.g. a program that can never finish on its own: refused as input
    }
    const auto& result = l->outcome.solved.result;
    if (result.limit || result.winning) continue;
    ++lost;
    ASSERT_TRUE(l->outcome.loss) << dir;
    ASSERT_FALSE(l->outcome.loss->refuted) << dir << ": " << l->outcome.loss->unconfirmed;
    if (!l->outcome.loss->counter_play) continue;
    ++explained;
    program_final += l->outcome.loss->counter_play->violates == program_final_name;
    EXPECT_EQ(check_counter_play(*l), "") << dir << "\n" << instance.program << instance.constraints;
  }
  std::filesystem::remove_all(root);
  EXPECT_GE(lost, 5u);
  EXPECT_GE(explained, lost / 2) << "most lost problems get a confirmed counter-play";
  RecordProperty("lost", static_cast<int>(lost));
  RecordProperty("explained", static_cast<int>(explained));
  RecordProperty("program_final", static_cast<int>(program_final));
}

}  // namespace
}  // namespace gotiga::synthesis
