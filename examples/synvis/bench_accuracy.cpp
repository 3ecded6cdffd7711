// `synvis bench accuracy`: the visible-fraction error of every synthetic-vision configuration and of
// the ray-casting peer against supersampled ray-cast truth, set against their run times.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <CLI/CLI.hpp>

#include <synvis/reduction.hpp>
#include <synvis/session.hpp>

#include "core/query/pixel_compare.hpp"
#include "core/query/sample_grid.hpp"
#include "core/rhi/backend.hpp"
#include "core/rhi/context.hpp"
#include "examples/synvis/accuracy_report.hpp"
#include "examples/synvis/command_storage.hpp"
#include "examples/synvis/accuracy_suite.hpp"
#include "examples/synvis/bench_commands.hpp"
#include "examples/synvis/cli_options.hpp"
#include "examples/synvis/cli_report.hpp"
#include "examples/synvis/cli_output.hpp"
#if SYNVIS_WITH_EMBREE
#include "raycast/embree_scene.hpp"
#include "raycast/line_of_sight.hpp"
#include "raycast/pixel_rays.hpp"
#include "core/query/session_access.hpp"
#include "core/util/clock.hpp"
#endif

namespace synvis::cli {

struct AccuracyOptions {
    std::string out_dir = "bench-out/accuracy";
    std::string sizes = "32,64,128,256,512,1024,2048";
    std::string backends = "fbo-mrt,rtt-copy,cpu-readback";
    std::string algorithms = "color,false-color,hazy";
    std::string context = "auto";
    int runs = 3;
    int truth_supersampling = 4;
    std::string lod_errors = "0,0.5,1,2";  // level-of-detail bounds in pixels; 0 is full detail
    double lod_relative = 0.02;  // with them: a level's silhouette band at most this fraction of the area
    std::string samples = "1,4,16";        // samples per pixel; 1 is always measured
    std::string sampling = "auto";         // where they lie, each a configuration: auto, multisample, grid
    bool quick = false;
    bool sizes_given = false, lod_errors_given = false, samples_given = false;
    std::string data_dir, models_dir;
};

namespace {

constexpr const char* kHelpFooter = R"(The scenes (examples/synvis/accuracy_suite.cpp):
  default  the built-in scene with the figure half behind the wall (eye x = 5)
  far      four figures 150 to 1800 units away, two partly behind walls (small and sub-pixel targets)
  effects  docs/scenes/effects.json: in the open, behind glass, behind a cut-out net, mostly behind a
           wall, behind a screen of the target's own colour
  models   the Stanford bunny behind a crate and the textured Spot behind a fence (data/models)
  (--quick: the default scene only)
What is measured:
  Truth, per target: Embree rays through a 4 x 4 grid of sample points in every pixel at the finest
  size asked for (--truth-supersampling), through the observer's own camera. Where --samples asks
  for more than one sample per pixel, the grid is raised to an even multiple of the densest
  configuration's columns (8 x 8 for 16 samples' 4 x 4), so no truth ray sits on a sample point
  that a configuration counts: otherwise its error would be near zero by construction. 'total' is the samples
  whose ray meets the target when it is alone; the fractions below are of that total.
    clear fraction:   the first surface of any kind along the ray is the target.
    reached fraction: the first opaque surface is the target (translucent surfaces are looked
                      through, cut-away texels are not there).
  Each method is compared with the truth that means what the method means:
    color, false-color      visible / total              against the clear fraction
                            (a translucent pane hides the target, as these algorithms define it);
    hazy                    (visible + hazy) / total     against the reached fraction
                            (seen, clearly or through a pane or fog);
    line of sight           passing rays / rays cast     against the reached fraction;
    rays per pixel          reached pixels / covered     against the reached fraction.
  Error = |measured - truth| in percentage points, mean and worst over every target of the suite
  (targets the truth itself does not see are left out; a target a method misses counts as 0).
  Time = median wall clock of one whole query on a scene (all its targets) after a warm-up,
  averaged over the scenes; scene upload and BVH build are not included.
  Rays per pixel: one ray per pixel centre over the whole view, 2 threads, 16-ray packets.
  Line of sight: 1 ray (1 of 1), 5 rays (3 of 5), 12 rays (8 of 12), aimed at fixed points of the
  target's bounding box as the eye sees it (raycast/line_of_sight.hpp).
Output in --out: accuracy_rows.csv (per configuration and target), accuracy_summary.csv,
accuracy_pareto.png (gnuplot; without gnuplot the .dat and .gp files are written).)";

