#pragma once
// What `synth` and `simulate` share before solving: the synthesis inputs read
// from their options (--program, --platform, --constraints, --goal,
// --max-locations), validated once, and the game built with its diagnostics
// printed.

#include "gotiga/cli/command.hpp"
#include "gotiga/exporters/file_roles.hpp"
#include "gotiga/synthesis/game.hpp"

namespace gotiga::cli {

// Throws models::InputError naming the options if they cannot describe a game.
synthesis::Inputs synthesis_inputs(const po::variables_map& vm);

// The files `inputs` reads, named by their options.
void add_synthesis_inputs(exporters::FileRoles& files, const synthesis::Inputs& inputs);

// synthesis::build_game, its warnings (and errors, before rethrowing) printed.
synthesis::Game build_game_reporting(const synthesis::Inputs& inputs);

}  // namespace gotiga::cli
