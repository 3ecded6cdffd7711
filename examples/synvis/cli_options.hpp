// The options of `synvis run` and `synvis info`, and how they are declared to CLI11.
#pragma once
#include <string>
#include <vector>

namespace CLI {
class App;
class Validator;
}

namespace synvis::cli {

struct ImageSize {
    int width = 0, height = 0;
};

struct RunOptions {
    std::string scene_path;  // empty: the built-in default scene
    float eye_x = 0.0f;
    bool eye_x_given = false;
    std::string algorithm = "all";
    std::string backend = "auto";
    std::string context = "auto";
    std::string reduction = "auto";
    std::string size;  // "WxH", already validated; empty: each observer's own size
    std::string observer;
    bool json = false;
    std::string output_path;  // non-empty: the --json document is also written to this file
    std::string dump_images_dir;
    bool explain = false;  // print the pass plan and what it leaves out
    bool no_plan = false;  // the unplanned run: everything drawn, every target over the whole view
    bool no_batch = false;  // each observer and target its own passes (the reference path), not one batched frame
    int frames = 1;  // > 1: the first frame warms up, timings are medians of the rest
    double lod_error_px = 0.0;  // > 0: levels of detail within this many pixels of error (0: full detail)
    double lod_relative = 0.02;  // with it: a level's silhouette band at most this fraction of the area
    int samples = 1;  // samples per pixel: 1, 2, 4, 8 or 16
    std::string sampling = "auto";  // where they lie: auto, multisample or grid (<synvis/sampling.hpp>)
    std::string disable;
    std::vector<std::string> limits;  // --limit NAME=VALUE, SceneLimits fields
    bool verbose = false;
};

struct InfoOptions {
    bool json = false;
    std::string disable;
    bool verbose = false;
};

void addRunOptions(CLI::App& run, RunOptions& options);
// --context, one of "auto" and the context providers, as every command spells it.
void addContextOption(CLI::App& command, std::string& context, const std::string& help = "Context provider");
void addInfoOptions(CLI::App& info, InfoOptions& options);
// A level-of-detail bound in pixels: finite, 0 to 1000 (NaN passes CLI11's plain range check).
CLI::Validator lodErrorValidator();
// Samples per pixel: 1, 2, 4, 8 or 16 (the library's grids), anything else named as refused.
CLI::Validator samplesValidator();

// Parses "WxH" with both positive; an empty string on success, else what is wrong with it.
std::string parseSize(const std::string& text, ImageSize& size);

}  // namespace synvis::cli
