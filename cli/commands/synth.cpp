// `gotiga synth --program P.golog --platform R.xml --constraints C.mtl`: the
// main job. The program automaton, the platform and the observers are solved
// as one timed game against
//   control: A[ !(violated) U (program_final && settled && !(violated)) ]
// and the verdict, the strategy and the game (for UPPAAL-TIGA) come out.

#include <spdlog/spdlog.h>
#include <sys/resource.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "gotiga/cli/command.hpp"
#include "gotiga/cli/controller_report.hpp"
#include "gotiga/cli/file_roles.hpp"
#include "gotiga/cli/graphviz.hpp"
#include "gotiga/cli/limit_options.hpp"
#include "gotiga/cli/logging.hpp"
#include "gotiga/cli/model_input.hpp"
#include "gotiga/cli/synthesis_input.hpp"
#include "gotiga/exporters/dot.hpp"
#include "gotiga/exporters/uppaal_xml.hpp"
#include "gotiga/models/file_io.hpp"
#include "gotiga/models/stopwatch.hpp"
#include "gotiga/models/text.hpp"
#include "gotiga/solver/game/solve_query.hpp"
#include "gotiga/solver/game/strategy.hpp"
#include "gotiga/synthesis/exactness.hpp"
#include "gotiga/synthesis/recheck.hpp"
#include "gotiga/synthesis/strategy.hpp"

