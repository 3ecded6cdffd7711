// The `synvis` command line: subcommands `run`, `batch`, `info`, `bench` and `calibrate`, and exit codes as
// docs/design.md says.
#include <exception>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>
#include <synvis/version.hpp>

#include "examples/synvis/batch_command.hpp"
#include "examples/synvis/bench_commands.hpp"
#include "examples/synvis/cli_options.hpp"
#include "examples/synvis/cli_report.hpp"
#include "examples/synvis/cli_output.hpp"
#include "examples/synvis/info_command.hpp"
#include "examples/synvis/run_command.hpp"

namespace {

constexpr int kExitBadInput = 2;

int runCli(int argc, char** argv) {
    using namespace synvis::cli;

    CLI::App app{
        "synvis: synthetic vision. Which targets can an observer see? Renders the scene off-screen "
        "from the observer's eye and compares images on the GPU.",
        "synvis"};
    app.set_version_flag("--version", std::string("synvis ") + SYNVIS_VERSION_STRING);
    app.require_subcommand(1);

    RunOptions run_options;
    CLI::App* run =
        app.add_subcommand("run", "Evaluate which targets each observer sees, and print the counts");
    addRunOptions(*run, run_options);

    InfoOptions info_options;
    CLI::App* info = app.add_subcommand(
        "info", "List the context providers and back ends, whether they work here, and limits");
    addInfoOptions(*info, info_options);

    CLI::App* bench = app.add_subcommand(
        "bench", "Benchmarks: reduction crossover, error against run time, performance bars, scale");
    bench->require_subcommand(1);
    CrossoverOptions* crossover_options = nullptr;
    AccuracyOptions* accuracy_options = nullptr;
    BarsOptions* bars_options = nullptr;
    ScaleOptions* scale_options = nullptr;
    CLI::App* crossover = addCrossoverCommand(*bench, crossover_options);
    CLI::App* accuracy = addAccuracyCommand(*bench, accuracy_options);
    CLI::App* bars = addBarsCommand(*bench, bars_options);
    CLI::App* scale = addScaleCommand(*bench, scale_options);
    CalibrateOptions* calibrate_options = nullptr;
    CLI::App* calibrate = addCalibrateCommand(app, calibrate_options);
    BatchOptions* batch_options = nullptr;
    CLI::App* batch = addBatchCommand(app, batch_options);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        if (error.get_exit_code() == 0) return app.exit(error);  // --help, --version: printed on stdout
        const char* help = run->parsed()         ? "synvis run --help"
                           : info->parsed()      ? "synvis info --help"
                           : crossover->parsed() ? "synvis bench crossover --help"
                           : accuracy->parsed()  ? "synvis bench accuracy --help"
                           : bars->parsed()      ? "synvis bench bars --help"
                           : scale->parsed()     ? "synvis bench scale --help"
                           : bench->parsed()     ? "synvis bench --help"
                           : calibrate->parsed() ? "synvis calibrate --help"
                           : batch->parsed()     ? "synvis batch --help"
                                                 : "synvis --help";
        // CLI11 reports a mistyped subcommand as a missing one; say what was typed instead.
        const bool unknown_subcommand = !run->parsed() && !info->parsed() && !bench->parsed() &&
                                        !calibrate->parsed() && !batch->parsed() && argc > 1 && argv[1][0] != '-';
        if (unknown_subcommand)
            printMessage(std::string("'") + argv[1] + "' is not a subcommand; expected run, batch, info, bench or calibrate");
        else
            printMessage(error.what());
        printMessage(std::string("run '") + help + "'");
        return kExitBadInput;
    }

    keepStdoutForResults();
    if (run->parsed()) return runCommand(run_options);
    if (crossover->parsed()) return crossoverCommand(*crossover_options);
    if (accuracy->parsed()) return accuracyCommand(*accuracy_options);
    if (bars->parsed()) return barsCommand(*bars_options);
    if (scale->parsed()) return scaleCommand(*scale_options);
    if (calibrate->parsed()) return calibrateCommand(*calibrate_options);
    if (batch->parsed()) return batchCommand(*batch_options);
    return infoCommand(info_options);
}

}  // namespace

int main(int argc, char** argv) {
    // The library returns errors as values; this is the last net for anything else.
    try {
        return runCli(argc, argv);
    } catch (const std::exception& error) {
        synvis::cli::printMessage(std::string("internal error: ") + error.what());
    } catch (...) {
        synvis::cli::printMessage("internal error: unknown exception");
    }
    return 1;
}
