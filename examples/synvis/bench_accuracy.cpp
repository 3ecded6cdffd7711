// PLACEHOLDER: replaced by the real command.
#include <CLI/CLI.hpp>

#include "examples/synvis/bench_commands.hpp"
#include "examples/synvis/cli_report.hpp"

namespace synvis::cli {

struct AccuracyOptions {};

CLI::App* addAccuracyCommand(CLI::App& parent, AccuracyOptions*& options) {
    static AccuracyOptions storage;
    options = &storage;
    return parent.add_subcommand("accuracy", "(not built yet)");
}

int accuracyCommand(const AccuracyOptions&) {
    printMessage("accuracy is not built yet");
    return 1;
}

}  // namespace synvis::cli
