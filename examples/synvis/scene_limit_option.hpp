// `synvis run --limit NAME=VALUE`: raises (or lowers) one of synvis::SceneLimits for this run.
#pragma once
#include <string>
#include <vector>

#include <synvis/scene_file.hpp>

namespace synvis::cli {

// The names --limit takes, as SceneLimits spells its fields ("max_triangles", ...).
std::vector<std::string> sceneLimitNames();

// Applies "NAME=VALUE" to `limits`; an empty string on success, else what is wrong with it.
std::string applySceneLimit(const std::string& assignment, SceneLimits& limits);

}  // namespace synvis::cli
