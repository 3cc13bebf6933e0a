#include "gotiga/cli/game_options.hpp"

#include <chrono>
#include <iostream>

#include "gotiga/cli/logging.hpp"
#include "gotiga/models/stopwatch.hpp"

namespace gotiga::cli {

namespace game = solver::game;

solver::game::QueryOptions game_query_options(const po::variables_map& vm) {
  game::QueryOptions options;
  if (vm.count("algorithm")) {
    const auto algorithm = vm["algorithm"].as<std::string>();
    if (algorithm == "otf")
      options.solver.algorithm = game::Algorithm::on_the_fly;
    else if (algorithm == "backward")
      options.solver.algorithm = game::Algorithm::backward;
    else
      throw models::InputError({}, "--algorithm must be otf or backward, not '" + algorithm + "'");
  }
  if (vm.count("order")) {
    const auto order = vm["order"].as<std::string>();
    if (order == "bfs")
      options.solver.forward_order = solver::SearchOrder::breadth_first;
    else if (order == "dfs")
      options.solver.forward_order = solver::SearchOrder::depth_first;
    else
      throw models::InputError({}, "--order must be bfs or dfs, not '" + order + "'");
  }
  if (vm.count("priority")) {
    const auto priority = vm["priority"].as<std::string>();
    if (priority == "auto")
      options.priority = game::Priority::automatic;
    else if (priority == "backward")
      options.priority = game::Priority::backward;
    else if (priority == "forward")
      options.priority = game::Priority::forward;
    else
      throw models::InputError({}, "--priority must be auto, backward or forward, not '" + priority + "'");
  }
  if (vm.count("max-states")) options.solver.max_states = vm["max-states"].as<std::size_t>();
  if (vm.count("max-successors")) options.max_successors = vm["max-successors"].as<std::size_t>();
  return options;
}

std::string strategy_format(const po::variables_map& vm, bool table) {
  const std::string format = vm.count("strategy") ? vm["strategy"].as<std::string>() : "";
  if (!format.empty() && format != "text" && format != "json" && format != "dot" &&
      (!table || format != "table"))
    throw models::InputError({}, std::string("--strategy must be text, ") + (table ? "table, " : "") +
                                     "json or dot, not '" + format + "'");
  return format;
}

SolveProgress::SolveProgress(game::QueryOptions& options, bool enabled) {
  if (!enabled || !stderr_is_terminal()) return;
  shown_ = true;
  options.solver.progress = [](const solver::Progress& p) {
    std::cerr << "\r  states " << p.explored << ", waiting " << p.waiting << ", "
              << static_cast<long>(p.seconds) << " s   " << std::flush;
  };
}

SolveProgress::~SolveProgress() {
  if (shown_) std::cerr << "\r" << std::string(60, ' ') << "\r" << std::flush;
}

}  // namespace gotiga::cli
