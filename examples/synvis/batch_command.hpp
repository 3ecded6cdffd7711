// `synvis batch SCENE --frames FRAMES.jsonl`: a time-stepped run. Each line of the frames file
// moves entities and observers for one step (batch_frames.hpp); each (step, observer) gives one
// JSON line out, with the detection state (how long each observer has seen each target) carried
// from step to step. --shard takes every N-th observer, so that N processes split one batch.
#pragma once
#include <cstddef>
#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace synvis::cli {

struct BatchOptions {
    std::string scene_path;
    std::string frames_path;
    std::string shard;  // "i/N", "auto" or empty
    std::optional<std::size_t> shard_count;  // --shard-count, for JOB_COMPLETION_INDEX
    std::optional<unsigned long long> seed;  // overrides the scene's detection.seed
    std::string output_path;  // empty: stdout
    std::string algorithm = "color";
    std::string backend = "auto";
    std::string context = "auto";
    double dt = 1.0;
    bool no_timing = false;  // leave timing_ms out, so shard outputs merge to the unsharded one byte for byte
    bool verbose = false;
};

CLI::App* addBatchCommand(CLI::App& parent, BatchOptions*& options);
int batchCommand(const BatchOptions& options);  // returns the process exit code

}  // namespace synvis::cli
