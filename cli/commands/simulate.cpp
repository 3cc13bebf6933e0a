// `gotiga simulate`: solves a game, then plays the controller's strategy
// against a random environment (random delays within invariants, random
// uncontrollable moves, ties to the environment) on exact rational clocks and
// checks every run: the objective; for synthesis games also every MTL
// constraint on the run's timed word (reference evaluator) and the program
// actions against the Golog interpreter (docs/simulation.md).

#include <spdlog/spdlog.h>

#include <chrono>
#include <iostream>
#include <map>
#include <random>

#include "gotiga/cli/command.hpp"
#include "gotiga/cli/limit_options.hpp"
#include "gotiga/cli/model_input.hpp"
#include "gotiga/cli/synthesis_input.hpp"
#include "gotiga/models/text.hpp"
#include "gotiga/solver/game/counter_strategy_player.hpp"
#include "gotiga/solver/game/solve_query.hpp"
#include "gotiga/solver/game/strategy.hpp"
#include "gotiga/solver/game/strategy_player.hpp"
#include "gotiga/synthesis/run_checker.hpp"

namespace gotiga::cli {
namespace {

namespace lang = models::language;
namespace game = solver::game;
using synthesis::CounterPlayCheck;
using synthesis::RunCheck;
using synthesis::RunChecker;

struct Summary {
  std::size_t runs = 0, steps = 0, positions = 0, failed_runs = 0;
  std::size_t goal = 0, safe = 0;
  // How varied the environment was: its moves, ties, steps at fractional instants.
  std::size_t environment_moves = 0, preemptions = 0, fractional = 0;
  std::map<std::string, std::size_t> objective_failures;  // by outcome
  std::map<std::string, std::size_t> constraint_violations;
  std::size_t not_a_trace = 0, fluent_mismatch = 0, stuck_in_observers = 0, timelocks = 0;
  std::size_t pending_at_end = 0;  // safety runs: obligations open when the run stops (not violations)
  std::optional<std::size_t> first_failure;
  std::string first_failure_text, first_failure_reason;
};

struct CounterPlaySettings {
  std::size_t runs = 0;
  std::uint64_t seed = 1;
  std::size_t max_steps = 0;
  bool json = false;
  std::optional<std::size_t> show;
  double solve_seconds = 0;
};

// A lost game: the environment's counter-strategy against a random
// controller. Every run must keep the controller from winning: by the
// objective, and for synthesis games by the reference evaluator at every
// position where the play may end. Exit 1 (lost) if all do, 3 if a run
// refutes the verdict (a gotiga bug).
int simulate_counter_plays(solver::ZoneGraph& graph, const game::Objective& objective,
                           const game::GameResult& result, const lang::CheckedQuery& query,
                           RunChecker* checker, const std::vector<mtl2ta::Constraint>& constraints,
                           const CounterPlaySettings& settings) {
  const game::Strategy strategy = game::extract_strategy(graph, result);
  game::CounterStrategyPlayer player(graph, objective, result, strategy);
  game::CounterPlayOptions options;
  options.max_steps = settings.max_steps;
  std::mt19937_64 random(settings.seed);
  std::size_t steps = 0, positions = 0, violated = 0, unfinished = 0, zeno = 0, refuted = 0;
  std::map<std::string, std::size_t> by_constraint;
  std::optional<std::size_t> first_refutation;
  std::string refutation_text;
  std::string shown;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t r = 0; r < settings.runs; ++r) {
    const game::CounterPlay play = player.play(random, options);
    steps += play.run.steps.size();
    violated += play.outcome == game::CounterPlayOutcome::violated;
    unfinished += play.outcome == game::CounterPlayOutcome::goal_not_reached;
    zeno += play.outcome == game::CounterPlayOutcome::zeno;
    std::vector<std::string> reasons;
    if (game::refutes_verdict(play.outcome))
      reasons.push_back(std::string("the run ") + game::counter_play_outcome_name(play.outcome) + ": " +
                        play.run.message);
    std::optional<CounterPlayCheck> check;
    if (checker) {
      check =
          checker->check_counter_play(graph, play.run, play.outcome == game::CounterPlayOutcome::violated);
      positions += check->run.word.size();
      for (const auto& c : check->violated) ++by_constraint[c];
      if (check->satisfied_end)
        reasons.push_back(
            "the play could end at position " + std::to_string(*check->satisfied_end) +
            " with every constraint kept (reference evaluator): a controller would win this run");
      if (check->violation_unconfirmed)
        reasons.push_back("the observers report a violation that the reference evaluator does not find");
      if (!check->run.program_trace_ok) reasons.push_back("program: " + check->run.program_reason);
    }
    const std::string text = checker ? "plant steps:\n" + checker->plant_steps_text(graph, play.run) +
                                           "timed word:\n" + RunChecker::word_text(check->run.word)
                                     : game::describe_run(graph, play.run);
    if (settings.show && *settings.show == r + 1) shown = text;
    if (reasons.empty()) continue;
    ++refuted;
    if (!first_refutation) {
      first_refutation = r;
      for (const auto& reason : reasons) refutation_text += reason + "\n";
      refutation_text += text;
    }
  }
  const double play_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const int code = refuted == 0 ? exit_not_satisfied : exit_internal;
  if (settings.json) {
    std::cout << "{\n  \"query\": " << models::json_quoted(models::one_line(query.formula))
              << ",\n  \"winning\": false"
              << ",\n  \"counter_plays\": {\"runs\": " << settings.runs << ", \"seed\": " << settings.seed
              << ", \"steps\": " << steps << ", \"positions\": " << positions
              << ", \"violated\": " << violated << ", \"goal_not_reached\": " << unfinished
              << ", \"zeno\": " << zeno << ", \"refuted\": " << refuted << ", \"constraint_violations\": {";
    bool first = true;
    for (const auto& [k, n] : by_constraint) {
      std::cout << (first ? "" : ", ") << models::json_quoted(k) << ": " << n;
      first = false;
    }
    std::cout << "}";
    if (first_refutation)
      std::cout << ", \"first_refutation\": {\"run\": " << *first_refutation + 1
                << ", \"text\": " << models::json_quoted(refutation_text) << "}";
    std::cout << "},\n  \"solve_seconds\": " << settings.solve_seconds
              << ",\n  \"simulate_seconds\": " << play_seconds << ",\n  \"exit_code\": " << code << "\n}\n";
    return code;
  }
  std::cout << "Query: " << models::one_line(query.formula) << "\n"
            << "The game is lost: no controller exists. The environment's counter-strategy played against a "
               "random controller:\n";
  std::cout << "Simulated " << settings.runs << " counter-plays (seed " << settings.seed << "): " << steps
            << " steps";
  if (checker) std::cout << ", " << positions << " timed-word positions";
  std::cout << "\n  objective: " << violated << " violated, " << unfinished
            << " never reached the goal (cut at the step limit, or nobody could move)\n";
  if (zeno > 0)
    std::cout << "  " << zeno
              << " kept the controller out only by environment moves at ever shorter intervals (Zeno): the "
                 "game is lost under TIGA's semantics, which does not require time to diverge\n";
  if (checker) {
    std::cout << "  constraints (MTL reference evaluator): runs violating";
    for (std::size_t i = 0; i < constraints.size(); ++i) {
      auto it = by_constraint.find(constraints[i].name);
      std::cout << (i == 0 ? " " : ", ") << constraints[i].name << ": "
                << (it == by_constraint.end() ? 0 : it->second);
    }
    std::cout << (constraints.empty() ? " none (no constraints)" : "") << "\n";
  }
  if (!shown.empty()) std::cout << "Counter-play " << *settings.show << ":\n" << shown;
  if (first_refutation)
    std::cout << refuted << " of " << settings.runs
              << " counter-plays REFUTE the verdict (a gotiga bug). First: #" << *first_refutation + 1 << "\n"
              << refutation_text;
  else
    std::cout << "Every counter-play keeps the controller from winning.\n";
  return code;
}

int simulate(const po::variables_map& vm) {
  const long runs = vm["runs"].as<long>();
  if (runs <= 0) throw models::InputError({}, "--runs must be positive, got " + std::to_string(runs));
  const std::uint64_t seed = vm["seed"].as<std::uint64_t>();
  const long max_steps = vm["max-steps"].as<long>();
  if (max_steps <= 0)
    throw models::InputError({}, "--max-steps must be positive, got " + std::to_string(max_steps));
  const bool json = vm.count("json") > 0;
  std::optional<std::size_t> show;
  if (vm.count("show")) {
    const long k = vm["show"].as<long>();
    if (k <= 0 || k > runs) throw models::InputError({}, "--show must name a run from 1 to --runs");
    show = static_cast<std::size_t>(k);
  }
  const bool all_steps = vm.count("all-steps") > 0;
  const bool synthesis_inputs_given = vm.count("program") || vm.count("platform") || vm.count("constraints");
  if (synthesis_inputs_given && vm.count("model"))
    throw models::InputError({},
                             "give either MODEL.xml (a TIGA model) or --program/--platform/--constraints "
                             "(a synthesis game), not both");
  if (!synthesis_inputs_given && !vm.count("model"))
    throw models::InputError({}, "nothing to simulate: give MODEL.xml or --program/--platform/--constraints");

  // The game: a synthesis game or a query of a TIGA model.
  std::optional<synthesis::Game> synth;
  std::unique_ptr<CheckedModel> model;
  const lang::CheckedSystem* system = nullptr;
  const lang::CheckedQuery* query = nullptr;
  std::optional<RunChecker> checker;
  if (synthesis_inputs_given) {
    synth.emplace(build_game_reporting(synthesis_inputs(vm)));
    checker.emplace(*synth);  // compiles into the system: before the zone graph
    system = &synth->system();
    query = &synth->objective();
  } else {
    const auto path = vm["model"].as<std::string>();
    model = load_checked_model(path, vm.count("queries") ? vm["queries"].as<std::string>() : "");
    std::optional<int> number;
    if (vm.count("query")) number = vm["query"].as<int>();
    for (const auto* q : select_queries(*model, number, path))
      if (lang::is_control_query(q->kind)) {
        query = q;
        break;
      }
    if (!query)
      throw models::InputError({}, number ? "query " + std::to_string(*number) + " of " + path +
                                                " is not a control: query (only strategies can be simulated)"
                                          : path + " has no control: query to simulate");
    system = &model->system;
  }
  game::check_game_restrictions(*system);

  game::QueryOptions query_options;
  query_options.max_successors = vm["max-successors"].as<std::size_t>();
  game::SolvedQuery solved = game::solve_query(*system, *query, query_options);
  solver::ZoneGraph& graph = *solved.graph;
  const game::Objective& objective = solved.objective;
  const game::GameResult& result = solved.result;
  const double solve_seconds = solved.seconds;
  if (!result.winning) {
    CounterPlaySettings settings{
        static_cast<std::size_t>(runs), seed, static_cast<std::size_t>(max_steps), json, show, solve_seconds};
    return simulate_counter_plays(graph, objective, result, *query, checker ? &*checker : nullptr,
                                  synth ? synth->constraints() : std::vector<mtl2ta::Constraint>{}, settings);
  }
  const game::Strategy strategy = game::extract_strategy(graph, result);
  game::StrategyPlayer player(graph, objective, strategy);
  game::PlayOptions play_options;
  play_options.max_steps = static_cast<std::size_t>(max_steps);
  std::mt19937_64 random(seed);
  spdlog::info("solved in {:.3f} s ({} symbolic states); playing {} runs", solve_seconds, result.states,
               runs);

  Summary summary;
  const auto play_start = std::chrono::steady_clock::now();
  for (long r = 0; r < runs; ++r) {
    const game::PlayedRun run = player.play(random, play_options);
    ++summary.runs;
    summary.steps += run.steps.size();
    for (const auto& step : run.steps) {
      summary.environment_moves += !step.by_controller;
      summary.preemptions += step.preempted;
      summary.fractional += step.time.den != 1;
    }
    std::vector<std::string> reasons;
    if (run.outcome == game::RunOutcome::goal_reached) ++summary.goal;
    if (!run.failed() && run.outcome != game::RunOutcome::goal_reached) ++summary.safe;
    if (run.outcome == game::RunOutcome::safe_deadlock) ++summary.timelocks;
    if (run.failed()) {
      ++summary.objective_failures[game::run_outcome_name(run.outcome)];
      reasons.push_back(std::string("objective: ") + game::run_outcome_name(run.outcome) + ": " +
                        run.message);
    }
    std::optional<RunCheck> check;
    if (checker) {
      check = checker->check(graph, run, run.outcome == game::RunOutcome::goal_reached);
      summary.positions += check->word.size();
      for (const auto& c : check->violated) {
        ++summary.constraint_violations[c];
        reasons.push_back("constraint " + c + " is violated by the timed word (reference evaluator)");
      }
      if (!check->pending.empty()) ++summary.pending_at_end;
      if (check->stuck_in_observers) {
        ++summary.stuck_in_observers;
        reasons.push_back(
            "timelock inside the observers' zero-time evaluation of the last step: the strategy never lets "
            "the "
            "observers record it (time cannot pass, so the run cannot go on)");
      }
      if (!check->program_trace_ok) {
        ++summary.not_a_trace;
        reasons.push_back("program: " + check->program_reason);
      }
      if (!check->fluent_mismatches.empty()) {
        ++summary.fluent_mismatch;
        std::string m;
        for (const auto& f : check->fluent_mismatches) m += (m.empty() ? "" : "; ") + f;
        reasons.push_back("final fluents differ from the Golog interpreter's: " + m);
      }
    }
    if (show && *show == static_cast<std::size_t>(r + 1) && !json) {
      std::cout << "Run " << r + 1 << ":\n";
      if (!checker || all_steps)
        std::cout << game::describe_run(graph, run);
      else
        std::cout << "plant steps:\n" << checker->plant_steps_text(graph, run);
      if (checker) std::cout << "timed word:\n" << RunChecker::word_text(check->word);
    }
    if (reasons.empty()) continue;
    ++summary.failed_runs;
    if (summary.first_failure) continue;
    summary.first_failure = static_cast<std::size_t>(r);
    for (const auto& reason : reasons)
      summary.first_failure_reason += (summary.first_failure_reason.empty() ? "" : "\n") + reason;
    if (checker) {
      summary.first_failure_text = "plant steps:\n" + checker->plant_steps_text(graph, run) +
                                   "timed word:\n" + RunChecker::word_text(check->word);
      std::string actions;
      for (const auto& a : check->program_actions) actions += (actions.empty() ? "" : ", ") + a;
      summary.first_failure_text +=
          "program actions: " + (actions.empty() ? std::string("none") : actions) + "\n";
    } else {
      summary.first_failure_text = game::describe_run(graph, run);
    }
  }
  const double play_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - play_start).count();
  const int code = summary.failed_runs == 0 ? exit_success : exit_not_satisfied;

