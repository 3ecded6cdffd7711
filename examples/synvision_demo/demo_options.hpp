// The demo's command line.
#pragma once
#include <optional>
#include <string>

namespace synvis_demo {

struct DemoOptions {
    std::string scene_file;  // empty: the built-in default scene
    std::string context = "egl", backend = "auto", algorithm = "color", reduction = "auto", observer;
    float eye_x = 0.0f;              // the built-in scene's eye sidestep, as `synvis run --eye-x`
    bool eye_x_given = false;
    int width = 1024, height = 768;  // the window
    std::string screenshot;          // with frames: render, save, exit
    int frames = 0;                  // 0: run until quit
    bool print_counts = false;       // the last frame's result as `synvis run --json` prints it
    std::string keys;                // replayed one a frame, as if typed (scripted runs and tests)
    bool force_gl21 = false;
    bool verbose = false;
};

// nullopt after printing usage (help asked for: exit 0) or an error (exit 2), as `exit_code` says.
std::optional<DemoOptions> parseDemoOptions(int argc, char** argv, int& exit_code);

}  // namespace synvis_demo
