#include "examples/synvis/cli_options.hpp"

#include <cmath>
#include <cstdlib>
#include <vector>

#include <CLI/CLI.hpp>

#include <synvis/reduction.hpp>

#include "core/query/pixel_compare.hpp"
#include "core/query/sample_grid.hpp"
#include "core/rhi/backend.hpp"
#include "core/rhi/caps.hpp"
#include "core/rhi/context.hpp"

namespace synvis::cli {

namespace {

std::vector<std::string> algorithmChoices() {
    std::vector<std::string> names;
    for (Algorithm algorithm : allAlgorithms()) names.push_back(algorithmName(algorithm));
    names.push_back("all");
    return names;
}

std::vector<std::string> backendChoices() {
    std::vector<std::string> names = {"auto"};
    for (const BackendInfo& backend : backends()) names.push_back(backend.name);
    return names;
}

std::vector<std::string> contextChoices() {
    std::vector<std::string> names = {"auto"};
    for (const ContextProviderInfo& provider : contextProviders()) names.push_back(provider.name);
    return names;
}

// A non-negative decimal integer that fits an int; false for anything else ("", "+3", "1e3").
bool parseDimension(const std::string& text, int& value) {
    if (text.empty() || text.size() > 9) return false;
    for (char c : text)
        if (c < '0' || c > '9') return false;
    value = std::atoi(text.c_str());
    return true;
}

CLI::Validator sizeValidator() {
    return CLI::Validator(
        [](std::string& text) {
            ImageSize size;
            return parseSize(text, size);
        },
        "WxH");
}

CLI::Validator reductionValidator() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            if (parseReduction(text)) return {};
            return "'" + text + "' is not a reduction; expected auto, cpu, occlusion, compute, mipmap, pingpong[:K] or copy-reduce[:K]";
        },
        "auto|cpu|occlusion|compute|mipmap|pingpong[:K]|copy-reduce[:K]");
}

// Checked with the library's own mask parser on empty caps, so the CLI accepts exactly what
// the session will.
CLI::Validator capabilityMaskValidator() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            Caps scratch;
            return applyCapabilityMask(scratch, text);
        },
        "CAP[,CAP...]");
}

void addDisableOption(CLI::App& app, std::string& disable) {
    app.add_option("--disable", disable, "Capabilities to remove first (added to SYNVIS_DISABLE)")
        ->type_name("CAPS")
        ->check(capabilityMaskValidator());
}

}  // namespace

std::string parseSize(const std::string& text, ImageSize& size) {
    const std::string expected = "expected WxH with positive integers, e.g. 512x512";
    const std::size_t x = text.find('x');
    if (x == std::string::npos) return "'" + text + "' is not a size; " + expected;
    const std::string width_text = text.substr(0, x), height_text = text.substr(x + 1);
    if ((!width_text.empty() && width_text[0] == '-') || (!height_text.empty() && height_text[0] == '-'))
        return "'" + text + "' has a negative dimension; " + expected;
    int width = 0, height = 0;
    if (!parseDimension(width_text, width) || !parseDimension(height_text, height))
        return "'" + text + "' is not a size; " + expected;
    if (width == 0 || height == 0) return "'" + text + "' has a zero dimension; " + expected;
    size = {width, height};
    return {};
}

void addContextOption(CLI::App& command, std::string& context, const std::string& help) {
    command.add_option("--context", context, help)
        ->type_name("CONTEXT")
        ->check(CLI::IsMember(contextChoices()))
        ->capture_default_str();
}

