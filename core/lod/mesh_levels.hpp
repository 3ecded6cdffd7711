// Levels of detail of a mesh: coarser index lists over the mesh's own vertices (meshoptimizer's
// edge collapses keep original vertices), each with the geometric error it costs, measured.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <synvis/scene.hpp>

namespace synvis {

struct MeshLevel {
    std::vector<std::uint32_t> indices;  // three per triangle, into the mesh's positions
    // How far the level's surface strays from the full mesh's, either way, in the mesh's own
    // units: an upper bound (the largest distance found at sample points, plus how far a point can
    // lie from its nearest sample).
    double error = 0.0;

    std::size_t triangleCount() const { return indices.size() / 3; }
};

// Level 0 is the mesh itself (error 0); coarser[k - 1] is level k, each about half the triangles
// of the one before, its error never smaller.
struct MeshLevels {
    std::vector<MeshLevel> coarser;
    double build_ms = 0.0;  // what simplifying and measuring took

    int count() const { return 1 + int(coarser.size()); }
};

// Meshes with fewer triangles get no coarser levels: there is nothing worth saving.
constexpr std::size_t kMinTrianglesToSimplify = 256;
// The coarsest level kept: below it a silhouette is no longer the object's.
constexpr std::size_t kMinLevelTriangles = 32;

// Simplifies with borders locked (a hole's rim or a sheet's edge stays where it is) and measures
// each level's error against the full mesh.
MeshLevels buildMeshLevels(const MeshData& mesh);

// The triangles of `level` (0: the mesh's own).
const std::vector<std::uint32_t>& levelIndices(const MeshData& mesh, const MeshLevels& levels, int level);
double levelError(const MeshLevels& levels, int level);

// "level 2 of 9 (4,312 of 69,451 triangles)".
std::string describeLevel(const MeshData& mesh, const MeshLevels& levels, int level);

}  // namespace synvis
