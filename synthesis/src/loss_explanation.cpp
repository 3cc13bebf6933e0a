#include "gotiga/synthesis/loss_explanation.hpp"

#include <algorithm>
#include <deque>
#include <map>
#include <tuple>

#include "gotiga/golog/interpreter.hpp"
#include "gotiga/solver/game/strategy.hpp"
#include "gotiga/synthesis/obligation_choice.hpp"

namespace gotiga::synthesis {

namespace game = solver::game;
namespace lang = models::language;

std::size_t violation_position(const mtl2ta::Formula& formula, const mtl2ta::TimedWord& word) {
  auto prefix_holds = [&](std::size_t last) {
    return mtl2ta::holds(formula,
                         mtl2ta::TimedWord(word.begin(), word.begin() + static_cast<long>(last + 1)));
  };
  std::size_t at = word.size() - 1;
  while (at > 0 && !prefix_holds(at - 1)) --at;
  return at;
}

namespace {

// The word of `run` with the plant moves and fluent changes into each
// position, positions taken exactly where RunChecker::check takes them.
std::vector<CounterPlayPosition> positions_of(solver::ZoneGraph& graph, RunChecker& checker,
                                              const game::PlayedRun& run) {
  const auto& system = graph.system();
  std::vector<CounterPlayPosition> word;
  std::vector<bool> previous_fluents;
  std::vector<CounterPlayMove> pending;
  const std::vector<std::string> fluent_names = checker.fluent_names();
  auto add = [&](solver::DiscreteId state, const game::Rational& time) {
    CounterPlayPosition p;
    p.time = time;
    p.action = word.empty() ? "" : checker.program_action(graph, state);
    p.moves = std::move(pending);
    pending.clear();
    const std::vector<bool> fluents = checker.fluent_values(graph, state);
    if (!word.empty())
      for (std::size_t i = 0; i < fluents.size(); ++i)
        if (fluents[i] != previous_fluents[i])
          p.fluent_changes.push_back(fluent_names[i] + ": " + (previous_fluents[i] ? "true" : "false") +
                                     " -> " + (fluents[i] ? "true" : "false"));
    previous_fluents = fluents;
    word.push_back(std::move(p));
  };
  if (checker.settled(graph, run.initial)) add(run.initial, game::Rational{});
  for (const auto& step : run.steps) {
    if (!checker.is_observer_step(graph, step)) {
      for (const auto& e : graph.transitions(step.source)[step.transition].edges) {
        if (checker.is_observer_process(e.process)) continue;
        const auto& process = system.processes[static_cast<std::size_t>(e.process)];
        const auto& edge = process.edges[static_cast<std::size_t>(e.edge)];
        CounterPlayMove move{step.by_controller, process.name,
                             process.locations[static_cast<std::size_t>(edge.source)].name,
                             process.locations[static_cast<std::size_t>(edge.target)].name, ""};
        if (process.name == "Program") move.action = checker.program_action(graph, step.target);
        pending.push_back(std::move(move));
      }
    }
    if (checker.settled(graph, step.target)) add(step.target, step.time);
  }
  if (!checker.settled(graph, run.final_state)) add(run.final_state, run.end_time);
  return word;
}

// The program is not final (or the goal does not hold) where the play ends,
// and the Golog interpreter agrees for the program.
bool unfinished(const Game& game, const CounterPlayCheck& check) {
  if (check.run.may_end.empty() || check.run.may_end.back()) return false;
  if (!game.program()) return true;
  const golog::Interpreter interpreter(*game.program());
  std::vector<golog::StepId> trace;
  for (const auto& name : check.run.program_actions) {
    const auto id = interpreter.find_step(name);
    if (!id) return false;
    trace.push_back(*id);
  }
  const golog::Interpreter::Result r = interpreter.run(trace);
  return r.executable && !r.trace;
}

struct Candidate {
  CounterPlayExplanation explanation;
  // Lower is better: the break is the environment's doing; it breaks one
  // constraint (the clearest explanation), then several, then only the
  // program's end; the controller got furthest in the program; the word is
  // shortest; the seed is lowest.
  std::tuple<bool, int, long, std::size_t, std::uint64_t> rank;
};

std::optional<Candidate> confirmed(Game& game, RunChecker& checker, solver::ZoneGraph& graph,
                                   const game::CounterPlay& play, const CounterPlayCheck& check,
                                   std::uint64_t seed) {
  if (check.refutes() || !check.run.fluent_mismatches.empty()) return std::nullopt;
  const mtl2ta::TimedWord& word = check.run.word;
  if (word.empty()) return std::nullopt;
  CounterPlayExplanation e;
  const bool violated = play.outcome == game::CounterPlayOutcome::violated;
  if (violated && !check.violated.empty()) {
    // The constraint that breaks first; ties go to the one listed first.
    bool found = false;
    for (const auto& c : game.constraints()) {
      if (std::find(check.violated.begin(), check.violated.end(), c.name) == check.violated.end()) continue;
      const std::size_t at = violation_position(*c.formula, word);
      if (!found || at < e.at) {
        e.violates = c.name;
        e.at = at;
        e.where = c.where.to_string();
        found = true;
      }
    }
  } else if (!violated && game::environment_won(play) && unfinished(game, check)) {
    e.violates = game.program() ? program_final_name : goal_name;
    e.at = word.size() - 1;
  } else {
    return std::nullopt;
  }
  e.word = positions_of(graph, checker, play.run);
  if (e.word.size() != word.size()) return std::nullopt;  // positions disagree: do not print it
  for (std::size_t k = 0; k < word.size(); ++k)
    e.word[k].true_atoms.assign(word[k].true_atoms.begin(), word[k].true_atoms.end());
  e.ending = std::string(game::run_outcome_name(play.run.outcome)) + " at t=" + play.run.end_time.to_string();
  e.seed = seed;
  e.program_checked = check.run.program_checked;
  e.run = play.run;
  const bool by_controller = std::any_of(e.word[e.at].moves.begin(), e.word[e.at].moves.end(),
                                         [](const CounterPlayMove& m) { return m.by_controller; });
  const auto progress = static_cast<long>(check.run.program_actions.size());
  Candidate c{std::move(e), {}};
  const int breaks = check.violated.size() == 1 ? 0 : check.violated.empty() ? 2 : 1;
  c.rank = {by_controller, breaks, -progress, word.size(), seed};
  return c;
}

// The program automaton's location k in the game's network.
std::string location_predicate(std::size_t k) {
  return "Program.L" + std::to_string(k);
}

std::optional<NeverFinishes> never_finishes(const Game& game, const ExplanationOptions& options) {
  const golog::Unfolding* unfolding = game.unfolding();
  if (!game.program() || !unfolding) return std::nullopt;
  // A fresh copy of the network: the game's checked system already has a zone graph on it.
  const models::Network network = game.network();
  models::Diagnostics diagnostics;
  lang::CheckedSystem system = lang::check_network(network, diagnostics);
  if (diagnostics.has_errors()) return std::nullopt;
  auto reachable = [&](const std::string& predicate) -> std::optional<bool> {
    const solver::CheckResult r = check_reachable(system, predicate, "<program_final>", options.max_states);
    if (r.verdict == solver::Verdict::limit_reached) return std::nullopt;
    return r.verdict == solver::Verdict::satisfied;
  };
  const std::optional<bool> finishes = reachable("program_final");
  if (!finishes || *finishes) return std::nullopt;

  // Locations of the program automaton from which a final one can be reached.
  const std::size_t n = unfolding->configurations.size();
  std::vector<bool> to_final(n, false);
  for (std::size_t k = 0; k < n; ++k) to_final[k] = unfolding->configurations[k].final;
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& t : unfolding->transitions)
      if (!to_final[t.source] && to_final[t.target]) changed = to_final[t.source] = true;
  }
  // Breadth first along edges the game takes: the first edge from a
  // reachable location towards a final one whose target no run reaches.
  std::map<std::size_t, bool> known;
  auto location_reachable = [&](std::size_t k) -> std::optional<bool> {
    if (auto it = known.find(k); it != known.end()) return it->second;
    const auto r = reachable(location_predicate(k));
    if (r) known[k] = *r;
    return r;
  };
  std::deque<std::size_t> queue{0};
  std::vector<bool> queued(n, false);
  queued[0] = true;
  std::size_t queries = 0;
  while (!queue.empty() && queries < options.max_queries) {
    const std::size_t s = queue.front();
    queue.pop_front();
    for (const auto& t : unfolding->transitions) {
      if (t.source != s || !to_final[t.target]) continue;
      ++queries;
      const std::optional<bool> target = location_reachable(t.target);
      if (!target) return std::nullopt;
      if (*target) {
        if (!queued[t.target]) queue.push_back(t.target);
        queued[t.target] = true;
        continue;
      }
      NeverFinishes result;
      const golog::Theory& theory = *game.program()->theory;
      result.step = theory.step_name(t.step);
      if (auto it = game.program()->step_statements.find(t.step);
          it != game.program()->step_statements.end() && !it->second.empty())
        result.location = it->second.front().to_string();
      result.source = "L" + std::to_string(t.source);
      result.target = "L" + std::to_string(t.target);
      result.reason =
          "no run of the program with the platform reaches program_final (model checked: E<> "
          "program_final is not satisfied); the step " +
          result.step + " from " + location_predicate(t.source) +
          " (reachable) is never taken: " + location_predicate(t.target) + " is unreachable";
      return result;
    }
  }
  return std::nullopt;
}

}  // namespace

