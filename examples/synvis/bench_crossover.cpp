// `synvis bench crossover`: every reduction strategy and k, per back end, algorithm, scene and
// resolution, in one run; CSV, plots and the crossover table (the thesis's question: does reducing
// part-way and counting the rest on the CPU beat both extremes, with a best mix per resolution?).
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include <CLI/CLI.hpp>

#include <synvis/session.hpp>

#include "core/rhi/backend.hpp"
#include "core/rhi/context.hpp"
#include "examples/synvis/bench_commands.hpp"
#include "examples/synvis/command_storage.hpp"
#include "examples/synvis/cli_options.hpp"
#include "examples/synvis/bench_lists.hpp"
#include "examples/synvis/bench_sweep.hpp"
#include "examples/synvis/bench_timing.hpp"
#include "examples/synvis/cli_report.hpp"
#include "examples/synvis/crossover_report.hpp"
#include "examples/synvis/cli_output.hpp"

namespace synvis::cli {

struct CrossoverOptions {
    std::string out_dir = "bench-out/crossover";
    std::string sizes = "64,100,128,256,511,512,1000,1024,2048,3000,4096";
    std::string backends = "fbo-mrt,rtt-copy,cpu-readback";
    std::string algorithms = "false-color,color,hazy";
    std::string scenes = "default,many";
    int runs = 10;
    int warmup = 1;
    std::string context = "auto";
    bool quick = false;
    // From sparse_side on every other k (1, 4, 16, ...); above large_side (about a second a query on
    // llvmpipe) also fewer runs: the default grid takes about 15 minutes there.
    int sparse_side = 2048;
    int large_side = 2048;
    int large_runs = 2;
    CLI::Option* sizes_option = nullptr;
    CLI::Option* runs_option = nullptr;
    CLI::Option* algorithms_option = nullptr;
    CLI::Option* scenes_option = nullptr;
};

namespace {

using Clock = std::chrono::steady_clock;

const std::vector<std::string> kCsvColumns = {
    "scene", "backend", "context", "algorithm", "width", "height", "strategy", "k", "runs",
    "total_ms_median", "total_ms_min", "total_ms_max", "render_ms_median", "compare_ms_median",
    "reduce_ms_median", "count_ms_median", "gpu_ms_median", "counts_checksum", "counts_match",
    "count_encoding", "note"};

std::string durationText(double seconds) {
    const long s = std::lround(std::max(0.0, seconds));
    return s >= 60 ? std::to_string(s / 60) + " min " + std::to_string(s % 60) + " s" : std::to_string(s) + " s";
}

// Rough cost of one evaluation: proportional to the pixels, plus a fixed part (passes, read-back).
double evaluationCost(const ViewSize& size) { return double(size.width) * double(size.height) + 200000.0; }

// Progress on stderr, at most every few seconds, with the time left estimated from the cost so far.
class Progress {
public:
    explicit Progress(double planned_cost) : planned_(planned_cost), start_(Clock::now()) {}
    void spent(double cost) { done_ += cost; }
    void replan(double delta) { planned_ += delta; }
    void say(const std::string& what, bool now = false) {
        const auto t = Clock::now();
        if (!now && t - last_ < std::chrono::seconds(5)) return;
        last_ = t;
        const double elapsed = std::chrono::duration<double>(t - start_).count();
        const double left = done_ > 0 ? elapsed * (planned_ - done_) / done_ : 0;
        char percent[16];
        std::snprintf(percent, sizeof percent, "%.0f%%", 100.0 * std::min(1.0, done_ / std::max(planned_, 1.0)));
        printMessage("crossover " + std::string(percent) + ": " + what + "; " + durationText(elapsed) + " so far" +
                     (done_ > 0 ? ", about " + durationText(left) + " left" : ""));
    }

private:
    double planned_, done_ = 0;
    Clock::time_point start_, last_{};
};

bool isLarge(const CrossoverOptions& o, const ViewSize& s) { return s.side() > o.large_side; }
bool isSparse(const CrossoverOptions& o, const ViewSize& s) { return s.side() >= o.sparse_side; }

int runsFor(const CrossoverOptions& o, const ViewSize& s) {
    return isLarge(o, s) ? std::min(o.runs, o.large_runs) : o.runs;
}

// Strategies a configuration is expected to measure, before it is probed: for the estimate only.
double expectedStrategies(const std::string& backend, const ViewSize& s, const CrossoverOptions& o) {
    if (backend == "cpu-readback") return 1;
    const int ks = int(std::log2(std::max(2, s.side() / 8)) / (isSparse(o, s) ? 2 : 1));
    return ks + 3;
}

}  // namespace

CLI::App* addCrossoverCommand(CLI::App& parent, CrossoverOptions*& options) {
    CLI::App* c = addCommandWithStorage(
        parent, options, "crossover",
        "Measure every reduction strategy (pingpong:k / copy-reduce:k for k = 1, 2, 4, ..., cpu, occlusion, compute, "
        "mipmap) per back end, algorithm, scene and resolution; write a CSV, plots (gnuplot) and the crossover table. "
        "k stops below the largest target rectangle's side (a larger k does no GPU step: that is the cpu strategy). "
        "Strategies a back end refuses are skipped with a note. One session per back end and size (rtt-copy draws "
        "into a drawable of the session's size). The default grid takes about 15 minutes on llvmpipe (2 cores): "
        "sizes from 2048 on take k = 1, 4, 16, ... and sizes above 2048 2 timed runs (the CSV's note column says so).");
    CrossoverOptions& storage = *options;
    c->add_option("--out", storage.out_dir, "Folder for crossover.csv, the plots and the table")
        ->type_name("DIR")
        ->capture_default_str();
    storage.sizes_option = c->add_option("--sizes", storage.sizes, "View sizes: N (N x N) or WxH, comma-separated")
                               ->type_name("SIZES")
                               ->check(sizeListValidator())
                               ->capture_default_str();
    c->add_option("--backends", storage.backends, "Back ends (one session per back end and size)")
        ->type_name("BACKENDS")
        ->check(backendListValidator())
        ->capture_default_str();
    storage.algorithms_option = c->add_option("--algorithms", storage.algorithms, "Algorithms")
                                    ->type_name("ALGORITHMS")
                                    ->check(algorithmListValidator())
                                    ->capture_default_str();
    storage.scenes_option =
        c->add_option("--scenes", storage.scenes, "default (the figure half behind the wall), many (16 targets)")
            ->type_name("SCENES")
            ->check(sceneListValidator())
            ->capture_default_str();
    storage.runs_option = c->add_option("--runs", storage.runs, "Timed runs per strategy (after warm-up)")
                              ->type_name("N")
                              ->check(CLI::Range(1, 100000))
                              ->capture_default_str();
    c->add_option("--warmup", storage.warmup, "Untimed runs per strategy first")
        ->type_name("N")
        ->check(CLI::Range(0, 1000))
        ->capture_default_str();
    addContextOption(*c, storage.context, "Context provider for every back end");
    c->add_flag("--quick", storage.quick,
                "A tiny grid for tests: sizes 64,100, 2 runs, the default scene (unless given explicitly)");
    return c;
}

int crossoverCommand(const CrossoverOptions& given) {
    CrossoverOptions options = given;
    if (options.quick) {
        if (options.sizes_option->count() == 0) options.sizes = "64,100";
        if (options.runs_option->count() == 0) options.runs = 2;
        if (options.scenes_option->count() == 0) options.scenes = "default";
    }
    std::vector<ViewSize> sizes;
    std::vector<std::string> backends, scenes;
    std::vector<Algorithm> algorithms;
    for (const std::string& problem :
         {parseSizeList(options.sizes, sizes), parseBackendList(options.backends, backends),
          parseAlgorithmList(options.algorithms, algorithms), parseSceneList(options.scenes, scenes)})
        if (!problem.empty()) return reportError(badInput(problem));

    std::error_code fs_error;
    std::filesystem::create_directories(options.out_dir, fs_error);
    if (fs_error || !std::filesystem::is_directory(options.out_dir))
        return reportError(badInput("--out " + options.out_dir + ": cannot create the folder"));
    const std::string csv_path = options.out_dir + "/crossover.csv";
    CsvWriter csv(csv_path, kCsvColumns);
    if (!csv.ok()) return reportError(badInput("--out " + options.out_dir + ": cannot write " + csv_path));

    double planned = 0;
    for (const ViewSize& s : sizes) {
        for (const std::string& b : backends)
            planned += double(scenes.size() * algorithms.size()) * evaluationCost(s) *
                       (1 + expectedStrategies(b, s, options) * (std::max(1, options.warmup) + runsFor(options, s)));
    }
    Progress progress(planned);
    progress.say("starting " + std::to_string(sizes.size()) + " sizes x " + std::to_string(backends.size()) +
                     " back ends x " + std::to_string(algorithms.size()) + " algorithms x " +
                     std::to_string(scenes.size()) + " scenes",
                 true);

    std::vector<CrossoverRow> rows;
    std::vector<std::string> errors;
    std::vector<Scene> scene_data;
    for (const std::string& name : scenes) scene_data.push_back(benchScene(name));

    for (const std::string& backend : backends) {
        bool announced = false;
        for (const ViewSize& size : sizes) {
            // One session per back end and size: rtt-copy draws into the context's drawable, made at
            // session creation, and a 64x64 view drawn in a 4096x4096 drawable costs what the drawable costs.
            SessionOptions session_options;
            session_options.context = options.context;
            session_options.backend = backend;
            session_options.width = size.width;
            session_options.height = size.height;
            Result<std::unique_ptr<Session>> created = Session::create(session_options);
            if (!created) {
                const std::string line = backend + " at " + size.text() + ": " + created.error().message;
                if (created.error().kind == ErrorKind::Unavailable) printMessage("note: skipped " + line);
                else errors.push_back(line);
                continue;
            }
            Session& session = **created;
            if (!announced) printMessage("back end " + backend + " on " + session.contextDescription());
            announced = true;
            for (std::size_t sc = 0; sc < scenes.size(); ++sc) {
                if (Status s = session.setScene(scene_data[sc]); !s) {
                    errors.push_back(backend + ", scene " + scenes[sc] + ": " + s.error().message);
                    continue;
                }
                for (Algorithm algorithm : algorithms) {
                    Observer observer = scene_data[sc].observers.front();
                    observer.width = size.width;
                    observer.height = size.height;
                    const std::string what = backend + ", " + scenes[sc] + " scene, " + size.text() + ", " +
                                             algorithmName(algorithm);
                    const double cost = evaluationCost(size);
                    const double expected = 1 + expectedStrategies(backend, size, options) *
                                                    (std::max(1, options.warmup) + runsFor(options, size));
                    progress.say(what, algorithm == algorithms.front());
                    Result<int> rect_side = largestTargetSide(session, observer, algorithm);
                    if (!rect_side) {
                        errors.push_back(what + ": " + rect_side.error().message);
                        progress.replan(-expected * cost);
                        continue;
                    }
                    const bool sparse = isSparse(options, size);
                    MeasureOptions measure;
                    measure.warmup = options.warmup;
                    measure.runs = runsFor(options, size);
                    double evaluations = 1;
                    measure.after_query = [&] {
                        ++evaluations;
                        progress.spent(cost);
                        progress.say(what);
                    };
                    progress.spent(cost);
                    Result<ConfigResult> measured = measureStrategies(
                        session, observer, algorithm, strategiesToTry(size.side(), *rect_side, sparse), measure);
                    progress.replan((evaluations - expected) * cost);
                    if (!measured) {
                        errors.push_back(what + ": " + measured.error().message);
                        continue;
                    }
                    for (const std::string& r : measured->refused)
                        if (size.text() == sizes.front().text() && algorithm == algorithms.front() && sc == 0)
                            printMessage("note: " + backend + " refuses " + r + " (skipped)");
                    for (const std::string& m : measured->mismatches) errors.push_back(what + ": counts differ: " + m);
                    std::string note;
                    if (sparse) note = "k = 1, 4, 16, ... from " + std::to_string(options.sparse_side);
                    if (measure.runs < options.runs)
                        note += "; " + std::to_string(measure.runs) + " runs above " + std::to_string(options.large_side);
                    if (!note.empty()) note += " (default grid kept short)";
                    for (StrategyResult& s : measured->strategies) {
                        CrossoverRow row{scenes[sc], backend, session.contextName(), algorithmName(algorithm), size,
                                         {}, s.runs.empty() ? "" : s.runs.front().count_encoding, note};
                        s.runs.clear();
                        row.strategy = std::move(s);
                        const StrategyResult& t = row.strategy;
                        const bool has_k = t.reduction.kind == Reduction::Kind::PingPong ||
                                           t.reduction.kind == Reduction::Kind::CopyReduce;
                        csv.row({row.scene, row.backend, row.context, row.algorithm, std::to_string(size.width),
                                 std::to_string(size.height), t.name, has_k ? std::to_string(t.reduction.stop_size) : "",
                                 std::to_string(measure.runs), fixed(t.total.median), fixed(t.total.min),
                                 fixed(t.total.max), fixed(t.render), fixed(t.compare), fixed(t.reduce),
                                 fixed(t.count()), fixed(t.gpu), t.checksum, t.counts_match ? "1" : "0",
                                 row.count_encoding, note});
                        rows.push_back(std::move(row));
                    }
                }
            }
        }
    }

    std::ostringstream table;
    printCrossoverTable(table, rows);
    resultOutput() << table.str();
    std::ofstream(options.out_dir + "/crossover_table.txt", std::ios::binary) << table.str();
    for (const std::string& problem : writeCrossoverPlots(options.out_dir, rows)) printMessage("note: no plot " + problem);
    printMessage("wrote " + csv_path + " (" + std::to_string(rows.size()) + " rows), crossover_table.txt and plots in " +
                 options.out_dir);
    for (const std::string& e : errors) printMessage("error: " + e);
    if (!errors.empty()) {
        printMessage(std::to_string(errors.size()) + " configuration(s) failed or counted differently (above)");
        return 1;
    }
    printMessage("counts check: every strategy counted what the first strategy counted, in every configuration");
    return 0;
}

}  // namespace synvis::cli
