// How far a point lies from a triangle surface: a uniform grid over the triangles, searched ring by
// ring outward from the point's cell. Used to measure, not estimate, how far a simplified mesh
// strays from its original (core/lod/mesh_levels.cpp).
#pragma once
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace synvis {

// The closest point to `p` on the triangle (a, b, c), degenerate triangles included.
glm::dvec3 closestPointOnTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

class SurfaceDistance {
public:
    // The triangles `indices` (three per triangle) over `positions`; both must outlive the object.
    SurfaceDistance(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& indices);

    // The distance from p to the nearest triangle; +infinity when there are none.
    double distance(const glm::dvec3& p) const;

private:
    glm::ivec3 cellOf(const glm::dvec3& p) const;
    double triangleDistance(std::uint32_t triangle, const glm::dvec3& p) const;

    const std::vector<glm::vec3>& positions_;
    const std::vector<std::uint32_t>& indices_;
    glm::dvec3 lo_{0.0};
    double cell_ = 1.0;
    glm::ivec3 cells_{0};
    std::vector<std::uint32_t> cell_start_;  // triangles of cell i: cell_triangles_[cell_start_[i] .. [i + 1])
    std::vector<std::uint32_t> cell_triangles_;
    mutable std::vector<std::uint32_t> seen_;  // per triangle, the query that last tested it
    mutable std::uint32_t query_ = 0;
};

}  // namespace synvis
