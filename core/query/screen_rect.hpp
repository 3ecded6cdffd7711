// Where on screen an object can touch pixels: the rectangle its passes are limited to.
#pragma once
#include <glm/glm.hpp>

#include "core/rhi/rhi.hpp"

namespace synvis {

struct MeshData;

// Axis-aligned bounds of a mesh's positions, in its own (model) space.
struct Bounds {
    glm::vec3 lo{0.0f};
    glm::vec3 hi{0.0f};
    bool empty = true;  // no positions

    glm::vec3 centre() const { return 0.5f * (lo + hi); }
};
Bounds meshBounds(const MeshData& mesh);

// How far toward "covers a pixel centre" an edge is given the benefit of the doubt, in pixels. GL
// transforms vertices in float; the projection here is double, so a centre lying within rounding of
// an edge may be covered there. Erring toward drawing costs one pass; erring the other way loses
// a pixel that counts.
constexpr double kPixelCentreMarginPx = 1e-3;

// Where an object's bounding box lands in the view, from the clip-space positions of its 8 corners.
struct ScreenExtent {
    bool behind_eye = false;       // every corner at or behind the eye plane (w <= 0)
    bool outside_frustum = false;  // every corner beyond one of the six clip planes (behind_eye implies it)
    bool straddles_eye = false;    // in view, with some corner at or behind the eye plane: no usable projection
    // The box's projected extent in window pixels (unclamped); meaningful only when in view and not
    // straddling the eye plane.
    double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;

    bool inView() const { return !behind_eye && !outside_frustum; }
};
ScreenExtent screenExtent(const Bounds& bounds, const glm::mat4& mvp, int width, int height);

// Whether the extent contains a pixel centre (x + 0.5, y + 0.5) of the width x height view, within
// margin_px toward including. A box straddling the eye plane is assumed to.
bool coversPixelCentre(const ScreenExtent& extent, int width, int height,
                       double margin_px = kPixelCentreMarginPx);

// Conservative: every pixel whose centre the box can cover lies inside (one pixel of margin), clamped
// to the view; the full view when the box straddles the eye plane; empty when it is out of view.
rhi::Rect conservativeRect(const ScreenExtent& extent, int width, int height);

// conservativeRect(screenExtent(meshBounds(mesh), ...)): empty when the object's bounding box lies
// wholly outside one frustum plane (off-screen, behind the eye, past far).
rhi::Rect screenRect(const MeshData& mesh, const glm::mat4& mvp, int width, int height);

}  // namespace synvis
