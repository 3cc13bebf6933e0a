// `gotiga simulate`: solves a game, then plays the controller's strategy
// against a random environment (random delays within invariants, random
// uncontrollable moves, ties to the environment) on exact rational clocks and
// checks every run: the objective; for synthesis games also every MTL
// constraint on the run's timed word (reference evaluator) and the program
// actions against the Golog interpreter (docs/simulation.md).

#include <spdlog/spdlog.h>

#include <iostream>

#include "gotiga/cli/command.hpp"
#include "gotiga/cli/game_options.hpp"
#include "gotiga/cli/limit_options.hpp"
#include "gotiga/cli/model_input.hpp"
#include "gotiga/cli/progress.hpp"
#include "gotiga/cli/synthesis_input.hpp"
#include "gotiga/models/file_io.hpp"
#include "gotiga/report/simulation.hpp"
#include "gotiga/report/time_optimal.hpp"
#include "gotiga/report/timeline.hpp"
#include "gotiga/solver/game/solve_query.hpp"
#include "gotiga/solver/game/time_optimal.hpp"
#include "gotiga/synthesis/simulation.hpp"

namespace gotiga::cli {
namespace {

namespace lang = models::language;
namespace game = solver::game;

// --timeline: the kept run drawn (report/timeline.hpp), written atomically.
void write_timeline(const std::string& path, bool html, const report::SimulationContext& context,
                    std::size_t index, const game::PlayedRun& run, const synthesis::RunCheck* check) {
  const report::Timeline timeline =
      report::run_timeline(context.graph, run, context.game, check,
                           "gotiga simulate: run " + std::to_string(index + 1) + " (seed " +
                               std::to_string(context.options.seed) + ")");
  models::write_file_atomically(path,
                                html ? report::timeline_html(timeline) : report::timeline_svg(timeline));
}

int simulate(const po::variables_map& vm) {
  const long runs = vm["runs"].as<long>();
  if (runs <= 0) throw models::InputError({}, "--runs must be positive, got " + std::to_string(runs));
  const long max_steps = vm["max-steps"].as<long>();
  if (max_steps <= 0)
    throw models::InputError({}, "--max-steps must be positive, got " + std::to_string(max_steps));
  synthesis::SimulationOptions options;
  options.runs = static_cast<std::size_t>(runs);
  options.seed = vm["seed"].as<std::uint64_t>();
  options.max_steps = static_cast<std::size_t>(max_steps);
  const bool json = vm.count("json") > 0;
  if (vm.count("show")) {
    const long k = vm["show"].as<long>();
    if (k <= 0 || k > runs) throw models::InputError({}, "--show must name a run from 1 to --runs");
    options.keep_run = static_cast<std::size_t>(k);
  }
  const bool synthesis_inputs_given = vm.count("program") || vm.count("platform") || vm.count("constraints");
  if (synthesis_inputs_given && vm.count("model"))
    throw models::InputError({},
                             "give either MODEL.xml (a TIGA model) or --program/--platform/--constraints "
                             "(a synthesis game), not both");
  if (!synthesis_inputs_given && !vm.count("model"))
    throw models::InputError({}, "nothing to simulate: give MODEL.xml or --program/--platform/--constraints");

  const std::string timeline = vm.count("timeline") ? vm["timeline"].as<std::string>() : "";
  const bool timeline_html = timeline.ends_with(".html");
  if (!timeline.empty() && !timeline_html && !timeline.ends_with(".svg"))
    throw models::InputError({}, "--timeline writes FILE.svg or FILE.html, not '" + timeline + "'");
  if (!timeline.empty() && !options.keep_run) options.keep_run = 1;
  exporters::FileRoles files;
  std::optional<synthesis::Inputs> inputs;
  if (synthesis_inputs_given)
    add_synthesis_inputs(files, inputs.emplace(synthesis_inputs(vm)));
  else
    add_model_input(files, "MODEL", vm["model"].as<std::string>(), "QUERIES",
                    vm.count("queries") ? vm["queries"].as<std::string>() : "");
  if (!timeline.empty()) files.output("--timeline", timeline);
  files.check();

  // The game: a synthesis game or a query of a TIGA model.
  std::optional<synthesis::Game> synth;
  std::unique_ptr<CheckedModel> model;
  const lang::CheckedSystem* system = nullptr;
  const lang::CheckedQuery* query = nullptr;
  std::optional<synthesis::RunChecker> checker;
  if (synthesis_inputs_given) {
    synth.emplace(build_game_reporting(*inputs));
    system = &synth->system();
    query = &synth->objective();
  } else {
    const auto path = vm["model"].as<std::string>();
    model = load_checked_model(path, vm.count("queries") ? vm["queries"].as<std::string>() : "");
    std::optional<int> number;
    if (vm.count("query")) number = vm["query"].as<int>();
    query = &select_control_query(*model, number, path);
    system = &model->system;
  }
  game::check_game_restrictions(*system);
  game::QueryOptions solve_options = game_query_options(vm);
  // The time-optimal game is the model with a clock process appended last.
  std::unique_ptr<game::SolvedTimeOptimal> fastest;
  if (vm.count("fastest") || query->kind == lang::QueryKind::control_time_optimal)
    fastest = game::time_optimal_model(*system, *query);
  // The checker compiles into the system the runs are played on: before its zone graph.
  if (synth) checker.emplace(*synth, fastest ? fastest->system : synth->system());
  game::SolvedQuery solved = [&] {
    const ProgressOnStderr progress(solve_options.solver.progress);
    if (!fastest) return game::solve_query(*system, *query, solve_options);
    game::solve_time_optimal(*fastest, *query, solve_options);
    if (fastest->limit) throw models::ResourceLimit(fastest->limit->message, fastest->limit->kind);
    return std::move(fastest->solved);
  }();
  if (const auto& limit = solved.result.limit) throw models::ResourceLimit(limit->message, limit->kind);
  synthesis::RunChecker* run_checker = checker ? &*checker : nullptr;
  const report::SimulationContext context{
      *solved.graph, *query,         synth ? &*synth : nullptr, run_checker,
      options,       solved.seconds, vm.count("all-steps") > 0};
  if (!solved.result.winning) {
    synthesis::CounterPlaySummary summary = synthesis::play_counter_strategy(
        *solved.graph, solved.objective, solved.result, run_checker, options);
    const int code = summary.refuted == 0 ? exit_not_satisfied : exit_internal;
    if (!timeline.empty() && summary.kept)
      write_timeline(timeline, timeline_html, context, summary.kept->index, summary.kept->play.run,
                     summary.kept->check ? &summary.kept->check->run : nullptr);
    if (!vm.count("show")) summary.kept.reset();  // drawn, not printed
    std::cout << (json ? report::counter_play_summary_json(context, summary, code)
                       : report::counter_play_summary_text(context, summary));
    return code;
  }
  spdlog::info("solved in {:.3f} s ({} symbolic states); playing {} runs", solved.seconds,
               solved.result.states, runs);
  synthesis::PlaySummary summary =
      synthesis::play_strategy(*solved.graph, solved.objective, solved.result, run_checker, options);
  spdlog::info("simulated in {:.3f} s", summary.seconds);
  const int code = summary.failed_runs == 0 ? exit_success : exit_not_satisfied;
  if (!timeline.empty() && summary.kept)
    write_timeline(timeline, timeline_html, context, summary.kept->index, summary.kept->run,
                   summary.kept->check ? &*summary.kept->check : nullptr);
  if (!vm.count("show")) summary.kept.reset();  // drawn, not printed
  std::cout << (json ? report::play_summary_json(context, summary, code)
                     : report::play_summary_text(context, summary));
  if (fastest && !json) std::cout << report::fastest_play_text(*fastest, summary.latest_goal);
  return code;
}

const CommandRegistrar registrar{Command{
    "simulate",
    "play the synthesised strategy against a random environment and check every run (objective, MTL, Golog)",
    "gotiga simulate (MODEL.xml [--query N] | [--program P.golog] [--platform R.xml ...] (one or both) "
    "[--constraints C.mtl] [--goal PRED]) [--runs N] [--seed S] [--max-steps K] [--show K [--all-steps]] "
    "[--fastest] [--timeline RUN.svg|RUN.html] [--json]",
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
          "fastest", "play the fastest controller (least worst-case completion time); no run may exceed it")(
          "timeline", po::value<std::string>(),
          "draw one run (run K of --show, else the first) as a timeline: FILE.svg, or FILE.html with the SVG "
          "inline (written atomically)")("json", "print the summary as JSON on stdout");
      positional.add("model", 1).add("queries", 1);
    },
    simulate}};

}  // namespace
}  // namespace gotiga::cli