namespace gotiga::cli {
namespace {

namespace lang = models::language;
namespace game = solver::game;
using synthesis::ReadableStrategy;
using synthesis::TemplateOrigin;

long peak_memory_kib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;  // KiB on Linux
}

// Refuses, before anything is read, outputs that would overwrite an input or
// each other.
void check_files(const po::variables_map& vm, const synthesis::Inputs& in, exporters::Profile profile) {
  FileRoles files;
  if (!in.program_file.empty()) files.input("--program", in.program_file);
  for (const auto& p : in.platform_files) files.input("--platform", p);
  if (!in.constraints_file.empty()) files.input("--constraints", in.constraints_file);
  if (vm.count("output")) files.xml_output("-o", vm["output"].as<std::string>(), profile);
  if (vm.count("controller")) files.xml_output("--controller", vm["controller"].as<std::string>(), profile);
  if (vm.count("dot"))
    files.output_directory("--dot", vm["dot"].as<std::string>(),
                           {"program.dot", "program.png", "platform.dot", "platform.png", "observers.dot",
                            "observers.png", "strategy.dot", "strategy.png"});
  files.check();
}

void write_dot(const std::string& path, const std::string& text, bool png,
               std::vector<std::string>& written) {
  models::write_file_atomically(path, text);
  written.push_back(path);
  if (!png) return;
  const std::string image = path.substr(0, path.size() - 4) + ".png";
  if (const auto png_image = render_png(path)) {
    models::write_file_atomically(image, *png_image);
    written.push_back(image);
  } else {
    spdlog::warn("dot could not draw {}", path);
  }
}

int run_synth(const po::variables_map& vm) {
  const auto total_start = std::chrono::steady_clock::now();
  const bool json = vm.count("json") > 0;
  std::string strategy_format = vm.count("strategy") ? vm["strategy"].as<std::string>() : "";
  if (!strategy_format.empty() && strategy_format != "text" && strategy_format != "json" &&
      strategy_format != "dot")
    throw models::InputError({}, "--strategy must be text, json or dot, not '" + strategy_format + "'");
  exporters::ExportOptions export_options;
  export_options.profile = exporters::parse_profile(vm["profile"].as<std::string>());
  const std::string algorithm = vm["algorithm"].as<std::string>();
  if (algorithm != "otf" && algorithm != "backward")
    throw models::InputError({}, "--algorithm must be otf or backward, not '" + algorithm + "'");

  const synthesis::Inputs inputs = synthesis_inputs(vm);
  check_files(vm, inputs, export_options.profile);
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

  const auto solve_start = std::chrono::steady_clock::now();
  game::QueryOptions options;
  options.solver.algorithm = algorithm == "otf" ? game::Algorithm::on_the_fly : game::Algorithm::backward;
  options.solver.max_states = vm["max-states"].as<std::size_t>();
  options.max_successors = vm["max-successors"].as<std::size_t>();
  if (stderr_is_terminal() && !json) {
    options.solver.progress = [solve_start](std::size_t states, std::size_t waiting) {
      std::cerr << "\r  states " << states << ", waiting " << waiting << ", "
                << static_cast<long>(models::seconds_since(solve_start)) << " s   " << std::flush;
    };
  }
  game::SolvedQuery solved;
  // Past --max-states the game is undecided: the report says so, with the
  // states stored by then (exit 3).
  std::string limit;
  try {
    solved = game::solve_query(g.system(), g.objective(), options);
  } catch (const game::StateLimitReached& e) {
    limit = with_limit_option(e.what(), e.kind());
    solved.result.states = e.states();
  } catch (const models::ResourceLimit&) {
    if (options.solver.progress) std::cerr << "\n";
    throw;
  }
  if (options.solver.progress) std::cerr << "\r" << std::string(60, ' ') << "\r" << std::flush;
  const double solve_seconds = models::seconds_since(solve_start);
  solver::ZoneGraph* graph = solved.graph.get();  // null when the game is undecided
  const game::GameResult& result = solved.result;

  std::optional<game::Strategy> strategy;
  std::size_t omitted = 0;
  std::string strategy_output;
  const bool want_dot = vm.count("dot") > 0;
  ControllerRequest controller;
  if (vm.count("controller")) controller.file = vm["controller"].as<std::string>();
  controller.recheck = vm.count("recheck") > 0 || !controller.file.empty();
  controller.profile = export_options.profile;
  controller.independent_check = [&](const game::ClosedLoop& loop) {
    return synthesis::recheck_constraints(g, loop, options.solver.max_states);
  };
  ControllerReport controller_report;
  if (limit.empty() && (!strategy_format.empty() || want_dot || controller.recheck)) {
    strategy = game::extract_strategy(*graph, result);
    if (controller.recheck) {
      controller_report = report_controller(*graph, result, *strategy, solved.objective, controller,
                                            options.solver.max_states);
      if (controller_report.status == "passed" && !controller.file.empty())
        written.push_back(controller.file);
    }
    if (strategy_format == "text") {
      const ReadableStrategy readable = synthesis::readable_strategy(*graph, g, *strategy);
      strategy_output = readable.text;
      omitted = readable.omitted;
    }
    if (strategy_format == "json")
      strategy_output =
          game::strategy_json(*graph, synthesis::plant_states_only(*graph, g, *strategy, omitted));
    if (strategy_format == "dot") strategy_output = synthesis::strategy_dot(*graph, g, *strategy);
    if (want_dot) {
      const std::filesystem::path dir = vm["dot"].as<std::string>();
      std::error_code ec;
      std::filesystem::create_directories(dir, ec);
      if (ec)
        throw models::InputError({},
                                 "cannot create the --dot directory " + dir.string() + ": " + ec.message());
      const bool png = graphviz_installed();
      if (!png) spdlog::info("Graphviz (dot) is not installed: writing .dot files only");
      if (g.program())
        write_dot((dir / "program.dot").string(), exporters::to_dot(g.part(TemplateOrigin::program)), png,
                  written);
      if (!g.inputs().platform_files.empty())
        write_dot((dir / "platform.dot").string(), exporters::to_dot(g.part(TemplateOrigin::platform)), png,
                  written);
      if (!g.observers().observers.empty())
        write_dot((dir / "observers.dot").string(), exporters::to_dot(g.part(TemplateOrigin::observer)), png,
                  written);
      write_dot((dir / "strategy.dot").string(), synthesis::strategy_dot(*graph, g, *strategy), png, written);
    }
  }
  std::optional<synthesis::Exactness> exactness;
  if (limit.empty()) exactness = synthesis::decide_exactness(g, result.winning, options.solver.max_states);
  const bool k_given = !vm["obligations"].defaulted();
  // What to tell the user about K when a lost verdict may be due to it.
  const std::string raise_k =
      exactness && !result.winning && exactness->status != synthesis::Exactness::Status::exact
          ? "the verdict 'no controller' is not final: raise K with --obligations " +
                std::to_string(2 * exactness->obligations) +
                " (K = " + std::to_string(exactness->obligations) + (k_given ? "" : ", the default") + ")"
          : "";
  const double total_seconds = models::seconds_since(total_start);
  // A controller that fails its re-verification is a bug of gotiga's, never
  // a verdict (exit 3); one that cannot be encoded exactly is refused (exit 2,
  // as solve does: the strategy is outside what the export can write; the
  // verdict stands, the requested file is missing).
  const bool controller_ok =
      !controller.recheck || controller_report.status == "passed" || controller_report.status == "none";
  const int code = !limit.empty()                          ? exit_internal
                   : controller_report.status == "refused" ? exit_bad_input
                   : !controller_ok                        ? exit_internal
                   : result.winning                        ? exit_success
                                                           : exit_not_satisfied;

  std::size_t pta_locations = 0, pta_edges = 0, pta_clocks = 0;
  if (g.unfolding()) {
    pta_locations = g.unfolding()->report.locations;
    pta_edges = g.unfolding()->report.edges;
    pta_clocks = g.unfolding()->report.clocks;
  }
  const lang::SystemSummary sizes = g.system().summary();

  if (json) {
    std::ostringstream j;
    j << "{\n  \"verdict\": "
      << models::json_quoted(!limit.empty()   ? "undecided"
                             : result.winning ? "winning"
                                              : "not_winning");
    if (!limit.empty()) j << ",\n  \"message\": " << models::json_quoted(limit);
    j << ",\n  \"query\": " << models::json_quoted(g.query()) << ",\n  \"program\": ";
    if (g.unfolding())
      j << "{\"file\": " << models::json_quoted(g.inputs().program_file)
        << ", \"locations\": " << pta_locations << ", \"edges\": " << pta_edges
        << ", \"clocks\": " << pta_clocks << "}";
    else
      j << "null";
    j << ",\n  \"platforms\": [";
    for (std::size_t i = 0; i < g.inputs().platform_files.size(); ++i)
      j << (i ? ", " : "") << models::json_quoted(g.inputs().platform_files[i]);
    j << "],\n  \"observers\": [";
    for (std::size_t i = 0; i < g.observers().observers.size(); ++i) {
      const auto& o = g.observers().observers[i];
      j << (i ? ", " : "") << "{\"constraint\": " << models::json_quoted(o.constraint_name)
        << ", \"locations\": " << o.location_count() << ", \"clocks\": " << o.clocks << "}";
    }
    j << "],\n  \"network\": {\"processes\": " << sizes.processes << ", \"locations\": " << sizes.locations
      << ", \"edges\": " << sizes.edges << ", \"clocks\": " << sizes.clocks
      << ", \"variables\": " << sizes.variables << "},\n  \"states\": " << result.states
      << ",\n  \"seconds\": {\"unfold\": " << g.times().unfold << ", \"compose\": " << g.times().compose
      << ", \"solve\": " << solve_seconds << ", \"total\": " << total_seconds
      << "},\n  \"peak_memory_kib\": " << peak_memory_kib() << ",\n  \"written\": [";
    for (std::size_t i = 0; i < written.size(); ++i) j << (i ? ", " : "") << models::json_quoted(written[i]);
    j << "]";
    if (exactness)
      j << ",\n  \"exactness\": {\"status\": " << models::json_quoted(exactness->status_name())
        << ", \"summary\": " << models::json_quoted(exactness->summary())
        << ", \"obligations\": " << exactness->obligations
        << ", \"obligations_default\": " << (k_given ? "false" : "true")
        << ", \"bounded_obligations\": " << (exactness->has_slots ? "true" : "false")
        << ", \"reason\": " << models::json_quoted(exactness->reason)
        << ", \"verdict_final\": " << (raise_k.empty() ? "true" : "false")
        << (raise_k.empty() ? "" : ", \"advice\": " + models::json_quoted(raise_k)) << "}";
    if (!controller_report.json.empty()) j << ",\n  \"recheck\": " << controller_report.json;
    if (strategy && strategy_format == "json") j << ",\n  \"strategy\": " << strategy_output;
    j << ",\n  \"exit_code\": " << code << "\n}\n";
    std::cout << j.str();
    return code;
  }

  std::ostream& out = strategy_format == "dot" ? std::cerr : std::cout;
  if (g.unfolding())
    out << "program     " << g.inputs().program_file << ": PTA with " << pta_locations << " locations, "
        << pta_edges << " edges, " << pta_clocks << " clocks\n";
  for (const auto& p : g.inputs().platform_files) out << "platform    " << p << "\n";
  for (const auto& o : g.observers().observers)
    out << "constraint  " << o.constraint_name << ": observer with " << o.location_count() << " locations, "
        << o.clocks << " clocks\n";
  out << "game        " << sizes.processes << " processes, " << sizes.clocks << " clocks, " << result.states
      << " symbolic states explored\n"
      << "objective   " << g.query() << "\n";
  if (!limit.empty())
    out << "Property is UNDECIDED: " << limit << ".\n";
  else
    out << (result.winning ? "Property is satisfied: a controller exists.\n"
                           : "Property is NOT satisfied: no controller can guarantee the objective.\n");
  if (exactness && exactness->has_slots)
    out << "exactness   " << exactness->summary() << ": " << exactness->reason
        << " (obligations per window operator: K = " << exactness->obligations
        << (k_given ? "" : ", the default") << ")\n";
  if (!raise_k.empty()) out << "            " << raise_k << "\n";
  char timing[160];
  std::snprintf(timing, sizeof timing,
                "time        %.3f s (unfold %.3f, compose %.3f, solve %.3f), peak memory %ld KiB\n",
                total_seconds, g.times().unfold, g.times().compose, solve_seconds, peak_memory_kib());
  out << timing;
  if (!controller_report.text.empty() && controller_report.status != "refused")
    out << controller_report.text << "\n";
  if (!limit.empty()) std::cerr << "gotiga synth: resource limit: " << limit << "\n";
  if (controller_report.status == "failed")
    std::cerr << "error: internal error: the strategy's controller fails its re-verification\n";
  else if (controller_report.status == "refused" || controller_report.status == "limit")
    std::cerr << "error: no controller written: " << controller_report.text << "\n";
  for (const auto& w : written) out << "wrote       " << w << "\n";
  if (!strategy_output.empty()) {
    if (strategy_format == "text") {
      std::cout << "\n"
                << (result.winning ? "Strategy for the controller"
                                   : "Counter-strategy of the environment (how it defeats every controller)")
                << (omitted ? " (" + std::to_string(omitted) +
                                  " observer bookkeeping or already-lost states left out)"
                            : "")
                << ":\n";
    }
    std::cout << strategy_output;
    if (strategy_format == "text") std::cout << "\n";
  }
  return code;
}

const CommandRegistrar registrar{Command{
    "synth", "synthesise a controller: Golog program + platform TA + MTL constraints (the main job)",
    "gotiga synth [--program P.golog] --platform R.xml [--platform R2.xml ...] [--constraints C.mtl] "
    "[--goal PRED] [-o GAME.xml] [--controller CTRL.xml] [--recheck] [--strategy text|json|dot] [--dot DIR] "
    "[--obligations K] [--json]",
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
          "print the strategy (the environment's counter-strategy if no controller exists): text, json or "
          "dot")(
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
          "obligations", po::value<int>()->default_value(mtl2ta::ObserverOptions::default_obligations),
          "K: pending obligations (or remembered positions) per window operator such as F[1,2] under G or "
          "O[2,5] (docs/observers.md); needing more is an overflow, which counts as a violation")(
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
