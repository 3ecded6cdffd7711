// The scenes `synvis bench accuracy` measures: partly hidden, far and small, behind a translucent
// pane and a cut-out net, the default scene, and real meshes. Built in code, except the effects scene
// (docs/scenes/effects.json) and the meshes (data/models), which are read where found.
#pragma once
#include <string>
#include <vector>

#include <synvis/scene.hpp>
#include <synvis/status.hpp>

namespace synvis::cli {

struct AccuracyScene {
    std::string name;  // short, for tables: "default", "far", "effects", "models"
    Scene scene;       // one observer; its aspect ratio is kept when the bench resizes it
};

struct SuiteOptions {
    bool quick = false;       // the default scene only
    std::string scenes_dir;   // holds effects.json; empty: none
    std::string models_dir;   // holds stanford-bunny.obj, spot.obj, spot_texture.png; empty: none
};

// Scenes whose files are missing are left out, each with a line in `skipped`.
std::vector<AccuracyScene> accuracySuite(const SuiteOptions& options, std::vector<std::string>& skipped);

}  // namespace synvis::cli
