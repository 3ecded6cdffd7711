// Where a directional light's shadow map lies: an orthographic view along the light, fitted so the
// map's texels go where shadows can be seen. Everything the back ends need is in the matrices.
//
// Fit: across the light (x, y) to the bounding boxes of the receivers (every object whose box is in
// the observer's view, planned or not, so planning never moves a shadow edge), which is all a shadow
// can fall on; along the light (z) from the nearest caster to the
// farthest receiver, so a caster outside the view still shades what is in it. A point outside the
// map's x/y range is lit (the map's border is the far plane).
//
// Precision: the map is 24-bit depth over that z range, and a shadow edge lands where the texel
// grid puts it: within about one texel (range / size) of the exact edge. Surfaces test their own
// depth against the map with a slope-scaled polygon offset in the map pass plus kShadowDepthBias
// in the lookup, so a lit face does not shadow itself (acne); the price is that a caster touching
// a receiver casts its shadow from a hair's breadth away from the contact.
#pragma once
#include <vector>

#include <glm/glm.hpp>

namespace synvis {

struct Scene;
struct Observer;

// Shadow maps are square; this size unless the context allows less.
constexpr int kShadowMapSize = 2048;
// Subtracted from a surface's depth in the map's [0, 1] range before it is compared with the map.
constexpr double kShadowDepthBias = 1.0 / 4096.0;
// glPolygonOffset(factor, units) of the map pass.
constexpr float kShadowSlopeOffset = 2.0f, kShadowUnitsOffset = 4.0f;

struct ShadowProjection {
    bool valid = false;        // false: nothing to fit (no receivers or no casters)
    glm::dmat4 view_proj{1.0}; // world -> the light's clip space ([-1, 1]^3 inside the map)
    int size = kShadowMapSize;

    // The caster's matrix for the map pass: the light's clip space from the object.
    glm::mat4 casterMatrix(const glm::mat4& model) const;
    // The receiver's lookup matrix: the map's texture space ([0, 1]^3, depth biased) from the object.
    glm::mat4 lookupMatrix(const glm::mat4& model) const;
};

// `to_light` points toward the light; `max_size` is the largest square the context can draw.
ShadowProjection fitShadowProjection(const Scene& scene, const Observer& observer, const std::vector<int>& casters,
                                     const glm::vec3& to_light, int max_size);

}  // namespace synvis
