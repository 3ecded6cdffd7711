#include "core/lod/mesh_levels.hpp"

#include <algorithm>
#include <cmath>

#include <meshoptimizer.h>

#include "core/lod/surface_distance.hpp"
#include "core/util/clock.hpp"

namespace synvis {
namespace {

// A point of a triangle is never farther from the nearest of the triangle's sample points than
// this fraction of its longest sub-edge: 1/sqrt(3), the circumradius bound of a triangle whose
// largest angle is at least 60 degrees (an obtuse one's farthest point, on its long edge, is nearer).
constexpr double kFarthestFromSamples = 0.57735026918962576;

double longestEdge(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    return std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
}

// The largest distance from `from`'s triangles to the surface `to`, as an upper bound: each
// triangle is sampled on a k x k subdivision (k chosen so sub-edges are at most `spacing`, up to
// `max_split`) and the farthest sample is padded by how far a point can lie from its nearest sample.
// Distance is 1-Lipschitz, so that is a bound over the whole triangle. Triangles small enough to
// need no subdivision share their vertices' distances.
double deviationBound(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& from,
                      const SurfaceDistance& to, double spacing, int max_split) {
    std::vector<double> at_vertex(positions.size(), -1.0);
    auto vertexDistance = [&](std::uint32_t v) {
        if (at_vertex[v] < 0.0) at_vertex[v] = to.distance(glm::dvec3(positions[v]));
        return at_vertex[v];
    };
    double bound = 0.0;
    for (std::size_t t = 0; t + 2 < from.size(); t += 3) {
        const glm::dvec3 a(positions[from[t]]), b(positions[from[t + 1]]), c(positions[from[t + 2]]);
        const double edge = longestEdge(a, b, c);
        const int k = std::clamp(int(std::ceil(edge / spacing)), 1, max_split);
        double farthest = std::max({vertexDistance(from[t]), vertexDistance(from[t + 1]), vertexDistance(from[t + 2])});
        if (farthest + kFarthestFromSamples * edge / double(k) <= bound) continue;  // cannot raise the bound
        for (int i = 0; i <= k; ++i)
            for (int j = 0; j <= k - i; ++j) {
                if ((i == 0 && j == 0) || (i == k && j == 0) || (i == 0 && j == k)) continue;  // the vertices
                const glm::dvec3 p = a + (b - a) * (double(i) / k) + (c - a) * (double(j) / k);
                farthest = std::max(farthest, to.distance(p));
            }
        bound = std::max(bound, farthest + kFarthestFromSamples * edge / double(k));
    }
    return bound;
}

// Vertices that share a position share an index here, so seams in normals or texture coordinates
// are not mistaken for borders (which stay locked).
std::vector<std::uint32_t> positionWelded(const MeshData& mesh) {
    std::vector<std::uint32_t> welded(mesh.indices.size());
    meshopt_generateShadowIndexBuffer(welded.data(), mesh.indices.data(), mesh.indices.size(), &mesh.positions[0].x,
                                      mesh.positions.size(), sizeof(glm::vec3), sizeof(glm::vec3));
    return welded;
}

}  // namespace

MeshLevels buildMeshLevels(const MeshData& mesh) {
    const auto t_start = Clock::now();
    MeshLevels levels;
    if (mesh.triangleCount() < kMinTrianglesToSimplify || mesh.positions.empty()) return levels;
    const std::vector<std::uint32_t> welded = positionWelded(mesh);
    const float scale = meshopt_simplifyScale(&mesh.positions[0].x, mesh.positions.size(), sizeof(glm::vec3));
    const SurfaceDistance to_full(mesh.positions, mesh.indices);
    // Samples no farther apart than a quarter of what meshoptimizer estimates the level's error to
    // be (and never closer than 1/512 of the mesh's extent): the padding then adds at most about
    // 15% of the error to the bound, and a coarse level's large triangles need few samples.
    const double finest_spacing = double(scale) / 512.0;

    std::size_t previous = mesh.triangleCount();
    double previous_error = 0.0;
    while (previous / 2 >= kMinLevelTriangles) {
        MeshLevel level;
        level.indices.resize(welded.size());
        float meshopt_error = 0.0f;
        // Always from the full mesh: collapses chosen with every triangle in view, not a coarse one.
        const std::size_t target = (previous / 2) * 3;
        level.indices.resize(meshopt_simplify(level.indices.data(), welded.data(), welded.size(), &mesh.positions[0].x,
                                              mesh.positions.size(), sizeof(glm::vec3), target, 1.0f,
                                              meshopt_SimplifyLockBorder, &meshopt_error));
        // Fewer than a tenth of the triangles gone: the locked borders hold the rest.
        if (level.indices.empty() || level.triangleCount() * 10 > previous * 9) break;
        const double spacing = std::max(finest_spacing, 0.25 * double(meshopt_error) * double(scale));
        const SurfaceDistance to_level(mesh.positions, level.indices);
        const double out = deviationBound(mesh.positions, mesh.indices, to_level, spacing, 4);
        const double in = deviationBound(mesh.positions, level.indices, to_full, spacing, 64);
        level.error = std::max({out, in, previous_error});
        previous = level.triangleCount();
        previous_error = level.error;
        levels.coarser.push_back(std::move(level));
    }
    levels.build_ms = msSince(t_start);
    return levels;
}

const std::vector<std::uint32_t>& levelIndices(const MeshData& mesh, const MeshLevels& levels, int level) {
    if (level <= 0 || level > int(levels.coarser.size())) return mesh.indices;
    return levels.coarser[std::size_t(level - 1)].indices;
}

double levelError(const MeshLevels& levels, int level) {
    if (level <= 0 || level > int(levels.coarser.size())) return 0.0;
    return levels.coarser[std::size_t(level - 1)].error;
}

std::string describeLevel(const MeshData& mesh, const MeshLevels& levels, int level) {
    return "level " + std::to_string(level) + " of " + std::to_string(levels.count() - 1) + " (" +
           std::to_string(levelIndices(mesh, levels, level).size() / 3) + " of " + std::to_string(mesh.triangleCount()) +
           " triangles)";
}

}  // namespace synvis
