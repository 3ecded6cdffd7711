// `synvis run`: evaluate a scene's observers with the chosen algorithms and print the results.
#pragma once
#include "examples/synvis/cli_options.hpp"

namespace synvis::cli {

int runCommand(const RunOptions& options);  // returns the process exit code

}  // namespace synvis::cli
