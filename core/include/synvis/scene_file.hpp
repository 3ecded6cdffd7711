// The scene file of docs/design.md ("synvis_scene": 1) into a Scene, with errors a user can act on.
#pragma once
#include <cstdint>
#include <string>

#include <glm/glm.hpp>

#include <synvis/scene.hpp>
#include <synvis/status.hpp>

namespace synvis {

// What a scene may ask for before it is refused. Each bound is checked before the work or the
// allocation it bounds, and the error names it (SceneLimits::field) so a host can raise it.
// Meshes and textures that no object uses are checked for form but never built or decoded.
struct SceneLimits {
    std::uint64_t max_file_bytes = 64ull << 20;           // the scene file itself
    std::uint64_t max_obj_file_bytes = 1ull << 30;        // each OBJ file
    std::uint64_t max_texture_file_bytes = 256ull << 20;  // each texture file
    int max_texture_side = 8192;                          // a texture's width and height, in texels
    std::uint64_t max_vertices = 16ull << 20;             // over every mesh the objects use
    std::uint64_t max_triangles = 16ull << 20;            // likewise
    std::uint64_t max_texture_bytes = 512ull << 20;       // every used texture decoded to RGBA8
};

// Reads and parses `path`; relative mesh and texture paths are taken relative to the file's folder.
// Every error is BadInput, and its message names the file, the JSON path and what was expected:
//   scene.json: objects[3].transform.scale: expected a positive finite number or [sx, sy, sz], got "big"
Result<Scene> loadSceneFile(const std::string& path, const SceneLimits& limits = {});

// The same from text already in memory: `base_dir` resolves relative paths ("" = the working
// directory), `source_name` starts every error message and becomes Scene::source.
Result<Scene> parseSceneJson(const std::string& json_text, const std::string& base_dir,
                             const std::string& source_name, const SceneLimits& limits = {});

// The scene file's transform: translate * rotate * scale, the rotation applied about X first, then
// Y, then Z (R = Rz * Ry * Rx). In double, as world coordinates stay (Object::model); multiples of 90 degrees use
// exact sines and cosines, so axis-aligned planes stay exactly axis-aligned.
glm::dmat4 modelMatrix(const glm::dvec3& translate, const glm::dvec3& rotate_deg, const glm::dvec3& scale);

}  // namespace synvis