  std::size_t objective_failed = 0, violations = 0;
  for (const auto& [k, n] : summary.objective_failures) objective_failed += n;
  for (const auto& [k, n] : summary.constraint_violations) violations += n;
  if (json) {
    std::cout << "{\n  \"query\": " << models::json_quoted(models::one_line(query->formula))
              << ",\n  \"winning\": true"
              << ",\n  \"runs\": " << summary.runs << ",\n  \"seed\": " << seed
              << ",\n  \"steps\": " << summary.steps << ",\n  \"positions\": " << summary.positions
              << ",\n  \"environment_moves\": " << summary.environment_moves
              << ",\n  \"preemptions\": " << summary.preemptions
              << ",\n  \"fractional_steps\": " << summary.fractional
              << ",\n  \"goal_reached\": " << summary.goal << ",\n  \"safe\": " << summary.safe
              << ",\n  \"failed_runs\": " << summary.failed_runs << ",\n  \"objective_failures\": {";
    bool first = true;
    for (const auto& [k, n] : summary.objective_failures) {
      std::cout << (first ? "" : ", ") << models::json_quoted(k) << ": " << n;
      first = false;
    }
    std::cout << "},\n  \"constraint_violations\": {";
    first = true;
    for (const auto& [k, n] : summary.constraint_violations) {
      std::cout << (first ? "" : ", ") << models::json_quoted(k) << ": " << n;
      first = false;
    }
    std::cout << "},\n  \"not_a_program_trace\": " << summary.not_a_trace
              << ",\n  \"fluent_mismatches\": " << summary.fluent_mismatch
              << ",\n  \"stuck_in_observers\": " << summary.stuck_in_observers
              << ",\n  \"timelocks\": " << summary.timelocks
              << ",\n  \"pending_at_end\": " << summary.pending_at_end
              << ",\n  \"solve_seconds\": " << solve_seconds << ",\n  \"simulate_seconds\": " << play_seconds;
    if (summary.first_failure)
      std::cout << ",\n  \"first_failure\": {\"run\": " << *summary.first_failure + 1
                << ", \"reason\": " << models::json_quoted(summary.first_failure_reason)
                << ", \"run_text\": " << models::json_quoted(summary.first_failure_text) << "}";
    std::cout << ",\n  \"exit_code\": " << code << "\n}\n";
    return code;
  }
  std::cout << "Query: " << models::one_line(query->formula) << "\n";
  std::cout << "Simulated " << summary.runs << " runs (seed " << seed << "): " << summary.steps << " steps";
  if (checker) std::cout << ", " << summary.positions << " timed-word positions";
  std::cout << "\n";
  spdlog::info("simulated in {:.3f} s", play_seconds);
  std::cout << "  environment: " << summary.environment_moves << " moves (" << summary.preemptions
            << " at the instant the controller moved), " << summary.fractional
            << " steps at non-integer times\n";
  std::cout << "  objective: " << summary.goal << " reached the goal";
  if (summary.safe) {
    std::cout << ", " << summary.safe << " stayed safe";
    if (summary.timelocks)
      std::cout << " (" << summary.timelocks << " of them ending where time cannot pass and nobody moves)";
  }
  std::cout << ", " << objective_failed << " failed";
  for (const auto& [k, n] : summary.objective_failures) std::cout << " [" << k << ": " << n << "]";
  std::cout << "\n";
  if (checker) {
    std::cout << "  constraints (MTL reference evaluator): " << violations << " violations";
    for (const auto& c : synth->constraints()) {
      auto it = summary.constraint_violations.find(c.name);
      std::cout << (c.name == synth->constraints().front().name ? " (" : ", ") << c.name << ": "
                << (it == summary.constraint_violations.end() ? 0 : it->second);
    }
    std::cout << (synth->constraints().empty() ? "" : ")") << "\n";
    if (summary.stuck_in_observers)
      std::cout << "  " << summary.stuck_in_observers
                << " runs stuck inside the observers' evaluation of a step (a timelock that hides it)\n";
    if (summary.pending_at_end)
      std::cout << "  " << summary.pending_at_end
                << " runs stopped with an obligation still open (not a violation)\n";
    if (synth->program())
      std::cout << "  program (Golog interpreter): " << summary.not_a_trace << " runs not a program trace, "
                << summary.fluent_mismatch << " with final fluents different\n";
  }
  if (summary.first_failure) {
    std::cout << summary.failed_runs << " of " << summary.runs << " runs FAIL. First failing run: #"
              << *summary.first_failure + 1 << "\n"
              << summary.first_failure_reason << "\n"
              << summary.first_failure_text;
  } else {
    std::cout << "All runs pass.\n";
  }
  return code;
}

