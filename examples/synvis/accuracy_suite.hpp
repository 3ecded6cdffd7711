// The scenes `synvis bench accuracy` measures: partly hidden, far and small, behind a translucent
// pane and a cut-out net, the default scene, and real meshes. Built in code, except the effects scene
// (docs/scenes/effects.json) and the meshes (data/models), which are read where found.
#pragma once
#include <string>
#include <vector>

#include <glm/glm.hpp>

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

// The suite's building blocks, shared with the tests that check real meshes against ray-cast truth.
int addMaterial(Scene& scene, const char* name, glm::vec3 color, int texture = -1);  // its index
void addObject(Scene& scene, std::string name, MeshData mesh, int material, bool target, const glm::mat4& model);
void addLights(Scene& scene);  // sky-blue background, an ambient light and a sun
// Moves a mesh's bounding-box centre to `position`, its largest extent scaled to `size`, turned about Y.
glm::mat4 placeMesh(const MeshData& mesh, glm::vec3 position, float size, float yaw_deg);

// Scenes whose files are missing are left out, each with a line in `skipped`.
std::vector<AccuracyScene> accuracySuite(const SuiteOptions& options, std::vector<std::string>& skipped);

}  // namespace synvis::cli
