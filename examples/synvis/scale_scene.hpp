// The generated scene behind `synvis bench scale` and the batched-frame tests: observers on a ring
// around an arena of targets and walls, everything placed by a seeded generator so a configuration
// is the same scene on every run.
#pragma once
#include <string>
#include <vector>

#include <synvis/scene.hpp>
#include <synvis/status.hpp>

namespace synvis::cli {

struct ScaleSceneOptions {
    int observers = 16, targets = 16, walls = 40;
    int width = 256, height = 256;  // every observer's view
    // Empty: box targets (12 triangles). Otherwise OBJ files, used in turn, each scaled to a
    // figure's height (1.8 m) standing on the ground.
    std::vector<std::string> target_models;
    float arena_radius = 30.0f;  // targets and walls inside it; observers on a ring 1.25 times wider
    float range = 0.0f;          // every observer's sight range (0: unlimited)
    unsigned seed = 1;
};

Result<Scene> makeScaleScene(const ScaleSceneOptions& options);

// The meshes of data/models that a scale scene can stand up as figures, where `dir` has them.
std::vector<std::string> scaleSceneModels(const std::string& dir);

}  // namespace synvis::cli
