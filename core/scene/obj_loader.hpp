// Wavefront OBJ files into MeshData (tinyobjloader), triangulated.
#pragma once
#include <cstdint>
#include <string>

#include <synvis/scene.hpp>
#include <synvis/scene_file.hpp>
#include <synvis/status.hpp>

namespace synvis {

// All shapes of the file merged into one indexed triangle list; materials (.mtl) are ignored.
// Normals: the file's where every face has them, otherwise smooth area-weighted normals computed
// from the positions. uvs: the file's where any face has them (faces without get (0, 0)), else
// empty. uvs are as in the file, v = 0 at the image's bottom row (OpenGL's convention), while
// Image rows are top-down: whoever uploads a texture must account for that.
// Errors are BadInput and name the file: missing, unreadable, malformed, bad index, non-finite
// number, no triangles.
// The file must be a regular file of at most `max_file_bytes`; its material libraries are never opened.
Result<MeshData> loadObjMesh(const std::string& path, std::uint64_t max_file_bytes = SceneLimits{}.max_obj_file_bytes);

// The same from an OBJ text already in memory (the fuzz target's way in, with no file system);
// `source_name` starts every message and its stem names the mesh.
Result<MeshData> parseObjMesh(const std::string& text, const std::string& source_name);

}  // namespace synvis