#if SYNVIS_WITH_EMBREE
const std::vector<std::string>& knownAlgorithms() {
    static const std::vector<std::string> names = {"color", "false-color", "hazy"};
    return names;
}

std::vector<std::string> splitList(const std::string& text) {
    std::vector<std::string> items;
    std::stringstream in(text);
    for (std::string item; std::getline(in, item, ',');) items.push_back(item);
    return items;
}

std::string joined(const std::vector<std::string>& items) {
    std::string out;
    for (const std::string& item : items) out += (out.empty() ? "" : ", ") + item;
    return out;
}

Result<std::vector<int>> parseSizes(const std::string& text) {
    std::vector<int> sizes;
    for (const std::string& item : splitList(text)) {
        const bool digits = !item.empty() && item.size() <= 5 &&
                            std::all_of(item.begin(), item.end(), [](char c) { return c >= '0' && c <= '9'; });
        const int value = digits ? std::stoi(item) : 0;
        if (!digits || value < 8 || value > 16384 || (value & (value - 1)) != 0)
            return badInput("--sizes: '" + item + "' is not a power of two from 8 to 16384 (e.g. --sizes 32,64,128)");
        sizes.push_back(value);
    }
    if (sizes.empty()) return badInput("--sizes: no size given (e.g. --sizes 32,64,128)");
    std::sort(sizes.begin(), sizes.end());
    sizes.erase(std::unique(sizes.begin(), sizes.end()), sizes.end());
    return sizes;
}

Result<std::vector<std::string>> parseNames(const std::string& text, const std::vector<std::string>& known,
                                            const char* option, const char* what) {
    std::vector<std::string> names;
    for (const std::string& item : splitList(text)) {
        if (std::find(known.begin(), known.end(), item) == known.end())
            return badInput(std::string(option) + ": '" + item + "' is not " + what + "; expected one of " + joined(known));
        if (std::find(names.begin(), names.end(), item) == names.end()) names.push_back(item);
    }
    if (names.empty()) return badInput(std::string(option) + ": nothing given; expected some of " + joined(known));
    return names;
}

