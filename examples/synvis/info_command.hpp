// `synvis info`: every context provider and back end, whether it works here, GL version, limits.
#pragma once
#include "examples/synvis/cli_options.hpp"

namespace synvis::cli {

int infoCommand(const InfoOptions& options);  // 0 when at least one provider works, else 3

}  // namespace synvis::cli
