// Heightfield terrain for the scene file: "meshes": {"dem": {"heightfield": {"png": "dem.png",
// "size": [sx, sz], "height": [lo, hi]}}} from an 8- or 16-bit greyscale PNG of W x H samples.
//   Sample (i = column, j = row) stands at x = -sx/2 + i*sx/(W-1), z = -sz/2 + j*sz/(H-1),
//   y = lo + (hi - lo) * v / vmax (vmax 255 or 65535). Row 0 is the PNG's first (top) row, at
//   z = -sz/2; column 0 its left column, at x = -sx/2.
// Each cell splits into two triangles along its (i+1, j)-(i, j+1) diagonal, both facing +y
// (counter-clockwise seen from above). Normals from the grid by central differences (one-sided at
// the edges); uvs u = i/(W-1), v = 1 - j/(H-1), so an image of the same extent drapes upright.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <synvis/scene.hpp>
#include <synvis/scene_file.hpp>
#include <synvis/status.hpp>

namespace synvis {

struct HeightfieldShape {
    double size_x = 1.0, size_z = 1.0;  // > 0 and finite
    double low = 0.0, high = 1.0;       // finite, low <= high
};

// The grid of samples (row-major, row 0 first) as a mesh; `max_value` is 255 or 65535.
MeshData makeHeightfield(const std::vector<std::uint16_t>& samples, int width, int height, double max_value,
                         const HeightfieldShape& shape);

// Reads `path` (bounded by limits.max_texture_file_bytes), checks it is an 8- or 16-bit greyscale
// PNG of at least 2 x 2 and at most limits.max_texture_side samples a side, then calls `spend` with
// the mesh's vertices and triangles before anything is decoded; builds the mesh if spend agrees.
// Errors are BadInput naming the path.
Result<MeshData> loadHeightfield(const std::string& path, const HeightfieldShape& shape, const SceneLimits& limits,
                                 const std::function<Status(std::uint64_t vertices, std::uint64_t triangles)>& spend);

}  // namespace synvis
