// PLACEHOLDER: replaced by the real command.
#include <CLI/CLI.hpp>

#include "examples/synvis/bench_commands.hpp"
#include "examples/synvis/cli_report.hpp"

namespace synvis::cli {

struct CrossoverOptions {};

CLI::App* addCrossoverCommand(CLI::App& parent, CrossoverOptions*& options) {
    static CrossoverOptions storage;
    options = &storage;
    return parent.add_subcommand("crossover", "(not built yet)");
}

int crossoverCommand(const CrossoverOptions&) {
    printMessage("crossover is not built yet");
    return 1;
}

}  // namespace synvis::cli
