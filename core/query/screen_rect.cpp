#include "core/query/screen_rect.hpp"

#include <algorithm>
#include <cmath>

#include <synvis/scene.hpp>

namespace synvis {
namespace {

// Below this a corner's w is treated as on the eye plane: dividing by it says nothing.
constexpr double kEyePlaneW = 1e-12;

void boxCorners(const Bounds& b, const glm::mat4& mvp, glm::dvec4 (&corners)[8]) {
    const glm::dmat4 m(mvp);
    for (int i = 0; i < 8; ++i) {
        const glm::dvec3 c((i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z);
        corners[i] = m * glm::dvec4(c, 1.0);
    }
}

// Outside when all corners are beyond the same clip plane (-w <= x, y, z <= w). Each plane is a
// linear inequality in homogeneous coordinates, so this holds for the whole box, whatever w's sign.
bool beyondOnePlane(const glm::dvec4 (&corners)[8]) {
    for (int axis = 0; axis < 3; ++axis) {
        bool all_below = true, all_above = true;
        for (const glm::dvec4& c : corners) {
            all_below = all_below && c[axis] < -c.w;
            all_above = all_above && c[axis] > c.w;
        }
        if (all_below || all_above) return true;
    }
    return false;
}

// First and last pixel index whose centre lies in [lo - margin, hi + margin], clamped to [0, size).
bool centreSpan(double lo, double hi, int size, double margin) {
    const double first = std::max(0.0, std::ceil(lo - margin - 0.5));
    const double last = std::min(double(size - 1), std::floor(hi + margin - 0.5));
    return first <= last;
}

}  // namespace

Bounds meshBounds(const MeshData& mesh) {
    Bounds b;
    if (mesh.positions.empty()) return b;
    b.lo = b.hi = mesh.positions.front();
    for (const glm::vec3& p : mesh.positions) {
        b.lo = glm::min(b.lo, p);
        b.hi = glm::max(b.hi, p);
    }
    b.empty = false;
    return b;
}

ScreenExtent screenExtent(const Bounds& bounds, const glm::mat4& mvp, int width, int height) {
    ScreenExtent e;
    if (bounds.empty) {
        e.outside_frustum = true;
        return e;
    }
    glm::dvec4 corners[8];
    boxCorners(bounds, mvp, corners);
    e.behind_eye = std::all_of(std::begin(corners), std::end(corners), [](const glm::dvec4& c) { return c.w <= 0.0; });
    e.outside_frustum = e.behind_eye || beyondOnePlane(corners);
    if (!e.inView()) return e;
    e.x0 = e.y0 = 1e300;
    e.x1 = e.y1 = -1e300;
    for (const glm::dvec4& c : corners) {
        if (c.w <= kEyePlaneW) {
            e.straddles_eye = true;
            return e;
        }
        const double x = (c.x / c.w * 0.5 + 0.5) * width, y = (c.y / c.w * 0.5 + 0.5) * height;
        e.x0 = std::min(e.x0, x), e.x1 = std::max(e.x1, x), e.y0 = std::min(e.y0, y), e.y1 = std::max(e.y1, y);
    }
    return e;
}

bool coversPixelCentre(const ScreenExtent& e, int width, int height, double margin_px) {
    if (!e.inView()) return false;
    if (e.straddles_eye) return true;
    return centreSpan(e.x0, e.x1, width, margin_px) && centreSpan(e.y0, e.y1, height, margin_px);
}

rhi::Rect conservativeRect(const ScreenExtent& e, int width, int height) {
    if (!e.inView()) return {};
    if (e.straddles_eye) return {0, 0, width, height};
    // One pixel of margin for rounding: GL's own vertex arithmetic is float. Clamped first so that
    // a far-off corner cannot overflow the conversion to int.
    const auto px = [](double v, int size) { return std::clamp(v, -1.0, double(size) + 1.0); };
    const int ix0 = std::max(0, int(std::floor(px(e.x0, width))) - 1);
    const int iy0 = std::max(0, int(std::floor(px(e.y0, height))) - 1);
    const int ix1 = std::min(width, int(std::ceil(px(e.x1, width))) + 1);
    const int iy1 = std::min(height, int(std::ceil(px(e.y1, height))) + 1);
    if (ix1 <= ix0 || iy1 <= iy0) return {};
    return {ix0, iy0, ix1 - ix0, iy1 - iy0};
}

rhi::Rect screenRect(const MeshData& mesh, const glm::mat4& mvp, int width, int height) {
    return conservativeRect(screenExtent(meshBounds(mesh), mvp, width, height), width, height);
}

}  // namespace synvis
