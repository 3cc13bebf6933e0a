// `gotiga synth --program P.golog --platform R.xml --constraints C.mtl`: the
// main job. The program automaton, the platform and the observers are solved
// as one timed game against
//   control: A[ !(violated) U (program_final && settled && !(violated)) ]
// and the verdict, the strategy and the game (for UPPAAL-TIGA) come out.
// The run itself is synthesis::run; this file turns flags into its request
// and its outcome into files, the report and the exit code.

#include <spdlog/spdlog.h>

#include <chrono>
#include <iostream>

#include "gotiga/cli/command.hpp"
#include "gotiga/cli/game_options.hpp"
#include "gotiga/cli/limit_options.hpp"
#include "gotiga/cli/model_input.hpp"
#include "gotiga/cli/progress.hpp"
#include "gotiga/cli/synthesis_input.hpp"
#include "gotiga/exporters/file_roles.hpp"
#include "gotiga/exporters/uppaal_xml.hpp"
#include "gotiga/models/stopwatch.hpp"
#include "gotiga/report/synthesis.hpp"
#include "gotiga/report/synthesis_strategy.hpp"
#include "gotiga/report/time_optimal.hpp"
#include "gotiga/synthesis/run.hpp"

namespace gotiga::cli {
namespace {

namespace lang = models::language;
namespace game = solver::game;
using report::ReadableStrategy;

// Refuses, before anything is read, outputs that would overwrite an input or
// each other.
void check_files(const po::variables_map& vm, const synthesis::Inputs& in, exporters::Profile profile) {
  exporters::FileRoles files;
  add_synthesis_inputs(files, in);
  if (vm.count("output")) files.xml_output("-o", vm["output"].as<std::string>(), profile);
  if (vm.count("controller")) files.xml_output("--controller", vm["controller"].as<std::string>(), profile);
  if (vm.count("dot"))
    files.output_directory("--dot", vm["dot"].as<std::string>(),
                           {"program.dot", "program.png", "platform.dot", "platform.png", "observers.dot",
                            "observers.png", "strategy.dot", "strategy.png"});
  files.check();
}

int run_synth(const po::variables_map& vm) {
  const auto total_start = std::chrono::steady_clock::now();
  const bool json = vm.count("json") > 0;
  const std::string strategy_format = cli::strategy_format(vm, /*table=*/true);
  exporters::ExportOptions export_options;
  export_options.profile = exporters::parse_profile(vm["profile"].as<std::string>());
  game::QueryOptions options = game_query_options(vm);

  const synthesis::Inputs inputs = synthesis_inputs(vm);
  check_files(vm, inputs, export_options.profile);
  if (vm.count("fastest") && (vm.count("dot") || strategy_format == "dot" || strategy_format == "table"))
    throw models::InputError(
        {},
        "--fastest: the fastest controller's strategy is printed as text or json only (no "
        "--dot, no --strategy dot or table)");
  synthesis::Game g = build_game_reporting(inputs);
  game::check_game_restrictions(g.system());

  // Outputs that do not depend on the verdict first: a user can open the
  // game in UPPAAL-TIGA even if solving is stopped.
  std::vector<std::string> written;
  if (vm.count("output")) {
    const auto out = vm["output"].as<std::string>();
    models::Diagnostics export_diagnostics;
    exporters::write_uppaal_xml(out, g.network(), export_options, export_diagnostics);
    print_diagnostics(export_diagnostics);
    written.push_back(out);
  }

  // Past --max-states the game is undecided: the report says so, with the
  // states stored by then (exit 3).
  const bool want_dot = vm.count("dot") > 0;
  const std::string controller_file = vm.count("controller") ? vm["controller"].as<std::string>() : "";
  synthesis::Request request{options, !strategy_format.empty() || want_dot,
                             vm.count("recheck") > 0 || !controller_file.empty(), vm.count("fastest") > 0,
                             /*explain_loss=*/true};
  synthesis::Outcome outcome;
  {
    const ProgressOnStderr progress(request.options.solver.progress);
    outcome = synthesis::run(g, request);
  }
  const game::GameResult& result = outcome.solved.result;
  std::string limit;
  if (result.limit) limit = with_limit_option(result.limit->message, result.limit->kind);
  const std::optional<synthesis::Exactness>& exactness = outcome.exactness;

  std::size_t omitted = 0;
  std::string strategy_output;
  report::ControllerReport controller_report;
  if (outcome.controller) {
    controller_report =
        report::write_controller(*outcome.controller, controller_file, export_options.profile);
    for (const auto& line : controller_report.log) spdlog::debug("{}", line);
    if (controller_report.status == "passed" && !controller_file.empty()) written.push_back(controller_file);
  }
  if (outcome.strategy) {
    const ReadableStrategy shown =
        outcome.fastest && outcome.fastest->winning
            ? report::fastest_strategy(outcome.strategy_graph(), *outcome.strategy, strategy_format)
            : report::synthesis_strategy(*outcome.solved.graph, g, *outcome.strategy, strategy_format);
    strategy_output = shown.text;
    omitted = shown.omitted;
  }
  if (outcome.strategy && want_dot) {
    models::Diagnostics dot_diagnostics;
    report::write_synthesis_dot_files(vm["dot"].as<std::string>(), *outcome.solved.graph, g,
                                      *outcome.strategy, written, dot_diagnostics);
    print_diagnostics(dot_diagnostics);
  }
  const bool k_given = vm.count("obligations") > 0;
  // What to tell the user about K when a lost verdict may be due to it.
  const std::string raise_k =
      exactness && !exactness->verdict_is_final(result.winning)
          ? "the verdict 'no controller' is not final: raise K with --obligations " +
                std::to_string(2 * exactness->obligations) +
                " (K = " + std::to_string(exactness->obligations) +
                (k_given ? "" : std::string(", chosen: ") + g.obligation_choice().summary_how()) + ")"
          : "";
  // A loss that more obligations might turn into a win is no verdict: like a
  // state limit, it is undecided (exit 3), and the message names the flag.
  if (!raise_k.empty())
    limit = "no controller with K = " + std::to_string(exactness->obligations) +
            " obligations per window operator, but some play needs more, so a controller may exist: raise K "
            "with --obligations " +
            std::to_string(2 * exactness->obligations);
  const double total_seconds = models::seconds_since(total_start);
  // A controller that fails its re-verification is a bug of gotiga's, never
  // a verdict (exit 3); one that cannot be encoded exactly is refused (exit 2,
  // as solve does: the strategy is outside what the export can write; the
  // verdict stands, the requested file is missing).
  const bool controller_ok =
      !request.controller || controller_report.status == "passed" || controller_report.status == "none";
  if (outcome.fastest && outcome.fastest->limit && limit.empty())
    limit = with_limit_option(outcome.fastest->limit->message, outcome.fastest->limit->kind);
  // A counter-play the controller wins refutes "no controller": gotiga's bug.
  const bool refuted = outcome.loss && outcome.loss->refuted;
  const int code = !limit.empty() || refuted               ? exit_internal
                   : controller_report.status == "refused" ? exit_bad_input
                   : !controller_ok                        ? exit_internal
                   : result.winning                        ? exit_success
                                                           : exit_not_satisfied;

  report::SynthReport summary{g,
                              result.winning,
                              limit,
                              result.states,
                              {g.times().unfold, g.times().compose, outcome.solved.seconds, total_seconds},
                              models::peak_memory_kib(),
                              written,
                              controller_report,
                              outcome.strategy ? strategy_format : "",
                              strategy_output,
                              omitted,
                              exactness ? &*exactness : nullptr,
                              !k_given,
                              raise_k,
                              outcome.fastest.get(),
                              outcome.loss ? &*outcome.loss : nullptr};
  if (json) {
    std::cout << report::synth_json(summary, code);
    return code;
  }
  const report::SynthText text = report::synth_text(summary);
  // With --strategy dot or json stdout is the strategy alone.
  std::ostream& out = strategy_format == "dot" || strategy_format == "json" ? std::cerr : std::cout;
  out << text.summary;
  std::cerr << text.errors;
  out << text.written;
  std::cout << text.strategy;
  return code;
}

const CommandRegistrar registrar{Command{
    "synth", "synthesise a controller: Golog program + platform TA + MTL constraints (the main job)",
    "gotiga synth [--program P.golog] [--platform R.xml ...] (one or both) [--constraints C.mtl] "
    "[--goal PRED] [-o GAME.xml] [--controller CTRL.xml] [--recheck] [--strategy text|table|json|dot] [--dot "
    "DIR] "
    "[--obligations K] [--fastest] [--json]",
    [](po::options_description& options, po::positional_options_description&) {
      options.add_options()("program", po::value<std::string>(), "the Golog program (.golog)")(
          "platform", po::value<std::vector<std::string>>()->composing(),
          "a platform model (UPPAAL XML); may be repeated")("constraints", po::value<std::string>(),
                                                            "the MTL constraints (.mtl)")(
          "goal", po::value<std::string>(),
          "without --program: the goal predicate over the platform (default: safety only, never violate a "
          "constraint)")("output,o", po::value<std::string>(),
                         "write the combined game with its query as UPPAAL XML (atomically)")(
          "profile,p", po::value<std::string>()->default_value("uppaal5"),
          "XML profile of -o: uppaal5, uppaal4, tiga017 (tiga017 also writes a sibling .q)")(
          "strategy", po::value<std::string>(),
          "print the strategy (the environment's counter-strategy if no controller exists): text (per "
          "state), table (per program step), json or dot")(
          "controller", po::value<std::string>(),
          "write the controller: the closed loop plant || Controller as UPPAAL XML (profile of --profile); "
          "implies --recheck, and the file is written only if the re-verification passes")(
          "recheck",
          "re-verify the strategy: model-check plant || controller against the objective, and against "
          "the constraints through fresh observers (docs/controller.md); a failure is exit 3")(
          "dot", po::value<std::string>(),
          "write program, platform, observers and strategy as Graphviz files into this directory (PNG too "
          "when Graphviz is installed)")("algorithm", po::value<std::string>()->default_value("otf"),
                                         "otf (on-the-fly) or backward (naive fixed point)")(
          "obligations", po::value<int>(),
          "K: pending obligations (or remembered positions) per window operator such as F[1,2] under G or "
          "O[2,5] (docs/observers.md); needing more is an overflow, which counts as a violation (default: "
          "chosen per constraint by model checking the plant, at most 4)")(
          "fastest", "among the controllers, one with the least worst-case completion time; print that time")(
          "max-states", po::value<std::size_t>()->default_value(0),
          "stop with exit 3 beyond this many symbolic states (0: no limit)")(
          "max-successors", max_successors_value(), max_successors_help)(
          "max-locations", po::value<long>()->default_value(1'000'000),
          "stop with exit 3 past this many program automaton locations")("json",
                                                                         "print a JSON summary on stdout");
    },
    run_synth}};

}  // namespace
}  // namespace gotiga::cli
