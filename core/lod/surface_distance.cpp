#include "core/lod/surface_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace synvis {

glm::dvec3 closestPointOnTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    // Voronoi regions of the vertices, then the edges, then the face (Ericson, Real-Time Collision
    // Detection, 5.1.5).
    const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0.0 && d2 <= 0.0) return a;
    const glm::dvec3 bp = p - b;
    const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + ab * (d1 / (d1 - d3));
    const glm::dvec3 cp = p - c;
    const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + ac * (d2 / (d2 - d6));
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    const double sum = va + vb + vc;
    if (!(sum > 0.0)) {
        // Degenerate (collinear) triangle: the nearest of its three edges.
        auto onSegment = [&](const glm::dvec3& s, const glm::dvec3& e) {
            const glm::dvec3 d = e - s;
            const double len2 = glm::dot(d, d);
            const double t = len2 > 0.0 ? std::clamp(glm::dot(p - s, d) / len2, 0.0, 1.0) : 0.0;
            return s + d * t;
        };
        glm::dvec3 best = onSegment(a, b);
        for (const glm::dvec3& q : {onSegment(b, c), onSegment(c, a)})
            if (glm::dot(q - p, q - p) < glm::dot(best - p, best - p)) best = q;
        return best;
    }
    return a + ab * (vb / sum) + ac * (vc / sum);
}

SurfaceDistance::SurfaceDistance(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& indices)
    : positions_(positions), indices_(indices) {
    const std::size_t triangles = indices.size() / 3;
    seen_.assign(triangles, 0);
    if (triangles == 0) return;
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (std::uint32_t i : indices) {
        lo = glm::min(lo, glm::dvec3(positions[i]));
        hi = glm::max(hi, glm::dvec3(positions[i]));
    }
    // About two triangles per cell over the box's volume (flat boxes get fewer, larger cells).
    const glm::dvec3 extent = glm::max(hi - lo, glm::dvec3(1e-12));
    const double volume = extent.x * extent.y * extent.z;
    cell_ = std::cbrt(volume / (double(triangles) * 0.5));
    cell_ = std::max(cell_, std::max({extent.x, extent.y, extent.z}) / 256.0);
    lo_ = lo;
    cells_ = glm::max(glm::ivec3(glm::ceil(extent / cell_)), glm::ivec3(1));
    const std::size_t cell_count = std::size_t(cells_.x) * std::size_t(cells_.y) * std::size_t(cells_.z);

    // Counting sort of (cell, triangle) pairs: every cell a triangle's box touches.
    auto forEachCell = [&](std::size_t t, auto&& visit) {
        glm::dvec3 tlo(positions[indices[3 * t]]), thi = tlo;
        for (int k = 1; k < 3; ++k) {
            tlo = glm::min(tlo, glm::dvec3(positions[indices[3 * t + k]]));
            thi = glm::max(thi, glm::dvec3(positions[indices[3 * t + k]]));
        }
        const glm::ivec3 c0 = cellOf(tlo), c1 = cellOf(thi);
        for (int z = c0.z; z <= c1.z; ++z)
            for (int y = c0.y; y <= c1.y; ++y)
                for (int x = c0.x; x <= c1.x; ++x)
                    visit((std::size_t(z) * std::size_t(cells_.y) + std::size_t(y)) * std::size_t(cells_.x) + std::size_t(x));
    };
    cell_start_.assign(cell_count + 1, 0);
    for (std::size_t t = 0; t < triangles; ++t) forEachCell(t, [&](std::size_t c) { ++cell_start_[c + 1]; });
    for (std::size_t c = 0; c < cell_count; ++c) cell_start_[c + 1] += cell_start_[c];
    cell_triangles_.resize(cell_start_[cell_count]);
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t t = 0; t < triangles; ++t)
        forEachCell(t, [&](std::size_t c) { cell_triangles_[fill[c]++] = std::uint32_t(t); });
}

glm::ivec3 SurfaceDistance::cellOf(const glm::dvec3& p) const {
    const glm::ivec3 c(glm::floor((p - lo_) / cell_));
    return glm::clamp(c, glm::ivec3(0), cells_ - 1);
}

double SurfaceDistance::triangleDistance(std::uint32_t t, const glm::dvec3& p) const {
    const glm::dvec3 a(positions_[indices_[3 * t]]), b(positions_[indices_[3 * t + 1]]), c(positions_[indices_[3 * t + 2]]);
    return glm::length(closestPointOnTriangle(p, a, b, c) - p);
}

double SurfaceDistance::distance(const glm::dvec3& p) const {
    if (cell_start_.empty()) return std::numeric_limits<double>::infinity();
    if (++query_ == 0) {  // the stamp wrapped: forget every mark
        std::fill(seen_.begin(), seen_.end(), 0u);
        query_ = 1;
    }
    const glm::ivec3 centre = cellOf(p);
    const int max_ring = std::max({cells_.x, cells_.y, cells_.z});
    double best = std::numeric_limits<double>::infinity();
    for (int r = 0; r <= max_ring; ++r) {
        const glm::ivec3 lo = centre - r, hi = centre + r;
        for (int z = std::max(lo.z, 0); z <= std::min(hi.z, cells_.z - 1); ++z)
            for (int y = std::max(lo.y, 0); y <= std::min(hi.y, cells_.y - 1); ++y)
                for (int x = std::max(lo.x, 0); x <= std::min(hi.x, cells_.x - 1); ++x) {
                    const bool on_ring = z == lo.z || z == hi.z || y == lo.y || y == hi.y || x == lo.x || x == hi.x;
                    if (!on_ring) continue;
                    const std::size_t c = (std::size_t(z) * std::size_t(cells_.y) + std::size_t(y)) * std::size_t(cells_.x) + std::size_t(x);
                    for (std::uint32_t i = cell_start_[c]; i < cell_start_[c + 1]; ++i) {
                        const std::uint32_t t = cell_triangles_[i];
                        if (seen_[t] == query_) continue;
                        seen_[t] = query_;
                        best = std::min(best, triangleDistance(t, p));
                    }
                }
        // Every triangle not yet tested lies wholly outside the cells searched so far, and so no
        // nearer than the nearest face of their box that is not the grid's own (beyond which there
        // is nothing).
        double unsearched = std::numeric_limits<double>::infinity();
        for (int a = 0; a < 3; ++a) {
            if (lo[a] > 0) unsearched = std::min(unsearched, p[a] - (lo_[a] + double(lo[a]) * cell_));
            if (hi[a] < cells_[a] - 1) unsearched = std::min(unsearched, (lo_[a] + double(hi[a] + 1) * cell_) - p[a]);
        }
        if (best <= unsearched) break;
    }
    return best;
}

}  // namespace synvis
