// The scene file of DESIGN.md ("synvis_scene": 1) into a Scene, with errors a user can act on.
#pragma once
#include <string>

#include <glm/glm.hpp>

#include <synvis/scene.hpp>
#include <synvis/status.hpp>

namespace synvis {

// Reads and parses `path`; relative mesh and texture paths are taken relative to the file's folder.
// Every error is BadInput, and its message names the file, the JSON path and what was expected:
//   scene.json: objects[3].transform.scale: expected a positive finite number or [sx, sy, sz], got "big"
Result<Scene> loadSceneFile(const std::string& path);

// The same from text already in memory: `base_dir` resolves relative paths ("" = the working
// directory), `source_name` starts every error message and becomes Scene::source.
Result<Scene> parseSceneJson(const std::string& json_text, const std::string& base_dir,
                             const std::string& source_name);

// The scene file's transform: translate * rotate * scale, the rotation applied about X first, then
// Y, then Z (R = Rz * Ry * Rx). Computed in double and rounded once; multiples of 90 degrees use
// exact sines and cosines, so axis-aligned planes stay exactly axis-aligned.
glm::mat4 modelMatrix(glm::vec3 translate, glm::vec3 rotate_deg, glm::vec3 scale);

}  // namespace synvis
