// Where a directional light's shadow map lies: an orthographic view along the light, fitted so the
// map's texels go where shadows can be seen. Everything the back ends need is in the matrices.
//
// Fit: across the light (x, y) to the bounding boxes of the targets in the observer's view (planned
// or not, so planning never moves a shadow edge): only a target's pixels are compared, so the map's
// texels go where a shadow can change a count; along the light (z) from the nearest caster to the
// farthest target, so a caster outside the view still shades a target in it. Outside that x/y range
// the map's border is the far plane: lit (pictures show no shadows on the ground far from targets).
//
// Precision: the map is 24-bit depth over that z range, and a shadow edge lands where the texel
// grid puts it: within about one texel (range / size) of the exact edge. Surfaces test their own
// depth against the map with a slope-scaled polygon offset in the map pass plus kShadowDepthBias
// in the lookup, so a lit face does not shadow itself (acne); the price is that a caster touching
// a receiver casts its shadow from a hair's breadth away from the contact.
#pragma once
#include <vector>

#include <glm/glm.hpp>

#include "core/rhi/rhi.hpp"
#include "core/query/screen_rect.hpp"

namespace synvis {

struct Scene;
struct Observer;

// Shadow maps are square: twice the observer's larger side, within these bounds and what the
// context allows (a texel then covers about half a pixel where a receiver fills the view).
constexpr int kMinShadowMapSize = 512, kMaxShadowMapSize = 2048;
// Subtracted from a surface's depth in the map's [0, 1] range before it is compared with the map.
constexpr double kShadowDepthBias = 1.0 / 4096.0;
// glPolygonOffset(factor, units) of the map pass.
constexpr float kShadowSlopeOffset = 2.0f, kShadowUnitsOffset = 4.0f;

struct ShadowProjection {
    bool valid = false;        // false: nothing to fit (no receivers or no casters)
    // World positions relative to `anchor` (the observer's eye) -> the light's clip space ([-1, 1]^3
    // inside the map): relative, so a geocentric world fits its map as it does at the origin.
    glm::dmat4 view_proj{1.0};
    glm::dvec3 anchor{0.0};
    int size = kMinShadowMapSize;
    std::vector<Bounds> object_bounds;  // per scene object, in model space

    // The caster's matrix for the map pass: the light's clip space from the object.
    glm::mat4 casterMatrix(const glm::dmat4& model) const;
    // The receiver's lookup matrix: the map's texture space ([0, 1]^3, depth biased) from the object.
    glm::mat4 lookupMatrix(const glm::dmat4& model) const;
    // The map texels an object's bounding box covers, one texel of margin around: all that its own
    // lookups can read, so a map of that object alone needs only this much cleared and drawn.
    rhi::Rect texelRect(const Scene& scene, int object) const;
};

// `to_light` points toward the light; `max_size` is the largest square the context can draw.
ShadowProjection fitShadowProjection(const Scene& scene, const Observer& observer, const std::vector<int>& casters,
                                     const glm::vec3& to_light, int max_size);

}  // namespace synvis
