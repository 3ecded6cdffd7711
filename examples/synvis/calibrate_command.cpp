// PLACEHOLDER: replaced by the real command.
#include <CLI/CLI.hpp>

#include "examples/synvis/bench_commands.hpp"
#include "examples/synvis/cli_report.hpp"

namespace synvis::cli {

struct CalibrateOptions {};

CLI::App* addCalibrateCommand(CLI::App& parent, CalibrateOptions*& options) {
    static CalibrateOptions storage;
    options = &storage;
    return parent.add_subcommand("calibrate", "(not built yet)");
}

int calibrateCommand(const CalibrateOptions&) {
    printMessage("calibrate is not built yet");
    return 1;
}

}  // namespace synvis::cli