const CommandRegistrar registrar{Command{
    "simulate",
    "play the synthesised strategy against a random environment and check every run (objective, MTL, Golog)",
    "gotiga simulate (MODEL.xml [--query N] | [--program P.golog] --platform R.xml [--platform ...] "
    "[--constraints C.mtl] [--goal PRED]) [--runs N] [--seed S] [--max-steps K] [--show K [--all-steps]] "
    "[--json]",
    [](po::options_description& options, po::positional_options_description& positional) {
      options.add_options()("model", po::value<std::string>(), "a UPPAAL-TIGA model with a control: query")(
          "queries", po::value<std::string>(), "a .q query file for MODEL (replaces embedded queries)")(
          "query", po::value<int>(), "simulate query number N of MODEL (default: its first control: query)")(
          "program", po::value<std::string>(), "the Golog program (.golog)")(
          "platform", po::value<std::vector<std::string>>()->composing(),
          "a platform model (UPPAAL XML); may be repeated")("constraints", po::value<std::string>(),
                                                            "the MTL constraints (.mtl)")(
          "goal", po::value<std::string>(), "without --program: the goal predicate over the platform")(
          "runs", po::value<long>()->default_value(100), "number of runs")(
          "seed", po::value<std::uint64_t>()->default_value(1), "seed of the random environment")(
          "max-steps", po::value<long>()->default_value(10'000),
          "discrete steps per run (observer steps included) before a run is cut")(
          "max-successors", max_successors_value(), max_successors_help)("show", po::value<long>(),
                                                                         "also print run number K (from 1)")(
          "all-steps", "with --show: every step, the observers' zero-time bookkeeping included")(
          "json", "print the summary as JSON on stdout");
      positional.add("model", 1).add("queries", 1);
    },
    simulate}};

}  // namespace
}  // namespace gotiga::cli
