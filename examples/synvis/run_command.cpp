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

// Runs one query `frames` times; images are dumped from the last frame only.
Result<QueryResult> evaluateFrames(Session& session, const Observer& observer, Algorithm algorithm,
                                   const QueryOptions& query, int frames) {
    QueryOptions quiet = query;
    quiet.dump_images_dir.clear();
    std::vector<QueryResult> runs;
    // Long runs say how far they are, every few seconds, on stderr.
    auto last_progress = std::chrono::steady_clock::now();
    for (int frame = 0; frame < frames; ++frame) {
        if (std::chrono::steady_clock::now() - last_progress > std::chrono::seconds(3)) {
            printMessage("observer " + observer.name + ", " + algorithmName(algorithm) + ": frame " +
                         std::to_string(frame + 1) + " of " + std::to_string(frames));
            last_progress = std::chrono::steady_clock::now();
        }
        Result<QueryResult> result = session.evaluate(observer, algorithm, frame + 1 == frames ? query : quiet);
        if (!result) return result.error();
        if (!runs.empty() && !sameCounts(runs.front(), *result))
            return internalError("frame " + std::to_string(frame) + " gave other counts than frame 0");
        runs.push_back(std::move(*result));
    }
    QueryResult last = runs.back();
    if (frames > 1) {
        const auto pick = [&](double TimingMs::*field) {
            std::vector<double> v;
            for (std::size_t i = 1; i < runs.size(); ++i) v.push_back(runs[i].timing_ms.*field);
            return median(v);
        };
        last.timing_ms = {pick(&TimingMs::render), pick(&TimingMs::compare), pick(&TimingMs::reduce),
                          pick(&TimingMs::total), pick(&TimingMs::gpu)};
    }
    return last;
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

    QueryOptions query;
    query.reduction = *parseReduction(options.reduction);  // validated by the option
    query.dump_images_dir = options.dump_images_dir;
    query.plan = !options.no_plan;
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

    std::vector<QueryResult> results;
    bool first_table = true;
    for (const Observer& observer : *observers) {
        for (Algorithm algorithm : algorithms) {
            if (options.explain) std::cerr << session.explain(observer, algorithm, query) << "\n";
            Result<QueryResult> result = evaluateFrames(session, observer, algorithm, query, options.frames);
            if (!result) {
                Error error = result.error();
                error.message =
                    "observer " + observer.name + ", " + algorithmName(algorithm) + ": " + error.message;
                return reportError(error);
            }
            // Warnings reached stderr through the session's log.
            const bool keep = options.json || !options.output_path.empty();
            if (!options.json) {
                // Tables are printed as they come, so a long run shows progress.
                if (!first_table) resultOutput() << "\n";
                first_table = false;
                printTable(resultOutput(), *result);
                resultOutput().flush();
            }
            if (keep) results.push_back(std::move(*result));
        }
    }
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
