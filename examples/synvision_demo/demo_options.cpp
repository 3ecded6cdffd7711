#include "demo_options.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace synvis_demo {

namespace {

const char* const kUsage =
    "usage: synvision-demo [SCENE.json] [options]\n"
    "  --context NAME      the library's own context (default egl; auto, osmesa, glfw, ...)\n"
    "  --backend NAME      auto | fbo-mrt | rtt-copy | cpu-readback (default auto; rtt-copy on a GL 2.1 window)\n"
    "  --algorithm NAME    color | false-color | hazy (default color)\n"
    "  --reduction NAME    auto | pingpong[:K] | copy-reduce[:K] | cpu | occlusion | compute | mipmap\n"
    "  --observer NAME     start at this observer of the scene\n"
    "  --eye-x X           the built-in scene's eye at (X, 0, -100), as `synvis run --eye-x`\n"
    "  --size WxH          the window's size (default 1024x768)\n"
    "  --screenshot FILE   save the window as a PNG after --frames frames, then exit\n"
    "  --frames N          frames to render before the screenshot (default 3) or before exiting\n"
    "  --print-counts      print the last frame's result as JSON, as `synvis run --json` does\n"
    "  --keys KEYS         type KEYS, one a frame from the first (\"dd3b\": two sidesteps, hazy, next back end)\n"
    "  --gl21              ask for a GL 2.1 window instead of 3.3 core\n"
    "  -v                  the library's log on stderr\n"
    "keys: a/d sidestep, w/s forward/back, drag to look, 1/2/3 algorithm, b back end, r reduction,\n"
    "      o next observer, t next target, p screenshot, q/Esc quit\n";

bool parseSize(const char* text, int& width, int& height) {
    return std::sscanf(text, "%dx%d", &width, &height) == 2 && width > 0 && height > 0;
}

}  // namespace

std::optional<DemoOptions> parseDemoOptions(int argc, char** argv, int& exit_code) {
    DemoOptions options;
    const auto fail = [&](const std::string& why) -> std::optional<DemoOptions> {
        std::fprintf(stderr, "synvision-demo: %s\n%s", why.c_str(), kUsage);
        exit_code = 2;
        return std::nullopt;
    };
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        const auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
        if (arg == "-h" || arg == "--help") {
            std::fputs(kUsage, stdout);
            exit_code = 0;
            return std::nullopt;
        }
        if (arg == "--print-counts") {
            options.print_counts = true;
        } else if (arg == "--gl21") {
            options.force_gl21 = true;
        } else if (arg == "-v") {
            options.verbose = true;
        } else if (arg == "--context" || arg == "--backend" || arg == "--algorithm" || arg == "--reduction" ||
                   arg == "--observer" || arg == "--screenshot" || arg == "--size" || arg == "--frames" ||
                   arg == "--eye-x" || arg == "--keys") {
            const char* v = value();
            if (v == nullptr) return fail(arg + " needs a value");
            if (arg == "--context") options.context = v;
            if (arg == "--backend") options.backend = v;
            if (arg == "--algorithm") options.algorithm = v;
            if (arg == "--reduction") options.reduction = v;
            if (arg == "--observer") options.observer = v;
            if (arg == "--keys") options.keys = v;
            if (arg == "--screenshot") options.screenshot = v;
            if (arg == "--size" && !parseSize(v, options.width, options.height))
                return fail("--size: expected WxH, got '" + std::string(v) + "'");
            if (arg == "--eye-x") {
                char* end = nullptr;
                options.eye_x = std::strtof(v, &end);
                if (end == v || *end != '\0') return fail("--eye-x: expected a number, got '" + std::string(v) + "'");
                options.eye_x_given = true;
            }
            if (arg == "--frames") {
                char* end = nullptr;
                options.frames = int(std::strtol(v, &end, 10));
                if (end == v || *end != '\0' || options.frames <= 0)
                    return fail("--frames: expected a positive number, got '" + std::string(v) + "'");
            }
        } else if (!arg.empty() && arg[0] == '-') {
            return fail("unknown option " + arg);
        } else if (options.scene_file.empty()) {
            options.scene_file = arg;
        } else {
            return fail("one scene file only (got '" + options.scene_file + "' and '" + arg + "')");
        }
    }
    if (!options.screenshot.empty() && options.frames == 0) options.frames = 3;
    if (options.eye_x_given && !options.scene_file.empty()) return fail("--eye-x moves the built-in scene's eye only");
    return options;
}

}  // namespace synvis_demo