// The reductions measured on each back end: they give the same counts, so the first one is the
// one the error comes from, and the others add their times.
std::vector<std::string> reductionsFor(const std::string& backend, bool quick) {
    std::vector<std::string> list;
    if (backend == "fbo-mrt") list = {"cpu", "pingpong:1", "occlusion"};
    else if (backend == "rtt-copy") list = {"cpu", "copy-reduce:1"};
    else list = {"cpu"};
    if (quick) list.resize(1);
    return list;
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n == 0 ? 0.0 : n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// One line on stderr every few seconds while the work is long.
class Progress {
public:
    explicit Progress(int total) : total_(total) {}
    void step(const std::string& what) {
        ++done_;
        if (std::chrono::steady_clock::now() - last_ < std::chrono::seconds(2)) return;
        last_ = std::chrono::steady_clock::now();
        printMessage("accuracy: " + what + " (" + std::to_string(done_) + " of " + std::to_string(total_) + ")");
    }

private:
    int total_ = 0, done_ = 0;
    std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

Observer resized(const Observer& base, int width) {
    Observer o = base;
    o.height = std::max(1, int(std::lround(double(width) * base.height / base.width)));
    o.width = width;
    return o;
}

// Where the effects scene and the meshes are: the option, else beside the binary's source tree
// (build dirs sit in the repository root), else the working directory.
std::string findDirectory(const std::string& given, const std::vector<std::filesystem::path>& candidates,
                          const char* probe) {
    if (!given.empty()) return given;
    for (const auto& dir : candidates) {
        std::error_code error;
        if (std::filesystem::exists(dir / probe, error)) return dir.lexically_normal().string();
    }
    return {};
}

std::filesystem::path executableDir() {
    std::error_code error;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
    return error ? std::filesystem::current_path() : self.parent_path();
}

struct TargetTruth {
    std::string name;
    std::uint64_t total = 0;
    double clear = 0.0, reached = 0.0;
};

struct PreparedScene {
    const AccuracyScene* source = nullptr;
    std::unique_ptr<raycast::EmbreeScene> rays;
    std::vector<TargetTruth> truth;  // EmbreeScene::targets() order, which is the library's order too
};

// The median time of `runs` calls after one warm-up call; `body` returns false to stop on an error.
template <class Body>
double timed(int runs, Body body) {
    std::vector<double> times;
    for (int run = 0; run <= runs; ++run) {
        const auto start = std::chrono::steady_clock::now();
        if (!body()) return -1.0;
        if (run > 0) times.push_back(msSince(start));
    }
    return median(times);
}

void addPeerRows(const PreparedScene& scene, const std::vector<int>& sizes, int runs, std::vector<AccuracyRow>& rows,
                 Progress& progress) {
    const Observer& base = scene.source->scene.observers.front();
    for (const raycast::LineOfSightTest& test : raycast::classicLineOfSightTests()) {
        std::vector<raycast::LineOfSightTarget> results;
        const double ms = timed(runs, [&] {
            results = raycast::lineOfSight(*scene.rays, base, test);
            return true;
        });
        for (std::size_t k = 0; k < results.size(); ++k) {
            if (scene.truth[k].total == 0) continue;
            rows.push_back({scene.source->name, results[k].name, "line-of-sight", test.name, "embree", "-", 0, 0, 0,
                            results[k].cast, results[k].visible_fraction, scene.truth[k].reached, ms});
        }
        progress.step(scene.source->name + ": line of sight, " + test.name);
    }
    for (int size : sizes) {
        const Observer observer = resized(base, size);
        raycast::PixelRayResult result;
        const double ms = timed(runs, [&] {
            Result<raycast::PixelRayResult> cast = raycast::castPixelRays(*scene.rays, observer);
            if (cast) result = std::move(*cast);
            return cast.ok();
        });
        if (ms < 0) continue;
        for (std::size_t k = 0; k < result.targets.size(); ++k) {
            if (scene.truth[k].total == 0) continue;
            rows.push_back({scene.source->name, result.targets[k].name, "pixel-rays", "1 ray/pixel", "embree", "-", size,
                            observer.width, observer.height, (long long)result.targets[k].total,
                            result.targets[k].reached_fraction, scene.truth[k].reached, ms});
        }
        progress.step(scene.source->name + ": rays per pixel, " + std::to_string(observer.width) + "x" +
                      std::to_string(observer.height));
    }
}

struct BackendRun {
    std::string name;
    std::unique_ptr<Session> session;
};

// "0,0.5,1": bounds in pixels, 0 first (the full detail the others are compared with), each once.
Result<std::vector<double>> parseLodErrors(const std::string& text) {
    std::vector<double> bounds = {0.0};
    for (const std::string& item : splitList(text)) {
        char* end = nullptr;
        const double value = std::strtod(item.c_str(), &end);
        if (item.empty() || *end != '\0' || !std::isfinite(value) || value < 0.0 || value > 1000.0)
            return badInput("--lod-errors: '" + item + "' is not a bound in pixels from 0 to 1000");
        if (std::find(bounds.begin(), bounds.end(), value) == bounds.end()) bounds.push_back(value);
    }
    return bounds;
}

std::string boundText(double bound) {
    std::ostringstream s;
    s << bound;
    return s.str();
}

// "1,4,16": samples per pixel, 1 first (the one-sample counts), each once; 1, 2, 4, 8 or 16.
Result<std::vector<int>> parseSampleCounts(const std::string& text) {
    std::vector<int> counts = {1};
    for (const std::string& item : splitList(text)) {
        const bool digits = !item.empty() && item.size() <= 2 &&
                            std::all_of(item.begin(), item.end(), [](char c) { return c >= '0' && c <= '9'; });
        if (!digits || !sampleGridFor(std::stoi(item)))
            return badInput("--samples: '" + item + "' is not a number of samples per pixel; expected " +
                            allowedSampleCounts() + " (e.g. --samples 1,4,16)");
        if (std::find(counts.begin(), counts.end(), std::stoi(item)) == counts.end()) counts.push_back(std::stoi(item));
    }
    return counts;
}

// The truth's samples per pixel along each axis. A configuration with sx samples across a pixel at
// width w puts them at odd multiples of 1/(2 w sx); the truth at the finest width F with S per axis
// at odd multiples of 1/(2 F S). When F S / (w sx) is even, no odd multiple of the one is an odd
// multiple of the other: no truth ray sits on a configuration's sample point, whatever the size, and
// the truth is twice as dense as the densest configuration at least. So S is raised to a multiple of
// twice the most columns (rows are never more than columns) that --samples asks for.
// Multisampled counts sit where the context puts them: the standard 2 and 4 sample patterns on the
// 1/8 pixel grid, 8 and 16 on the 1/16 grid (D3D's, which Mesa and most hardware use). A truth with
// S a multiple of that denominator D has its rays at odd multiples of 1/(2S), never at m/D. So S is
// also raised to a multiple of D; bench accuracy checks the declared positions against it.
int multisampleDenominator(const std::vector<int>& sample_counts) {
    int most = 1;
    for (int n : sample_counts) most = std::max(most, n);
    return most == 1 ? 1 : most <= 4 ? 8 : 16;
}

int truthSupersampling(int asked, const std::vector<int>& sample_counts) {
    int columns = 1;
    for (int n : sample_counts)
        if (auto grid = sampleGridFor(n)) columns = std::max(columns, grid->columns);
    if (columns == 1) return asked;
    int step = 2 * columns;
    for (const int d = multisampleDenominator(sample_counts); step % d != 0;) step += 2 * columns;
    return (asked + step - 1) / step * step;
}

// Whether every declared position of these counts is a multiple of 1 / denominator (see above).
bool positionsOnGrid(const rhi::DeviceDeclaration& device, const std::vector<int>& sample_counts, int denominator) {
    for (int n : sample_counts)
        if (const rhi::MultisamplePattern* p = device.multisamplePattern(n))
            for (const auto& at : p->positions)
                for (float v : at)
                    if (std::fabs(v * float(denominator) - std::round(v * float(denominator))) > 1e-6f) return false;
    return true;
}

// " 4 samples grid", " 4 samples multisample": a configuration's samples and where they lie.
std::string samplesText(int samples, SamplePattern pattern, const rhi::DeviceDeclaration& device) {
    if (samples == 1) return {};
    const bool multisampled = pattern != SamplePattern::Grid && device.multisamplePattern(samples);
    return " " + std::to_string(samples) + " samples " + (multisampled ? "multisample" : "grid");
}

// "auto,grid": each pattern once, every one of auto, multisample, grid.
Result<std::vector<SamplePattern>> parseSamplePatterns(const std::string& text) {
    std::vector<SamplePattern> patterns;
    for (const std::string& item : splitList(text)) {
        const auto pattern = parseSamplePattern(item);
        if (!pattern)
            return badInput("--sampling: '" + item + "' is not a sample pattern; expected auto, multisample or grid "
                            "(e.g. --sampling auto,grid)");
        if (std::find(patterns.begin(), patterns.end(), *pattern) == patterns.end()) patterns.push_back(*pattern);
    }
    if (patterns.empty()) return badInput("--sampling: no pattern given (auto, multisample or grid)");
    return patterns;
}

// Every size x algorithm x reduction x level-of-detail bound x samples per pixel of one back end on
// one scene (already set on the session). A bound and a sample count other than 1 change the
// drawing only, so they are measured with the first reduction, each on its own (not crossed).
Status addSyntheticVisionRows(BackendRun& backend, const PreparedScene& scene, const std::vector<int>& sizes,
                              const std::vector<std::string>& algorithms, const std::vector<double>& lod_errors,
                              const std::vector<int>& sample_counts, const std::vector<SamplePattern>& patterns,
                              const AccuracyOptions& options, std::vector<AccuracyRow>& rows, Progress& progress) {
    const rhi::DeviceDeclaration& device = synvis::SessionAccess::device(*backend.session).declaration();
    const Observer& base = scene.source->scene.observers.front();
    for (int size : sizes) {
        const Observer observer = resized(base, size);
        const Caps& caps = synvis::SessionAccess::caps(*backend.session);
        if ((caps.maxTargetWidth() > 0 && observer.width > caps.maxTargetWidth()) ||
            (caps.maxTargetHeight() > 0 && observer.height > caps.maxTargetHeight())) {
            printMessage("warning: " + backend.name + ": " + std::to_string(observer.width) + "x" +
                         std::to_string(observer.height) + " is larger than this context allows; left out");
            continue;
        }
        for (const std::string& algorithm_name : algorithms) {
            const Algorithm algorithm = *parseAlgorithm(algorithm_name);
            const std::vector<std::string> reductions = reductionsFor(backend.name, options.quick);
            std::vector<double> full_detail;  // per target: the first reduction's measurement at full detail
            for (int samples : sample_counts)
            for (std::size_t pattern_index = 0; pattern_index < patterns.size(); ++pattern_index)
            for (double lod : lod_errors)
            for (const std::string& reduction_name : reductions) {
                const SamplePattern pattern = patterns[pattern_index];
                if (samples == 1 && pattern_index > 0) continue;  // one sample is the pixel centre, any pattern
                // A pattern that runs as another already measured (auto where there is no multisampling).
                if (samples > 1 && pattern_index > 0) {
                    bool same = false;
                    for (std::size_t q = 0; q < pattern_index; ++q)
                        same = same || samplesText(samples, patterns[q], device) == samplesText(samples, pattern, device);
                    if (same) continue;
                }
                if (samples > 1 && lod > 0.0) continue;
                // The bound and the samples change drawing only.
                if ((lod > 0.0 || samples > 1) && reduction_name != reductions.front()) continue;
                QueryOptions query;
                query.reduction = *parseReduction(reduction_name);
                query.lod_error_px = lod;
                query.lod_relative = options.lod_relative;
                query.samples = samples;
                query.sample_pattern = pattern;
                const std::string variant = (lod > 0.0 ? algorithm_name + " lod " + boundText(lod) + "px" : algorithm_name) +
                                            samplesText(samples, pattern, device);
                QueryResult last;
                Error failure;
                const double ms = timed(options.runs, [&] {
                    Result<QueryResult> result = backend.session->evaluate(observer, algorithm, query);
                    if (!result) {
                        failure = result.error();
                        return false;
                    }
                    last = std::move(*result);
                    return true;
                });
                progress.step(scene.source->name + ", " + backend.name + ", " + std::to_string(observer.width) + "x" +
                              std::to_string(observer.height) + ", " + variant + ", " + reduction_name);
                if (ms < 0) {
                    printMessage("warning: " + scene.source->name + ", " + backend.name + ", " + variant + ", " +
                                 reduction_name + " at " + std::to_string(size) + ": " + failure.message + "; left out");
                    continue;
                }
                const bool reference = lod == 0.0 && samples == 1 && reduction_name == reductions.front();
                if (reference) full_detail.assign(last.targets.size(), -1.0);
                for (std::size_t k = 0; k < scene.truth.size() && k < last.targets.size(); ++k) {
                    if (scene.truth[k].total == 0) continue;
                    const TargetResult& t = last.targets[k];
                    const bool hazy = algorithm == Algorithm::Hazy;
                    const double measured = hazy ? t.visible_fraction + t.hazy_fraction : t.visible_fraction;
                    AccuracyRow row{scene.source->name, t.name, "synthetic-vision", variant, backend.name,
                                    reduction_name, size, observer.width, observer.height, (long long)t.total,
                                    measured, hazy ? scene.truth[k].reached : scene.truth[k].clear, ms};
                    row.lod_error_px = lod;
                    row.samples_per_pixel = last.samples_per_pixel;
                    if (reference) full_detail[k] = measured;
                    if (lod > 0.0 && k < full_detail.size()) row.full_detail = full_detail[k];
                    rows.push_back(row);
                }
            }
        }
    }
    return {};
}

Result<PreparedScene> prepareScene(const AccuracyScene& source, int finest, int supersampling) {
    PreparedScene prepared;
    prepared.source = &source;
    Result<std::unique_ptr<raycast::EmbreeScene>> built = raycast::EmbreeScene::build(source.scene);
    if (!built) return built.error();
    prepared.rays = std::move(*built);
    raycast::PixelRayOptions truth_options;
    truth_options.supersampling = supersampling;
    truth_options.whole_view = false;  // only target rectangles matter for the fractions
    const Observer observer = resized(source.scene.observers.front(), finest);
    Result<raycast::PixelRayResult> truth = raycast::castPixelRays(*prepared.rays, observer, truth_options);
    if (!truth) return truth.error();
    for (const raycast::PixelRayTarget& t : truth->targets) {
        prepared.truth.push_back({t.name, t.total, t.clear_fraction, t.reached_fraction});
        if (t.total == 0)
            printMessage("warning: " + source.name + ": target " + t.name + " covers no truth sample; left out");
    }
    printMessage("accuracy: truth for " + source.name + ": " + std::to_string(observer.width * supersampling) + "x" +
                 std::to_string(observer.height * supersampling) + " samples in target rectangles, " +
                 std::to_string(truth->rays) + " rays, " + std::to_string(int(truth->time_ms)) + " ms");
    return prepared;
}

// The performance bar: false-colour at 512x512 on the default scene against one ray per pixel there.
// The two are timed in alternation, run for run, so that a change of machine load hits both alike.
void printBar(BackendRun* backend, const PreparedScene& scene, int runs) {
    const Observer observer = resized(scene.source->scene.observers.front(), 512);
    const int bar_runs = std::max(runs, 9);
    std::string rays_line;
    int best_packet = 1;
    double best_packet_ms = -1.0;
    for (int packet : {1, 4, 8, 16}) {
        raycast::PixelRayOptions ray_options;
        ray_options.packet = packet;
        const double ms = timed(bar_runs, [&] { return raycast::castPixelRays(*scene.rays, observer, ray_options).ok(); });
        std::ostringstream s;
        s << std::fixed << std::setprecision(2) << ms;
        rays_line += (rays_line.empty() ? "" : ", ") + std::to_string(packet) + ": " + s.str() + " ms";
        if (best_packet_ms < 0 || ms < best_packet_ms) best_packet_ms = ms, best_packet = packet;
    }
    resultOutput() << "\nrays per pixel at 512x512 on the default scene, by packet size (2 threads): " << rays_line << "\n";
    if (!backend) {
        resultOutput() << "bar: no back end ran, so the bar was not measured\n";
        return;
    }
    if (Status set = backend->session->setScene(scene.source->scene); !set) {
        resultOutput() << "bar: " << set.error().message << "\n";
        return;
    }
    QueryOptions query;
    query.reduction = *parseReduction(reductionsFor(backend->name, true).front());
    raycast::PixelRayOptions ray_options;
    ray_options.packet = best_packet;
    std::vector<double> sv_times, ray_times;
    for (int run = 0; run <= bar_runs; ++run) {
        auto start = std::chrono::steady_clock::now();
        if (!backend->session->evaluate(observer, Algorithm::FalseColor, query)) {
            resultOutput() << "bar: false-color on " << backend->name << " failed\n";
            return;
        }
        const double sv = msSince(start);
        start = std::chrono::steady_clock::now();
        if (!raycast::castPixelRays(*scene.rays, observer, ray_options)) return;
        const double rays = msSince(start);
        if (run > 0) sv_times.push_back(sv), ray_times.push_back(rays);  // run 0 warms up
    }
    const double sv = median(sv_times), rays = median(ray_times);
    resultOutput() << std::fixed << std::setprecision(3) << "bar: at equal resolution (512x512, default scene) synthetic vision "
              << "false-color on " << backend->name << " (" << query.reduction.name() << " reduction, render + count) takes "
              << sv << " ms against " << rays << " ms for Embree's ray per pixel (" << best_packet
              << "-ray packets, 2 threads), medians of " << bar_runs << " alternating runs: ray time / synthetic-vision time = "
              << std::setprecision(2) << rays / sv << " -> " << (sv < rays ? "met" : "not met") << " (synthetic vision is "
              << (sv < rays ? "faster" : "slower") << ")\n";
}

#endif  // SYNVIS_WITH_EMBREE

// A list whose default --quick changes: remembers whether it was given.
void addListOption(CLI::App& app, const std::string& name, std::string& value, bool& given,
                   const std::string& description) {
    app.add_option_function<std::string>(
           name,
           [&value, &given](const std::string& text) {
               value = text;
               given = true;
           },
           description)
        ->type_name("LIST");
}

}  // namespace

CLI::App* addAccuracyCommand(CLI::App& parent, AccuracyOptions*& options) {
    CLI::App* app = addCommandWithStorage(
        parent, options, "accuracy",
        "Visible-fraction error against run time: synthetic vision (every algorithm, back end, size) "
        "and the ray-casting peer (1, 5, 12 rays; a ray per pixel), against supersampled ray-cast truth");
    AccuracyOptions& storage = *options;
    app->footer(kHelpFooter);
    app->add_option("--out", storage.out_dir, "Directory for the CSV files and the plot (created)")
        ->type_name("DIR")
        ->capture_default_str();
    addListOption(*app, "--sizes", storage.sizes, storage.sizes_given,
                  "Image widths, powers of two, comma-separated (heights keep each scene's aspect) [default: " +
                  storage.sizes + "; 64,256 with --quick]");
    app->add_option("--backends", storage.backends, "Back ends, comma-separated")->type_name("LIST")->capture_default_str();
    app->add_option("--algorithms", storage.algorithms, "Algorithms, comma-separated")
        ->type_name("LIST")
        ->capture_default_str();
    addContextOption(*app, storage.context, "Context provider for every back end");
    app->add_option("--runs", storage.runs, "Timed runs per configuration after one warm-up; the median is reported")
        ->type_name("N")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    app->add_option("--truth-supersampling", storage.truth_supersampling,
                    "Truth samples per pixel along each axis at the finest size")
        ->type_name("S")
        ->check(CLI::Range(1, 16))
        ->capture_default_str();
    app->add_option("--data", storage.data_dir, "Directory holding effects.json [default: docs/scenes of the source tree]")
        ->type_name("DIR");
    app->add_option("--models", storage.models_dir,
                    "Directory holding stanford-bunny.obj, spot.obj, spot_texture.png [default: data/models of the source tree]")
        ->type_name("DIR");
    addListOption(*app, "--lod-errors", storage.lod_errors, storage.lod_errors_given,
                  "Level-of-detail bounds in pixels, comma-separated (0: full detail, always measured; the others with "
                  "the first reduction of each back end, their error also against full detail's) [default: " +
                  storage.lod_errors + "; 0 with --quick]");
    app->add_option("--lod-relative", storage.lod_relative,
                    "With the bounds: a level only where its silhouette band is at most this fraction of the "
                    "object's projected area (0: the pixel bound alone; run both to see what it saves and costs)")
        ->type_name("FRACTION")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    addListOption(*app, "--samples", storage.samples, storage.samples_given,
                  "Samples per pixel, comma-separated, each of 1, 2, 4, 8, 16 (1 always measured; the "
                  "others with the first reduction of each back end, at full detail) [default: " +
                  storage.samples + "; 1 with --quick]");
    app->add_option("--sampling", storage.sampling,
                    "Where those samples lie, comma-separated, each pattern a configuration: auto (multisampled "
                    "where the back end has the count, else the grid), multisample, grid (supersampled)")
        ->type_name("LIST")
        ->capture_default_str();
    app->add_flag("--quick", storage.quick,
                  "A tiny run for tests: the default scene only, sizes 64,256, one run, one reduction per back end");
    return app;
}

int accuracyCommand(const AccuracyOptions& given) {
#if !SYNVIS_WITH_EMBREE
    (void)given;
    return reportError(unavailable("bench accuracy needs the ray-casting peer, which needs Embree: configure with "
                                   "-DSYNVIS_WITH_EMBREE=ON (Debian: libembree-dev)"));
#else
    AccuracyOptions options = given;
    if (options.quick) {
        if (!options.sizes_given) options.sizes = "64,256";
        if (!options.lod_errors_given) options.lod_errors = "0";
        if (!options.samples_given) options.samples = "1";
        options.runs = 1;
    }
    Result<std::vector<int>> sizes = parseSizes(options.sizes);
    if (!sizes) return reportError(sizes.error());
    std::vector<std::string> known_backends;
    for (const BackendInfo& b : backends()) known_backends.push_back(b.name);
    Result<std::vector<std::string>> backend_names = parseNames(options.backends, known_backends, "--backends", "a back end");
    if (!backend_names) return reportError(backend_names.error());
    Result<std::vector<std::string>> algorithms = parseNames(options.algorithms, knownAlgorithms(), "--algorithms", "an algorithm");
    if (!algorithms) return reportError(algorithms.error());

    std::error_code error;
    std::filesystem::create_directories(options.out_dir, error);
    if (error || !std::filesystem::is_directory(options.out_dir))
        return reportError(badInput("--out " + options.out_dir + ": cannot create the directory" +
                                    (error ? ": " + error.message() : std::string())));

    const std::filesystem::path exe_dir = executableDir();
    SuiteOptions suite_options;
    suite_options.quick = options.quick;
    suite_options.scenes_dir = findDirectory(options.data_dir,
                                             {exe_dir / ".." / "docs" / "scenes", std::filesystem::current_path() / "docs" / "scenes"},
                                             "effects.json");
    const std::filesystem::path repo = suite_options.scenes_dir.empty()
                                           ? exe_dir / ".."
                                           : std::filesystem::path(suite_options.scenes_dir) / ".." / "..";
    suite_options.models_dir = findDirectory(options.models_dir, {repo / "data" / "models", std::filesystem::current_path() / "data" / "models"}, "spot.obj");
    std::vector<std::string> skipped;
    const std::vector<AccuracyScene> suite = accuracySuite(suite_options, skipped);
    for (const std::string& line : skipped) printMessage("warning: scene left out: " + line);

    Result<std::vector<int>> sample_counts = parseSampleCounts(options.samples);
    if (!sample_counts) return reportError(sample_counts.error());
    Result<std::vector<SamplePattern>> patterns = parseSamplePatterns(options.sampling);
    if (!patterns) return reportError(patterns.error());
    const int truth_supersampling = truthSupersampling(options.truth_supersampling, *sample_counts);
    if (truth_supersampling != options.truth_supersampling)
        printMessage("accuracy: truth at " + std::to_string(truth_supersampling) + " x " +
                     std::to_string(truth_supersampling) + " rays per pixel (not " +
                     std::to_string(options.truth_supersampling) +
                     "), so that no truth ray sits on a sample point of the --samples configurations");

    // Truth and the ray-casting peer first: they need no GL.
    std::vector<PreparedScene> prepared;
    for (const AccuracyScene& scene : suite) {
        Result<PreparedScene> p = prepareScene(scene, sizes->back(), truth_supersampling);
        if (!p) return reportError(p.error());
        prepared.push_back(std::move(*p));
    }
    Result<std::vector<double>> lod_errors = parseLodErrors(options.lod_errors);
    if (!lod_errors) return reportError(lod_errors.error());
    int steps_per_scene = 3 + int(sizes->size());
    for (const std::string& b : *backend_names)
        steps_per_scene += int(sizes->size() * algorithms->size() *
                               (reductionsFor(b, options.quick).size() + lod_errors->size() - 1 +
                                (sample_counts->size() - 1) * patterns->size()));
    const int steps = steps_per_scene * int(prepared.size());
    Progress progress(steps);
    std::vector<AccuracyRow> rows;
    for (const PreparedScene& p : prepared) addPeerRows(p, *sizes, options.runs, rows, progress);

    std::vector<BackendRun> runs;
    const int largest = sizes->back();
    for (const std::string& name : *backend_names) {
        SessionOptions session_options;
        session_options.context = options.context;
        session_options.backend = name;
        session_options.width = largest;
        session_options.height = largest;
        Result<std::unique_ptr<Session>> session = Session::create(session_options);
        if (!session) {
            printMessage("warning: back end " + name + " left out: " + session.error().message);
            continue;
        }
        printMessage("accuracy: " + name + " on " + (*session)->contextDescription());
        const int denominator = multisampleDenominator(*sample_counts);
        if (!positionsOnGrid(synvis::SessionAccess::device(**session).declaration(), *sample_counts, denominator))
            printMessage("warning: " + name + ": this context's multisample positions are not on the 1/" +
                         std::to_string(denominator) + " pixel grid, so a truth ray may sit on a sample point "
                         "and flatter those configurations");
        BackendRun run{name, std::move(*session)};
        for (const PreparedScene& p : prepared) {
            if (Status set = run.session->setScene(p.source->scene); !set) {
                printMessage("warning: " + name + ": scene " + p.source->name + ": " + set.error().message + "; left out");
                continue;
            }
            // Simplified once per scene, before anything is timed.
            if (lod_errors->size() > 1)
                if (Status levels = run.session->prepareLevelsOfDetail(); !levels) return reportError(levels.error());
            if (Status added = addSyntheticVisionRows(run, p, *sizes, *algorithms, *lod_errors, *sample_counts, *patterns, options,
                                                      rows, progress);
                !added)
                return reportError(added.error());
        }
        runs.push_back(std::move(run));
    }
    if (runs.empty()) return reportError(unavailable("no back end of " + options.backends + " runs here"));

    const std::vector<AccuracySummary> summaries = summarise(rows);
    printSummaryTable(resultOutput(), summaries);
    const std::string out = (std::filesystem::path(options.out_dir)).string();
    const std::string rows_csv = out + "/accuracy_rows.csv", summary_csv = out + "/accuracy_summary.csv";
    if (Status s = writeRowsCsv(rows_csv, rows); !s) return reportError(s.error());
    if (Status s = writeSummaryCsv(summary_csv, summaries); !s) return reportError(s.error());
    printMessage("accuracy: wrote " + rows_csv + " and " + summary_csv);
    printMessage("accuracy: " + writeParetoPlot(out + "/accuracy_pareto.png", summaries));

    // The bar: the default scene is the suite's first.
    BackendRun* bar_backend = &runs.front();
    for (BackendRun& r : runs)
        if (r.name == "fbo-mrt") bar_backend = &r;
    printBar(bar_backend, prepared.front(), options.runs);
    return 0;
#endif
}

}  // namespace synvis::cli
