// `synvis bench scale`: pairs per second of the batched frame against one observer and target at a
// time and against the Embree peer, over a grid of observers x targets x view sizes on generated
// scenes. A benchmark: F2 is reported, not asserted; the exit code is 1 only when something failed to
// run or the batched and one-by-one counts differ (that is a wrong answer, not a slow one).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <synvis/session.hpp>

#include "core/rhi/backend.hpp"
#include "core/util/clock.hpp"
#include "examples/synvis/bench_commands.hpp"
#include "examples/synvis/bench_plot.hpp"
#include "examples/synvis/bench_scale_measure.hpp"
#include "examples/synvis/bench_scale_report.hpp"
#include "examples/synvis/bench_timing.hpp"
#include "examples/synvis/cli_options.hpp"
#include "examples/synvis/cli_output.hpp"
#include "examples/synvis/cli_report.hpp"
#include "examples/synvis/scale_scene.hpp"

namespace synvis::cli {

struct ScaleOptions {
    std::string context = "auto";
    std::string backend = "auto";
    std::string algorithm = "false-color";
    int frames = 3;
    bool quick = false;
    std::string csv_path = "bench-scale.csv";
    std::string plot_path = "bench-scale.png";
    double one_by_one_budget_s = 20;
    int walls = 40;
    std::string targets_mesh = "box";
    std::string models_dir = "data/models";  // relative to the working directory: run from the source tree, or give --models
    std::vector<std::string> only;  // "16x16x256": observers x targets x side, instead of the grid
    double lod_error_px = 0.5;  // the LOD columns' bound; 0: none measured
    double lod_relative = 0.02;  // and the relative bound with it; 0: the pixel bound alone
};

namespace {

constexpr int kExitBadInput = 2;

std::vector<ScaleConfig> scaleGrid(bool quick) {
    if (quick) return {{1, 1, 128}, {1, 16, 128}, {4, 1, 128}, {4, 16, 128}};
    std::vector<ScaleConfig> grid;
    for (int side : {128, 256, 512})
        for (int observers : {1, 4, 16, 64}) {
            if (side == 512 && observers > 16) continue;  // 64 views of 512x512 take minutes a frame here
            for (int targets : {1, 16, 64, 256}) grid.push_back({observers, targets, side});
        }
    return grid;
}

// One-by-one costs a scene pass per observer and a target pass per pair: scaled from the costliest
// configuration measured so far at the same size, that says which ones would blow the budget before
// running them.
class OneByOneEstimate {
public:
    void measured(const ScaleRow& row) {
        if (row.one_by_one_frames == 0) return;
        Known& k = known_[row.config.side];
        if (work(row.config) >= k.work) k = {work(row.config), row.one_by_one_ms};
    }
    double estimateMs(const ScaleConfig& c) const {
        const auto found = known_.find(c.side);
        if (found == known_.end() || found->second.work <= 0) return -1;
        return found->second.ms * work(c) / found->second.work;
    }

private:
    struct Known {
        double work = 0, ms = 0;
    };
    static double work(const ScaleConfig& c) { return double(c.observers) + double(c.pairs()); }
    std::map<int, Known> known_;
};

std::vector<std::string> algorithmChoices() {
    std::vector<std::string> names;
    for (Algorithm algorithm : allAlgorithms()) names.push_back(algorithmName(algorithm));
    return names;
}

std::vector<std::string> backendChoices() {
    std::vector<std::string> names = {"auto"};
    for (const BackendInfo& backend : backends()) names.push_back(backend.name);
    return names;
}

std::string configText(const ScaleConfig& c) {
    return std::to_string(c.observers) + " observers x " + std::to_string(c.targets) + " targets at " +
           std::to_string(c.side) + "x" + std::to_string(c.side);
}

}  // namespace

CLI::App* addScaleCommand(CLI::App& parent, ScaleOptions*& options) {
    static ScaleOptions storage;
    options = &storage;
    CLI::App* c = parent.add_subcommand(
        "scale",
        "Pairs per second of the batched frame vs one observer and target at a time vs the Embree peer (a ray per "
        "pixel over each view, over each target's rectangle, 12-ray line of sight), over observers {1,4,16,64} x "
        "targets {1,16,64,256} at 128x128 and 256x256, and 512x512 up to 16 observers. Exit 1 when batched and "
        "one-by-one counts differ.");
    addContextOption(*c, storage.context, "Context provider");
    c->add_option("--backend", storage.backend, "Back end (auto: the first that can run here)")
        ->type_name("BACKEND")
        ->check(CLI::IsMember(backendChoices()))
        ->capture_default_str();
    c->add_option("--algorithm", storage.algorithm, "Visibility algorithm")
        ->type_name("ALGORITHM")
        ->check(CLI::IsMember(algorithmChoices()))
        ->capture_default_str();
    c->add_option("--frames", storage.frames, "Timed frames per method and configuration, after one warm-up")
        ->type_name("N")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    c->add_flag("--quick", storage.quick,
                "Observers {1,4} x targets {1,16} at 128x128, 1 frame: for tests, the figures mean nothing");
    c->add_option("--csv", storage.csv_path, "CSV of every configuration")->type_name("FILE")->capture_default_str();
    c->add_option("--plot", storage.plot_path, "Pairs per second against observers x targets (gnuplot)")
        ->type_name("FILE.png")
        ->capture_default_str();
    c->add_option("--one-by-one-budget", storage.one_by_one_budget_s,
                  "Skip the one-by-one path (\"skipped\" in the CSV) where one frame of it would take longer")
        ->type_name("SECONDS")
        ->check(CLI::Range(0.0, 1e6))
        ->capture_default_str();
    c->add_option("--walls", storage.walls, "Walls in each generated scene")
        ->type_name("N")
        ->check(CLI::Range(0, 100000))
        ->capture_default_str();
    c->add_option("--targets-mesh", storage.targets_mesh, "box: 12-triangle boxes; models: the figures in --models")
        ->type_name("box|models")
        ->check(CLI::IsMember({"box", "models"}))
        ->capture_default_str();
    c->add_option("--only", storage.only,
                  "Run only these configurations, each OBSERVERSxTARGETSxSIDE (e.g. 16x16x256 for F2)")
        ->type_name("OxTxS");
    c->add_option("--lod-error", storage.lod_error_px,
                  "Also time every frame with this level-of-detail bound (pixels) and measure its visible-fraction "
                  "error against full detail (0: leave the LOD columns out)")
        ->type_name("PX")
        ->check(lodErrorValidator())
        ->capture_default_str();
    c->add_option("--lod-relative", storage.lod_relative,
                  "With --lod-error: a level only where its silhouette band is at most this fraction of the object's "
                  "projected area (0: the pixel bound alone)")
        ->type_name("FRACTION")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    c->add_option("--models", storage.models_dir,
                  "Where the figure meshes are (for --targets-mesh models), or one OBJ file that every figure is")
        ->type_name("DIR")
        ->capture_default_str();
    return c;
}

// The default, data/models, is read from the working directory, else from the source tree the binary
// was built in (build directories sit in the repository root).
static std::string resolveModelsDir(const std::string& given) {
    std::error_code error;
    if (given != "data/models" || std::filesystem::exists(given, error)) return given;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
    if (error) return given;
    const std::filesystem::path beside = self.parent_path() / ".." / "data" / "models";
    return std::filesystem::exists(beside, error) ? beside.lexically_normal().string() : given;
}

int scaleCommand(const ScaleOptions& given) {
    ScaleOptions o = given;
    if (o.quick) o.frames = 1;
    ScaleMeasureOptions measure;
    measure.algorithm = *parseAlgorithm(o.algorithm);
    measure.frames = o.frames;
    measure.walls = o.walls;
    measure.one_by_one_budget_ms = o.one_by_one_budget_s * 1000.0;
    measure.lod_error_px = o.lod_error_px;
    measure.lod_relative = o.lod_relative;
    if (o.targets_mesh == "models") {
        o.models_dir = resolveModelsDir(o.models_dir);
        // One OBJ file: every figure is that mesh (the bunny for L1 and L2).
        measure.target_models = std::filesystem::is_regular_file(o.models_dir) ? std::vector<std::string>{o.models_dir}
                                                                               : scaleSceneModels(o.models_dir);
        if (measure.target_models.empty()) {
            printMessage("--targets-mesh models: no figure meshes (stanford-bunny.obj, spot.obj, ...) in '" +
                         o.models_dir + "'; give --models DIR");
            return kExitBadInput;
        }
    }

    SessionOptions session_options;
    session_options.context = o.context;
    session_options.backend = o.backend;
    session_options.width = session_options.height = 512;  // the largest view in the grid
    auto session = Session::create(session_options);
    if (!session) return reportError(session.error());

    CsvWriter csv(o.csv_path, scaleCsvColumns());
    if (!csv.ok()) {
        printMessage("cannot write " + o.csv_path);
        return 1;
    }
    const ScaleRunInfo info{o.algorithm, o.targets_mesh, o.frames, o.lod_error_px};
    std::vector<ScaleConfig> grid = scaleGrid(o.quick);
    if (!o.only.empty()) {
        grid.clear();
        for (const std::string& text : o.only) {
            ScaleConfig config;
            char tail = 0;
            if (std::sscanf(text.c_str(), "%dx%dx%d%c", &config.observers, &config.targets, &config.side, &tail) != 3 ||
                config.observers < 1 || config.targets < 0 || config.side < 1 || config.side > 4096) {
                printMessage("--only " + text + ": expected OBSERVERSxTARGETSxSIDE, e.g. 16x16x256");
                return kExitBadInput;
            }
            grid.push_back(config);
        }
    }
    printMessage("bench scale: " + std::to_string(grid.size()) + " configurations on " + (*session)->backendName() +
                 " (" + (*session)->contextName() + "), " + o.algorithm + ", " + o.targets_mesh + " targets, " +
                 std::to_string(o.walls) + " walls, " + std::to_string(o.frames) +
                 (o.frames == 1 ? " frame" : " frames") + " each after a warm-up");

    std::vector<ScaleRow> rows;
    std::vector<std::string> mismatches;
    OneByOneEstimate estimate;
    const auto start = Clock::now();
    for (std::size_t i = 0; i < grid.size(); ++i) {
        const ScaleConfig& config = grid[i];
        measure.one_by_one_estimate_ms = estimate.estimateMs(config);
        Result<ScaleRow> row = measureScaleConfig(**session, config, measure);
        if (!row) {
            printMessage("error: " + configText(config) + ": " + row.error().message);
            return 1;
        }
        estimate.measured(*row);
        csv.row(scaleCsvRow(*row, info));
        char progress[64];
        std::snprintf(progress, sizeof progress, "[%zu/%zu, %.0f s] ", i + 1, grid.size(), msSince(start) / 1000.0);
        printMessage(progress + scaleSummaryLine(*row) + "; batched: " + row->batched_split);
        if (!row->counts_match) {
            mismatches.push_back(configText(config) + ": " + row->mismatch);
            printMessage("COUNTS DIFFER, batched vs one by one: " + mismatches.back());
        }
        rows.push_back(std::move(*row));
    }

    printScaleTable(resultOutput(), rows, info);
    resultOutput() << "\n" << f2Line(rows, info) << "\n";
    resultOutput().flush();
    if (!gnuplotAvailable()) printMessage("no plot: gnuplot is not installed (Debian: apt-get install gnuplot-nox)");
    if (std::string problem = writeScalePlot(o.plot_path, rows, info); !problem.empty() && gnuplotAvailable())
        printMessage("plot: " + problem);
    printMessage("wrote " + o.csv_path + (gnuplotAvailable() ? " and " + o.plot_path : std::string()));
    if (!mismatches.empty()) {
        printMessage("error: batched and one-by-one counts differ in " + std::to_string(mismatches.size()) +
                     " configuration(s):");
        for (const std::string& m : mismatches) printMessage("  " + m);
        return 1;
    }
    return 0;
}

}  // namespace synvis::cli
