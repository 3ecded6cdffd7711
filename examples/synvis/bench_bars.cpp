// PLACEHOLDER: replaced by the real command.
#include <CLI/CLI.hpp>

#include "examples/synvis/bench_commands.hpp"
#include "examples/synvis/cli_report.hpp"

namespace synvis::cli {

struct BarsOptions {};

CLI::App* addBarsCommand(CLI::App& parent, BarsOptions*& options) {
    static BarsOptions storage;
    options = &storage;
    return parent.add_subcommand("bars", "(not built yet)");
}

int barsCommand(const BarsOptions&) {
    printMessage("bars is not built yet");
    return 1;
}

}  // namespace synvis::cli
