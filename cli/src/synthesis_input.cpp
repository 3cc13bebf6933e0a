#include "gotiga/cli/synthesis_input.hpp"

#include "gotiga/cli/diagnostic_output.hpp"

namespace gotiga::cli {

synthesis::Inputs synthesis_inputs(const po::variables_map& vm) {
  synthesis::Inputs in;
  if (vm.count("program")) in.program_file = vm["program"].as<std::string>();
  if (vm.count("platform")) in.platform_files = vm["platform"].as<std::vector<std::string>>();
  if (vm.count("constraints")) in.constraints_file = vm["constraints"].as<std::string>();
  if (vm.count("goal")) in.goal = vm["goal"].as<std::string>();
  in.goal_origin = "--goal";
  if (vm.count("max-locations")) {
    const long cap = vm["max-locations"].as<long>();
    if (cap <= 0)
      throw models::InputError({}, "--max-locations must be positive, got " + std::to_string(cap));
    in.max_program_locations = static_cast<std::size_t>(cap);
  }
  if (vm.count("obligations")) {
    const int k = vm["obligations"].as<int>();
    if (k < 1 || k > 64)
      throw models::InputError({}, "--obligations must be between 1 and 64, got " + std::to_string(k));
    in.obligations = k;
  }
  if (in.program_file.empty() && in.platform_files.empty())
    throw models::InputError({}, "nothing to synthesise: give --program, --platform or both");
  if (!in.program_file.empty() && !in.goal.empty())
    throw models::InputError({},
                             "--goal is for synthesis without a program; with --program the goal is "
                             "that the program finishes (program_final)");
  return in;
}

void add_synthesis_inputs(exporters::FileRoles& files, const synthesis::Inputs& in) {
  if (!in.program_file.empty()) files.input("--program", in.program_file);
  for (const auto& p : in.platform_files) files.input("--platform", p);
  if (!in.constraints_file.empty()) files.input("--constraints", in.constraints_file);
}

synthesis::Game build_game_reporting(const synthesis::Inputs& inputs) {
  models::Diagnostics diagnostics;
  try {
    synthesis::Game game = synthesis::build_game(inputs, diagnostics);
    print_diagnostics(diagnostics);
    return game;
  } catch (const models::InputError&) {
    print_diagnostics(diagnostics);
    throw;
  }
}

}  // namespace gotiga::cli
