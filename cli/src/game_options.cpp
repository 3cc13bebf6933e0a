#include "gotiga/cli/game_options.hpp"

#include "gotiga/cli/choice_option.hpp"

namespace gotiga::cli {

namespace game = solver::game;

solver::game::QueryOptions game_query_options(const po::variables_map& vm) {
  game::QueryOptions options;
  if (vm.count("algorithm"))
    options.solver.algorithm = choice<game::Algorithm>(
        vm, "algorithm", {{"otf", game::Algorithm::on_the_fly}, {"backward", game::Algorithm::backward}});
  if (vm.count("order")) options.solver.forward_order = search_order(vm);
  if (vm.count("priority"))
    options.priority = choice<game::Priority>(vm, "priority",
                                              {{"auto", game::Priority::automatic},
                                               {"backward", game::Priority::backward},
                                               {"forward", game::Priority::forward}});
  if (vm.count("max-states")) options.solver.max_states = vm["max-states"].as<std::size_t>();
  if (vm.count("max-successors")) options.max_successors = vm["max-successors"].as<std::size_t>();
  return options;
}

solver::SearchOrder search_order(const po::variables_map& vm) {
  return choice<solver::SearchOrder>(
      vm, "order", {{"bfs", solver::SearchOrder::breadth_first}, {"dfs", solver::SearchOrder::depth_first}});
}

std::string strategy_format(const po::variables_map& vm, bool table) {
  if (!vm.count("strategy") || vm["strategy"].as<std::string>().empty()) return "";
  Choices<std::string> formats{{"text", "text"}};
  if (table) formats.emplace_back("table", "table");
  formats.emplace_back("json", "json");
  formats.emplace_back("dot", "dot");
  return choice<std::string>(vm, "strategy", formats);
}

}  // namespace gotiga::cli
