#include "examples/synvis/batch_command.hpp"

#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <synvis/detection.hpp>
#include <synvis/scene_file.hpp>
#include <synvis/session.hpp>
#include <synvis/world.hpp>

#include "examples/synvis/batch_frames.hpp"
#include "examples/synvis/batch_shard.hpp"
#include "examples/synvis/cli_options.hpp"
#include "examples/synvis/cli_output.hpp"
#include "examples/synvis/cli_report.hpp"
#include "examples/synvis/frames_stream.hpp"

namespace synvis::cli {
namespace {

// How long each observer has seen each target: the detection state a batch carries across steps.
class TimeSeen {
public:
    // Adds `dt` where the target presents pixels this step; returns the total seen so far.
    double add(const std::string& observer, const std::string& target, bool presented, double dt) {
        double& seen = seconds_[{observer, target}];
        if (presented) seen += dt;
        return seen;
    }

private:
    std::map<std::pair<std::string, std::string>, double> seconds_;
};

// One output line: the step and its time, then the result as `synvis run --json` writes it.
std::string outputLine(std::uint64_t step, double time_s, const QueryResult& result, bool timing) {
    const nlohmann::ordered_json body = nlohmann::ordered_json::parse(toJson(result));
    nlohmann::ordered_json line;
    line["step"] = step;
    line["time_s"] = time_s;
    for (auto it = body.begin(); it != body.end(); ++it)
        if (timing || it.key() != "timing_ms") line[it.key()] = it.value();
    return line.dump();
}

Status applyLine(World& world, const FrameLine& line, const std::map<std::string, ObserverId>& observer_ids) {
    for (const EntityUpdate& update : line.entities) {
        const EntityId id = *world.findEntity(update.name);  // the parser checked the name
        if (update.model) SYNVIS_TRY(world.setTransform(id, *update.model));
        if (update.visible) SYNVIS_TRY(world.setVisible(id, *update.visible));
        if (update.target) SYNVIS_TRY(world.setTarget(id, *update.target));
    }
    for (const ObserverUpdate& update : line.observers)
        SYNVIS_TRY(world.setObserver(observer_ids.at(update.name), update.observer));
    return {};
}

}  // namespace

CLI::App* addBatchCommand(CLI::App& parent, BatchOptions*& options) {
    static BatchOptions storage;
    options = &storage;
    CLI::App* c = parent.add_subcommand(
        "batch", "Time-stepped run: each line of FRAMES.jsonl moves entities and observers for one step; one JSON "
                 "line out per (step, observer), with detection levels carried across steps");
    c->add_option("scene", storage.scene_path, "Scene file (JSON, \"synvis_scene\": 1)")->type_name("SCENE.json")->required();
    c->add_option("--frames", storage.frames_path, "One JSON object per line: what changes at each step")
        ->type_name("FRAMES.jsonl")
        ->required();
    c->add_option("--shard", storage.shard,
                  "i/N: take every N-th observer from the i-th (from 0); auto: i and N from SLURM_ARRAY_TASK_ID and "
                  "SLURM_ARRAY_TASK_COUNT, or JOB_COMPLETION_INDEX and --shard-count")
        ->type_name("i/N|auto");
    c->add_option("--shard-count", storage.shard_count, "The number of shards, where the scheduler gives only the index")
        ->type_name("N");
    c->add_option("--seed", storage.seed, "Seed of the detection levels' draws (default: the scene's detection.seed, else 0)")
        ->type_name("S");
    c->add_option("--output", storage.output_path, "Write the JSON lines here instead of stdout")->type_name("FILE");
    c->add_option("--algorithm", storage.algorithm,
                  "Visibility algorithm; color always draws the shaded scene that contrast is measured in")
        ->type_name("ALGORITHM")
        ->check(CLI::IsMember({"color", "false-color", "hazy"}))
        ->capture_default_str();
    c->add_option("--backend", storage.backend, "Back end (auto: the first that can run here)")
        ->type_name("BACKEND")
        ->capture_default_str();
    addContextOption(*c, storage.context, "Context provider (auto: the first that works here)");
    c->add_option("--dt", storage.dt, "Seconds a step lasts where its line gives no \"dt\"")
        ->type_name("SECONDS")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    c->add_flag("--no-timing", storage.no_timing, "Leave timing_ms out (shard outputs then merge to the unsharded one exactly)");
    c->add_flag("-v,--verbose", storage.verbose, "Say why each choice was made");
    return c;
}

int batchCommand(const BatchOptions& options) {
    // Everything the user typed is checked before a context is made.
    std::string problem;
    const std::optional<Shard> shard = parseShard(options.shard, options.shard_count, processEnvironment(), problem);
    if (!shard) return reportError(badInput(problem));
    Result<Scene> loaded = loadSceneFile(options.scene_path);
    if (!loaded) return reportError(loaded.error());
    Scene scene = std::move(*loaded);
    if (options.seed) scene.detection.seed = *options.seed;
    const DetectionModel model = scene.detection;
    FramesStream frames(options.frames_path);
    if (!frames.isOpen())
        return reportError(badInput("--frames " + options.frames_path + ": cannot be read (give a file, or - for standard input)"));
    std::ofstream output_file;
    if (!options.output_path.empty()) {
        output_file.open(options.output_path, std::ios::binary | std::ios::trunc);
        if (!output_file) return reportError(badInput("--output " + options.output_path + ": cannot be written"));
    }
    std::ostream& out = options.output_path.empty() ? resultOutput() : output_file;

    SessionOptions session_options;
    session_options.context = options.context;
    session_options.backend = options.backend;
    session_options.log = logToStderr(options.verbose);
    Result<std::unique_ptr<Session>> session = Session::create(session_options);
    if (!session) return reportError(session.error());
    Result<std::unique_ptr<World>> made = World::create(**session, scene);
    if (!made) return reportError(made.error());
    World& world = **made;

    // Observers by name and this shard's share of them, in the scene's order.
    std::map<std::string, ObserverId> observer_ids;
    std::map<std::string, Observer> observers;
    std::vector<ObserverId> mine;
    const std::vector<ObserverId> all = world.observerIds();
    for (std::size_t k = 0; k < all.size(); ++k) {
        observer_ids[scene.observers[k].name] = all[k];
        observers[scene.observers[k].name] = scene.observers[k];
        if (shard->takes(k)) mine.push_back(all[k]);
    }
    const auto has_entity = [&world](const std::string& name) { return world.findEntity(name).has_value(); };
    const auto observer_named = [&observers](const std::string& name) -> const Observer* {
        const auto it = observers.find(name);
        return it == observers.end() ? nullptr : &it->second;
    };
    const Algorithm algorithm = *parseAlgorithm(options.algorithm);

    TimeSeen seen;
    std::uint64_t ordinal = 0;
    double time_s = 0.0;
    std::string text;
    for (std::size_t line_number = 1;; ++line_number) {
        const std::string source = frames.name() + ":" + std::to_string(line_number);
        const FramesStream::Next next = frames.next(text);
        if (next == FramesStream::Next::end) break;
        if (next == FramesStream::Next::read_failed) return reportError(internalError("--frames " + source + ": reading failed"));
        if (next == FramesStream::Next::too_long)  // the steps before it are already on disk
            return reportError(badInput(source + ": a frames line is longer than " +
                                        std::to_string(frames.maxLineBytes() >> 20) + " MiB (" +
                                        std::to_string(frames.maxLineBytes()) +
                                        " bytes), the bound on one line, or the input has no newline within it"));
        if (text.find_first_not_of(" \t\r") == std::string::npos) continue;  // blank lines carry no step
        Result<FrameLine> line = parseFrameLine(text, source, has_entity, observer_named);
        if (!line) return reportError(line.error());  // what was written is already flushed
        if (Status applied = applyLine(world, *line, observer_ids); !applied) {
            Error error = applied.error();
            error.message = source + ": " + error.message;
            return reportError(error);
        }
        for (const ObserverUpdate& update : line->observers) observers[update.name] = update.observer;
        const std::uint64_t step = line->step ? *line->step : ordinal;
        const double dt = line->dt ? *line->dt : options.dt;
        Result<FrameResult> frame = world.evaluate(mine, algorithm);
        if (!frame) {
            Error error = frame.error();
            error.message = source + ": " + error.message;
            return reportError(error);
        }
        for (QueryResult& result : frame->observers) {
            const Observer& observer = observers.at(result.observer);
            for (TargetResult& target : result.targets) {
                const double t = seen.add(result.observer, target.name, target.visible + target.hazy > 0, dt);
                target.detection = assessDetection(target, observer, model, t, result.samples_per_pixel);
            }
            out << outputLine(step, time_s, result, !options.no_timing) << "\n";
        }
        out.flush();  // a step is whole on disk before the next begins
        if (!out) return reportError(internalError("writing the results failed"));
        time_s += dt;
        ++ordinal;
    }
    return 0;
}

}  // namespace synvis::cli
