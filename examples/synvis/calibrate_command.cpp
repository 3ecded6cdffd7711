// `synvis calibrate`: measures the reduction strategies briefly on this context, per back end, size
// and algorithm, and writes the fastest of each into the calibration cache that `--reduction auto`
// reads (core/counting/reduction_choice.hpp), keyed by the GL renderer and version and the back end.
#include <ctime>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include <synvis/session.hpp>

#include "core/rhi/backend.hpp"
#include "core/rhi/context.hpp"
#include "core/counting/reduction_choice.hpp"
#include "examples/synvis/bench_commands.hpp"
#include "examples/synvis/command_storage.hpp"
#include "examples/synvis/cli_options.hpp"
#include "examples/synvis/bench_lists.hpp"
#include "examples/synvis/bench_sweep.hpp"
#include "examples/synvis/cli_report.hpp"
#include "examples/synvis/cli_output.hpp"
#include "core/query/session_access.hpp"

namespace synvis::cli {

struct CalibrateOptions {
    std::string backend = "all";
    std::string context = "auto";
    std::string out;  // empty: calibrationPath()
    std::string sizes = "128,512,2048";
    std::string algorithms = "false-color,color,hazy";
    int runs = 5;
    int warmup = 1;
};

namespace {

std::string utcNow() {
    const std::time_t now = std::time(nullptr);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    return text;
}

// One back end's calibration, or why there is none (Unavailable: it cannot run here).
Result<Calibration> calibrateBackend(const std::string& backend, const CalibrateOptions& o,
                                     const std::vector<ViewSize>& sizes, const std::vector<Algorithm>& algorithms) {
    SessionOptions s;
    s.context = o.context;
    s.backend = backend;
    for (const ViewSize& size : sizes) s.width = std::max(s.width, size.width), s.height = std::max(s.height, size.height);
    auto session = Session::create(s);
    if (!session) return session.error();
    const Scene scene = benchScene("default");
    SYNVIS_TRY((*session)->setScene(scene));
    Calibration calibration;
    calibration.key = calibrationKey(synvis::SessionAccess::device(**session).caps(), (*session)->backendName());
    calibration.context = (*session)->contextName();
    calibration.measured = utcNow();
    for (const ViewSize& size : sizes)
        for (Algorithm algorithm : algorithms) {
            Observer observer = scene.observers.front();
            observer.width = size.width;
            observer.height = size.height;
            auto rect = largestTargetSide(**session, observer, algorithm);
            if (!rect) return rect.error();
            MeasureOptions m;
            m.warmup = o.warmup;
            m.runs = o.runs;
            // Brief: every other k, the same steps the crossover sweep takes at large sizes.
            auto measured = measureStrategies(**session, observer, algorithm, strategiesToTry(size.side(), *rect, true), m);
            if (!measured) return measured.error();
            if (!measured->mismatches.empty())
                return internalError(backend + " " + size.text() + " " + algorithmName(algorithm) +
                                     ": counts differ: " + measured->mismatches.front());
            CalibrationEntry entry;
            entry.algorithm = algorithmName(algorithm);
            entry.width = size.width;
            entry.height = size.height;
            const StrategyResult* best = nullptr;
            for (const StrategyResult& r : measured->strategies) {
                entry.candidates.emplace_back(r.name, r.count());
                if (!best || r.count() < best->count()) best = &r;
            }
            if (!best) continue;
            entry.reduction = best->name;
            entry.count_ms = best->count();
            resultOutput() << "  " << backend << " " << size.text() << " " << entry.algorithm << ": " << entry.reduction
                      << " (" << entry.count_ms << " ms count time, of " << measured->strategies.size()
                      << " strategies)\n";
            calibration.entries.push_back(std::move(entry));
        }
    return calibration;
}

}  // namespace

CLI::App* addCalibrateCommand(CLI::App& parent, CalibrateOptions*& options) {
    CLI::App* c = addCommandWithStorage(
        parent, options, "calibrate",
        "Measure the reduction strategies briefly on this context (per back end, size and algorithm) and write "
        "the fastest into the calibration cache that `--reduction auto` reads: $SYNVIS_CALIBRATION, else "
        "$XDG_CACHE_HOME/synvis/calibration.json, else ~/.cache/synvis/calibration.json");
    CalibrateOptions& storage = *options;
    std::vector<std::string> backend_names = {"all"};
    for (const BackendInfo& b : backends()) backend_names.push_back(b.name);
    c->add_option("--backend", storage.backend, "Back end to calibrate (all: every one that runs here)")
        ->type_name("BACKEND")
        ->check(CLI::IsMember(backend_names))
        ->capture_default_str();
    addContextOption(*c, storage.context, "Context provider");
    c->add_option("--out", storage.out, "Calibration file to write (default: the cache path above)")->type_name("FILE");
    c->add_option("--sizes", storage.sizes, "View sizes to measure: N (N x N) or WxH, comma-separated")
        ->type_name("SIZES")
        ->check(sizeListValidator())
        ->capture_default_str();
    c->add_option("--algorithms", storage.algorithms, "Algorithms to measure")
        ->type_name("ALGORITHMS")
        ->check(algorithmListValidator())
        ->capture_default_str();
    c->add_option("--runs", storage.runs, "Timed runs per strategy")
        ->type_name("N")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    c->add_option("--warmup", storage.warmup, "Untimed runs per strategy first")
        ->type_name("N")
        ->check(CLI::Range(0, 1000))
        ->capture_default_str();
    return c;
}

int calibrateCommand(const CalibrateOptions& o) {
    std::vector<ViewSize> sizes;
    std::vector<Algorithm> algorithms;
    for (const std::string& problem : {parseSizeList(o.sizes, sizes), parseAlgorithmList(o.algorithms, algorithms)})
        if (!problem.empty()) return reportError(badInput(problem));
    const std::string path = o.out.empty() ? calibrationPath() : o.out;

    // What the file already holds for other renderers and back ends is kept.
    CalibrationFile file;
    if (Result<CalibrationFile> existing = readCalibrationFile(path); existing)
        file = std::move(*existing);
    else
        printMessage("warning: " + existing.error().message + "; writing it anew");

    std::vector<std::string> names;
    if (o.backend == "all")
        for (const BackendInfo& b : backends()) names.push_back(b.name);
    else
        names.push_back(o.backend);
    int written = 0;
    for (const std::string& backend : names) {
        resultOutput() << "calibrating " << backend << "\n";
        Result<Calibration> calibration = calibrateBackend(backend, o, sizes, algorithms);
        if (!calibration) {
            // A back end that cannot run here is only skipped when all were asked for.
            if (o.backend == "all" && calibration.error().kind == ErrorKind::Unavailable) {
                printMessage("note: skipped " + backend + ": " + calibration.error().message);
                continue;
            }
            return reportError(calibration.error());
        }
        replaceCalibration(file, std::move(*calibration));
        ++written;
    }
    if (written == 0) return reportError(unavailable("no back end could be calibrated here"));
    if (Status saved = writeCalibrationFile(path, file); !saved) return reportError(saved.error());
    printMessage("wrote " + path + " (" + std::to_string(written) + " back end(s))");
    return 0;
}

}  // namespace synvis::cli