LossExplanation explain_loss(Game& game, RunChecker& checker, solver::ZoneGraph& graph,
                             const game::Objective& objective, const game::GameResult& result,
                             const ExplanationOptions& options) {
  LossExplanation explanation;
  const game::Strategy strategy = game::extract_strategy(graph, result);
  game::CounterStrategyPlayer player(graph, objective, result, strategy);
  game::CounterPlayOptions play_options;
  play_options.max_steps = options.max_steps;
  play_options.controller_move = options.controller_move;
  std::optional<Candidate> best;
  const game::SeededPlayCounts counts =
      game::play_seeded(player, play_options, options.plays, options.max_total_steps,
                        [&](std::uint64_t seed, game::CounterPlay& play) {
                          // Only a play the environment has won explains the loss; only those are checked.
                          std::optional<CounterPlayCheck> check;
                          if (game::environment_won(play))
                            check.emplace(checker.check_counter_play(
                                graph, play.run, play.outcome == game::CounterPlayOutcome::violated));
                          if (game::refutes_verdict(play.outcome) || (check && check->refutes())) {
                            explanation.refuted = true;
                            explanation.unconfirmed = game::refutation_text(seed, play);
                            best.reset();
                            return false;
                          }
                          if (!check) return true;
                          std::optional<Candidate> c = confirmed(game, checker, graph, play, *check, seed);
                          if (c && (!best || c->rank < best->rank)) best = std::move(c);
                          return true;
                        });
  explanation.plays = counts.plays;
  if (best) {
    explanation.counter_play = std::move(best->explanation);
  } else if (!explanation.refuted) {
    explanation.unconfirmed = "none of " + std::to_string(explanation.plays) +
                              " counter-plays was confirmed by the reference evaluator" +
                              (game.program() ? " and the Golog interpreter" : "") + " (" +
                              std::to_string(counts.zeno) + " Zeno, " + std::to_string(counts.cut) +
                              " cut at " + std::to_string(options.max_steps) + " steps)";
  }
  explanation.never_finishes = never_finishes(game, options);
  return explanation;
}

}  // namespace gotiga::synthesis