void addRunOptions(CLI::App& run, RunOptions& options) {
    run.add_option("scene", options.scene_path,
                   "Scene file (JSON, \"synvis_scene\": 1); without one, the built-in default scene")
        ->type_name("SCENE.json");
    run.add_option_function<float>(
           "--eye-x",
           [&options](const float& value) {
               options.eye_x = value;
               options.eye_x_given = true;
           },
           "Moves the default scene's eye sideways (only without a scene file)")
        ->type_name("X");
    run.add_option("--algorithm", options.algorithm, "Visibility algorithm (all: every one in turn)")
        ->type_name("ALGORITHM")
        ->check(CLI::IsMember(algorithmChoices()))
        ->capture_default_str();
    run.add_option("--backend", options.backend, "Back end (auto: the first that can run here)")
        ->type_name("BACKEND")
        ->check(CLI::IsMember(backendChoices()))
        ->capture_default_str();
    run.add_option("--context", options.context, "Context provider (auto: the first that works here)")
        ->type_name("CONTEXT")
        ->check(CLI::IsMember(contextChoices()))
        ->capture_default_str();
    run.add_option("--reduction", options.reduction,
                   "How class buffers become counts: pingpong:K (FBO back ends) or copy-reduce:K (rtt-copy) "
                   "reduce on the GPU to KxK, then the CPU adds the rest; occlusion counts with GL_SAMPLES_PASSED, "
                   "answered once per frame; compute (fbo-mrt, GL 4.3) adds every pixel into a per-target histogram "
                   "with atomics, read once per frame; mipmap (fbo-mrt) averages a zero-padded power-of-two float "
                   "texture with glGenerateMipmap, after a self-test of its exactness; cpu counts it all on the CPU "
                   "(read back through pixel buffer objects where there are any)")
        ->type_name("REDUCTION")
        ->check(reductionValidator())
        ->capture_default_str();
    run.add_option("--size", options.size, "Image size for every observer, overriding the scene's")
        ->type_name("SIZE")
        ->check(sizeValidator());
    run.add_option("--observer", options.observer, "Evaluate only this observer of the scene")
        ->type_name("NAME");
    run.add_flag("--json", options.json, "Print one JSON array of results on stdout (docs/design.md's schema)");
    run.add_option("--output", options.output_path,
                   "Write the JSON document (as --json prints it) to FILE; stdout keeps the tables unless --json")
        ->type_name("FILE");
    run.add_option("--dump-images", options.dump_images_dir, "Write a PNG of every pass into DIR (created)")
        ->type_name("DIR");
    addDisableOption(run, options.disable);
    run.add_option("--limit", options.limits,
                   "Raise or lower a scene limit for this run (SceneLimits): max_file_bytes, max_obj_file_bytes, "
                   "max_texture_file_bytes, max_texture_side, max_vertices, max_triangles, max_texture_bytes")
        ->type_name("NAME=VALUE");
    run.add_flag("--explain", options.explain,
                 "Print the pass plan of each query (to stderr) and everything it leaves out, with why");
    run.add_flag("--no-plan", options.no_plan,
                 "Unplanned run, for comparison: draw everything, keep every attachment, every target over "
                 "the whole view");
    run.add_flag("--no-batch", options.no_batch,
                 "Each observer and each target its own passes (the reference path), not one batched frame");
    run.add_option("--frames", options.frames,
                   "Evaluate each query N times: the first warms up (shader compiles, allocations), timings "
                   "are the medians of the rest, and every frame must give the same counts")
        ->type_name("N")
        ->check(CLI::Range(1, 100000))
        ->capture_default_str();
    run.add_option("--lod-error", options.lod_error_px,
                   "Draw each object at the coarsest simplified level whose measured error projects to at most PX "
                   "pixels (0: full detail and exact counts; counts near silhouettes change by up to that much)")
        ->type_name("PX")
        ->check(lodErrorValidator())
        ->capture_default_str();
    run.add_option("--lod-relative", options.lod_relative,
                   "With --lod-error: take a level only if the silhouette band it can move (its error times the "
                   "object's projected perimeter) is at most this fraction of its projected area, so small "
                   "targets keep full detail (0: the pixel bound alone)")
        ->type_name("FRACTION")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    run.add_option("--samples", options.samples,
                   "Count N samples per pixel (1, 2, 4, 8 or 16); counts are then in samples and the JSON says "
                   "samples_per_pixel and sample_pattern")
        ->type_name("N")
        ->check(samplesValidator())
        ->capture_default_str();
    run.add_option("--sampling", options.sampling,
                   "Where the samples lie: 'multisample' (multisampled attachments at the context's sample "
                   "positions: fbo-mrt where the context has N), 'grid' (supersampled on a regular 1x1, 2x1, "
                   "2x2, 4x2 or 4x4 grid, every back end), or 'auto': multisample where it can, else grid")
        ->type_name("PATTERN")
        ->check(CLI::IsMember({"auto", "multisample", "grid"}))
        ->capture_default_str();
    run.add_flag("-v,--verbose", options.verbose, "Say everything the library chose and why (by default one line says what it chose)");
}

CLI::Validator lodErrorValidator() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            char* end = nullptr;
            const double value = std::strtod(text.c_str(), &end);
            // NaN passes a plain range check: every comparison with it is false.
            if (text.empty() || *end != '\0' || !std::isfinite(value) || value < 0.0 || value > 1000.0)
                return "a bound in pixels from 0 (full detail) to 1000 is expected, not '" + text + "'";
            return {};
        },
        "PX in [0, 1000]");
}

CLI::Validator samplesValidator() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            int value = 0;
            if (parseDimension(text, value) && sampleGridFor(value)) return {};
            return "samples per pixel must be " + std::string(allowedSampleCounts()) + ", not '" + text + "'";
        },
        "N in {1, 2, 4, 8, 16}");
}

void addInfoOptions(CLI::App& info, InfoOptions& options) {
    info.add_flag("--json", options.json, "Print the report as one JSON object on stdout");
    addDisableOption(info, options.disable);
    info.add_flag("-v,--verbose", options.verbose, "Let the context providers say more");
}

}  // namespace synvis::cli
