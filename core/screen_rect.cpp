#include "core/screen_rect.hpp"

#include <algorithm>
#include <cmath>

#include "core/scene.hpp"

namespace synvis {

rhi::Rect screenRect(const MeshData& mesh, const glm::mat4& mvp, int width, int height) {
    if (mesh.positions.empty()) return {};
    glm::vec3 lo = mesh.positions.front(), hi = lo;
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    glm::dvec4 corners[8];
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 c((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
        corners[i] = glm::dmat4(mvp) * glm::dvec4(c, 1.0);
    }
    // Outside when all corners are beyond the same clip plane.
    for (int axis = 0; axis < 3; ++axis) {
        bool all_below = true, all_above = true;
        for (const glm::dvec4& c : corners) {
            all_below = all_below && c[axis] < -c.w;
            all_above = all_above && c[axis] > c.w;
        }
        if (all_below || all_above) return {};
    }
    const rhi::Rect full{0, 0, width, height};
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (const glm::dvec4& c : corners) {
        if (c.w <= 1e-12) return full;  // straddles the eye plane: projecting it says nothing
        const double x = (c.x / c.w * 0.5 + 0.5) * width, y = (c.y / c.w * 0.5 + 0.5) * height;
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
    // One pixel of margin for rounding: GL's own vertex arithmetic is float.
    const int ix0 = std::max(0, int(std::floor(std::max(x0, -1.0))) - 1);
    const int iy0 = std::max(0, int(std::floor(std::max(y0, -1.0))) - 1);
    const int ix1 = std::min(width, int(std::ceil(std::min(x1, double(width) + 1))) + 1);
    const int iy1 = std::min(height, int(std::ceil(std::min(y1, double(height) + 1))) + 1);
    if (ix1 <= ix0 || iy1 <= iy0) return {};
    return {ix0, iy0, ix1 - ix0, iy1 - iy0};
}

}  // namespace synvis
