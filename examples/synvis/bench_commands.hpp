// `synvis bench crossover|accuracy|bars|scale` and `synvis calibrate`: programs that measure and print
// figures (and write CSV and plots). Benchmarks, not tests: nothing here asserts a duration.
#pragma once
#include <string>

namespace CLI {
class App;
}

namespace synvis::cli {

struct CrossoverOptions;
struct AccuracyOptions;
struct BarsOptions;
struct ScaleOptions;
struct CalibrateOptions;

// Each adds its subcommand under `parent` and returns it; the options live as long as the app.
CLI::App* addCrossoverCommand(CLI::App& bench, CrossoverOptions*& options);
CLI::App* addAccuracyCommand(CLI::App& bench, AccuracyOptions*& options);
CLI::App* addBarsCommand(CLI::App& bench, BarsOptions*& options);
CLI::App* addScaleCommand(CLI::App& bench, ScaleOptions*& options);
CLI::App* addCalibrateCommand(CLI::App& app, CalibrateOptions*& options);

// Each returns the process exit code.
int crossoverCommand(const CrossoverOptions& options);
int accuracyCommand(const AccuracyOptions& options);
int barsCommand(const BarsOptions& options);
int scaleCommand(const ScaleOptions& options);
int calibrateCommand(const CalibrateOptions& options);

}  // namespace synvis::cli
