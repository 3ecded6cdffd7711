#include "examples/synvis/run_command.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include <synvis/default_scene.hpp>
#include <synvis/reduction.hpp>
#include <synvis/results.hpp>
#include <synvis/scene.hpp>
#include <synvis/scene_file.hpp>
#include <synvis/session.hpp>

#include "core/query/pixel_compare.hpp"
#include "examples/synvis/cli_report.hpp"
#include "examples/synvis/cli_table.hpp"
#include "examples/synvis/scene_limit_option.hpp"
#include "examples/synvis/cli_output.hpp"

namespace synvis::cli {

namespace {

Result<Scene> loadScene(const RunOptions& options) {
    if (options.scene_path.empty()) return defaultScene(options.eye_x);
    if (options.eye_x_given)
        return badInput("--eye-x moves the built-in default scene's eye; with a scene file (" +
                        options.scene_path + ") move the observer in the file instead");
    SceneLimits limits;
    for (const std::string& assignment : options.limits)
        if (const std::string problem = applySceneLimit(assignment, limits); !problem.empty())
            return badInput("--limit " + problem);
    Result<Scene> scene = loadSceneFile(options.scene_path, limits);
    if (!scene && scene.error().message.find("(SceneLimits::") != std::string::npos) {
        Error error = scene.error();
        error.message += "\n--limit NAME=VALUE raises a scene limit for this run";
        return error;
    }
    return scene;
}

std::string observerNames(const Scene& scene) {
    std::string names;
    for (const Observer& observer : scene.observers) names += (names.empty() ? "" : ", ") + observer.name;
    return names;
}

// The observers to evaluate, with --size applied.
Result<std::vector<Observer>> selectObservers(const Scene& scene, const RunOptions& options) {
    if (scene.observers.empty()) return badInput(scene.source + ": the scene has no observers");
    std::vector<Observer> selected;
    if (options.observer.empty()) {
        selected = scene.observers;
    } else {
        const Observer* observer = scene.findObserver(options.observer);
        if (!observer)
            return badInput("--observer " + options.observer + ": " + scene.source +
                            " has no observer of that name; it has: " + observerNames(scene));
        selected.push_back(*observer);
    }
    if (!options.size.empty()) {
        ImageSize size;
        const std::string problem = parseSize(options.size, size);
        if (!problem.empty()) return badInput("--size: " + problem);
        for (Observer& observer : selected) {
            observer.width = size.width;
            observer.height = size.height;
        }
    }
    return selected;
}

std::vector<Algorithm> selectAlgorithms(const std::string& name) {
    if (name == "all") return allAlgorithms();
    return {*parseAlgorithm(name)};  // the option's validator admits only known names
}

// Sizes are checked against the context's limits here, where the option or file entry that set
// them can still be named.
Status checkSizesFit(const std::vector<Observer>& observers, const Scene& scene, const RunOptions& options,
                     const Session& session) {
    const int max_width = session.maxViewWidth(), max_height = session.maxViewHeight();
    if (max_width <= 0 || max_height <= 0) return {};  // limits unknown: the back end will check
    const std::string limit = "at most " + std::to_string(max_width) + "x" + std::to_string(max_height) +
                              " on " + session.glVersion();
    for (const Observer& observer : observers) {
        if (observer.width <= max_width && observer.height <= max_height) continue;
        const std::string size = std::to_string(observer.width) + "x" + std::to_string(observer.height);
        if (!options.size.empty())
            return badInput("--size " + options.size + ": larger than supported (" + limit + ")");
        std::size_t index = 0;
        while (index < scene.observers.size() && scene.observers[index].name != observer.name) ++index;
        return badInput(scene.source + ": observers[" + std::to_string(index) + "] (" + observer.name +
                        "): size " + size + " is larger than supported (" + limit + ")");
    }
    return {};
}

Status prepareDumpDirectory(const std::string& directory) {
    if (directory.empty()) return {};
    std::error_code error;
    std::filesystem::create_directories(directory, error);
    if (error)
        return badInput("--dump-images " + directory + ": cannot create the directory: " + error.message());
    if (!std::filesystem::is_directory(directory))
        return badInput("--dump-images " + directory + ": exists and is not a directory");
    return {};
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

bool sameCounts(const QueryResult& a, const QueryResult& b) {
    if (a.targets.size() != b.targets.size()) return false;
    for (std::size_t i = 0; i < a.targets.size(); ++i)
        if (a.targets[i].total != b.targets[i].total || a.targets[i].visible != b.targets[i].visible ||
            a.targets[i].hazy != b.targets[i].hazy)
            return false;
    return true;
}

// The medians of frames 1.. (frame 0 warms up) of each timing field.
TimingMs medianTiming(const std::vector<TimingMs>& runs) {
    if (runs.size() < 2) return runs.back();
    const auto pick = [&](double TimingMs::*field) {
        std::vector<double> v;
        for (std::size_t i = 1; i < runs.size(); ++i) v.push_back(runs[i].*field);
        return median(v);
    };
    return {pick(&TimingMs::render), pick(&TimingMs::compare), pick(&TimingMs::reduce), pick(&TimingMs::total),
            pick(&TimingMs::gpu)};
}

// Runs the frame `frames` times; images are dumped from the last frame only. Every frame must give
// the first one's counts; timings are medians.
Result<FrameResult> evaluateFrames(Session& session, const std::vector<Observer>& observers, Algorithm algorithm,
                                   const FrameOptions& options, int frames) {
    FrameOptions quiet = options;
    quiet.dump_images_dir.clear();
    std::vector<FrameResult> runs;
    // Long runs say how far they are, every few seconds, on stderr.
    auto last_progress = std::chrono::steady_clock::now();
    for (int frame = 0; frame < frames; ++frame) {
        if (std::chrono::steady_clock::now() - last_progress > std::chrono::seconds(3)) {
            printMessage(std::string(algorithmName(algorithm)) + ": frame " + std::to_string(frame + 1) + " of " +
                         std::to_string(frames));
            last_progress = std::chrono::steady_clock::now();
        }
        Result<FrameResult> result = session.evaluateFrame(observers, algorithm, frame + 1 == frames ? options : quiet);
        if (!result) return result.error();
        if (!runs.empty())
            for (std::size_t o = 0; o < result->observers.size(); ++o)
                if (!sameCounts(runs.front().observers[o], result->observers[o]))
                    return internalError("observer " + result->observers[o].observer + ": frame " +
                                         std::to_string(frame) + " gave other counts than frame 0");
        runs.push_back(std::move(*result));
    }
    FrameResult last = runs.back();
    // The first frame compiles shaders (the driver's JIT included) and allocates: it is a warm-up,
    // and its time counts only when it is the only frame (the table then says so).
    const std::size_t first_timed = runs.size() > 1 ? 1 : 0;
    std::vector<TimingMs> frame_times;
    for (std::size_t r = first_timed; r < runs.size(); ++r) frame_times.push_back(runs[r].timing_ms);
    last.timing_ms = medianTiming(frame_times);
    for (std::size_t o = 0; o < last.observers.size(); ++o) {
        std::vector<TimingMs> times;
        for (std::size_t r = first_timed; r < runs.size(); ++r) times.push_back(runs[r].observers[o].timing_ms);
        last.observers[o].timing_ms = medianTiming(times);
    }
    return last;
}

// A reduction named on the command line is a reduction experiment: the one-at-a-time path is the
// one that reduces (a batched frame counts from one read-back per page).
FrameOptions frameOptionsFor(const RunOptions& options) {
    FrameOptions frame;
    frame.reduction = *parseReduction(options.reduction);  // validated by the option
    frame.batch = !options.no_batch && frame.reduction.kind == Reduction::Kind::Auto;
    frame.plan = !options.no_plan;
    frame.dump_images_dir = options.dump_images_dir;
    frame.lod_error_px = options.lod_error_px;
    frame.lod_relative = options.lod_relative;
    frame.samples = options.samples;
    frame.sample_pattern = *parseSamplePattern(options.sampling);  // validated by the option
    return frame;
}

}  // namespace

int runCommand(const RunOptions& options) {
    // Everything the user typed is checked before a context is made: a bad scene is exit 2
    // even on a machine without GL.
    Result<Scene> loaded = loadScene(options);
    if (!loaded) return reportError(loaded.error());
    // Shared with the session, which keeps it for its queries.
    const auto shared_scene = std::make_shared<const Scene>(std::move(*loaded));
    const Scene& scene = *shared_scene;

    Result<std::vector<Observer>> observers = selectObservers(scene, options);
    if (!observers) return reportError(observers.error());
    const std::vector<Algorithm> algorithms = selectAlgorithms(options.algorithm);

    const FrameOptions frame_options = frameOptionsFor(options);
    if (Status prepared = prepareDumpDirectory(options.dump_images_dir); !prepared)
        return reportError(prepared.error());

    SessionOptions session_options;
    session_options.context = options.context;
    session_options.backend = options.backend;
    session_options.disable = options.disable;
    session_options.log = logToStderr(options.verbose);
    // The output file is opened before any work, so a path that cannot be written costs nothing.
    std::ofstream output_file;
    if (!options.output_path.empty()) {
        output_file.open(options.output_path, std::ios::binary | std::ios::trunc);
        if (!output_file) return reportError(badInput("--output " + options.output_path + ": cannot be written"));
    }
    Result<std::unique_ptr<Session>> created = Session::create(session_options);
    if (!created) return reportError(created.error());
    Session& session = **created;

    if (Status fits = checkSizesFit(*observers, scene, options, session); !fits)
        return reportError(fits.error());
    if (Status uploaded = session.setScene(shared_scene); !uploaded) return reportError(uploaded.error());
    // Simplified before the first frame, so no frame's time includes it (-v says how long it took).
    if (options.lod_error_px > 0.0)
        if (Status levels = session.prepareLevelsOfDetail(); !levels) return reportError(levels.error());

    // One frame per algorithm, every selected observer in it; printed observer by observer.
    std::vector<std::vector<QueryResult>> by_algorithm;
    for (Algorithm algorithm : algorithms) {
        if (options.explain) {
            if (frame_options.reduction.kind != Reduction::Kind::Auto && !options.no_batch)
                std::cerr << "one at a time: --reduction " << options.reduction
                          << " asks for a reduction strategy, which only the one-at-a-time path runs (a batched "
                             "frame counts from one read-back per page)\n";
            std::cerr << session.explainFrame(*observers, algorithm, frame_options) << "\n";
        }
        Result<FrameResult> frame = evaluateFrames(session, *observers, algorithm, frame_options, options.frames);
        if (!frame) {
            Error error = frame.error();
            error.message = std::string(algorithmName(algorithm)) + ": " + error.message;
            return reportError(error);
        }
        by_algorithm.push_back(std::move(frame->observers));
    }
    // Warnings reached stderr through the session's log.
    std::vector<QueryResult> results;
    for (std::size_t o = 0; o < observers->size(); ++o) {
        for (std::size_t a = 0; a < algorithms.size(); ++a) {
            const QueryResult& result = by_algorithm[a][o];
            if (!options.json) {
                if (o + a > 0) resultOutput() << "\n";
                printTable(resultOutput(), result, options.frames == 1 ? TimedFrame::first : TimedFrame::warm);
            }
            results.push_back(result);
        }
    }
    resultOutput().flush();
    const std::string document = toJsonArray(results);
    if (options.json) resultOutput() << document << "\n";
    if (output_file.is_open()) {
        output_file << document << "\n";
        output_file.close();
        if (!output_file) return reportError(internalError("--output " + options.output_path + ": writing failed"));
    }
    return 0;
}

}  // namespace synvis::cli
