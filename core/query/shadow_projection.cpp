#include "core/query/shadow_projection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

#include <synvis/observer.hpp>
#include <synvis/scene.hpp>

#include "core/query/screen_rect.hpp"

namespace synvis {
namespace {

struct LightBox {
    glm::dvec3 lo{std::numeric_limits<double>::infinity()};
    glm::dvec3 hi{-std::numeric_limits<double>::infinity()};
    bool empty() const { return !(lo.x <= hi.x); }
    void add(const glm::dvec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
};

// The objects' bounding-box corners in the light's view space.
LightBox boundsInLightView(const Scene& scene, const std::vector<Bounds>& bounds, const std::vector<int>& objects,
                           const glm::dmat4& light_view, const glm::dvec3& anchor) {
    LightBox box;
    for (int index : objects) {
        const Object& object = scene.objects[std::size_t(index)];
        const Bounds& b = bounds[std::size_t(index)];
        if (b.empty) continue;
        for (int corner = 0; corner < 8; ++corner) {
            const glm::dvec3 local(corner & 1 ? b.hi.x : b.lo.x, corner & 2 ? b.hi.y : b.lo.y,
                                   corner & 4 ? b.hi.z : b.lo.z);
            box.add(glm::dvec3(light_view * eyeRelativeModel(object.model, anchor) * glm::dvec4(local, 1.0)));
        }
    }
    return box;
}

}  // namespace

glm::mat4 ShadowProjection::casterMatrix(const glm::dmat4& model) const {
    return glm::mat4(view_proj * eyeRelativeModel(model, anchor));
}

glm::mat4 ShadowProjection::lookupMatrix(const glm::dmat4& model) const {
    // [-1, 1] -> [0, 1] in x, y and z, and z moved toward the light by the bias.
    glm::dmat4 to_texture(0.5);
    to_texture[3] = glm::dvec4(0.5, 0.5, 0.5 - kShadowDepthBias, 1.0);
    return glm::mat4(to_texture * view_proj * eyeRelativeModel(model, anchor));
}

rhi::Rect ShadowProjection::texelRect(const Scene& scene, int index) const {
    const Object& object = scene.objects[std::size_t(index)];
    const Bounds& b = object_bounds[std::size_t(index)];
    if (b.empty) return {};
    const glm::dmat4 to_clip = view_proj * eyeRelativeModel(object.model, anchor);
    glm::dvec2 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 local(corner & 1 ? b.hi.x : b.lo.x, corner & 2 ? b.hi.y : b.lo.y, corner & 4 ? b.hi.z : b.lo.z);
        const glm::dvec2 texel = (glm::dvec2(to_clip * glm::dvec4(local, 1.0)) * 0.5 + 0.5) * double(size);
        lo = glm::min(lo, texel);
        hi = glm::max(hi, texel);
    }
    const int x0 = std::clamp(int(std::floor(lo.x)) - 1, 0, size), y0 = std::clamp(int(std::floor(lo.y)) - 1, 0, size);
    const int x1 = std::clamp(int(std::ceil(hi.x)) + 1, 0, size), y1 = std::clamp(int(std::ceil(hi.y)) + 1, 0, size);
    return {x0, y0, x1 - x0, y1 - y0};
}

ShadowProjection fitShadowProjection(const Scene& scene, const Observer& observer, const std::vector<int>& casters,
                                     const glm::vec3& to_light, int max_size) {
    ShadowProjection p;
    p.size = std::max(1, std::min({kMaxShadowMapSize, std::max(kMinShadowMapSize, 2 * std::max(observer.width,
                                                                                                observer.height)),
                                   max_size}));
    // Each object's box once: the fit and every target's texel rectangle read them.
    p.object_bounds.clear();
    for (const Object& object : scene.objects) p.object_bounds.push_back(meshBounds(scene.meshes[std::size_t(object.mesh)]));
    std::vector<int> receivers;
    for (int i = 0; i < int(scene.objects.size()); ++i) {
        const Object& object = scene.objects[std::size_t(i)];
        const Bounds& b = p.object_bounds[std::size_t(i)];
        if (object.target && !b.empty &&
            screenExtent(b, modelViewProjection(observer, object.model), observer.width, observer.height).inView())
            receivers.push_back(i);
    }
    if (casters.empty() || receivers.empty()) return p;
    const glm::dvec3 dir = glm::normalize(glm::dvec3(to_light));
    // Any up vector not parallel to the light.
    const glm::dvec3 up = std::abs(dir.y) < 0.99 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    // Looking from the light toward the scene: view-space z is negative in front.
    const glm::dmat4 light_view = glm::lookAt(glm::dvec3(0.0), -dir, up);
    p.anchor = observer.eye;
    const LightBox receiving = boundsInLightView(scene, p.object_bounds, receivers, light_view, p.anchor);
    const LightBox casting = boundsInLightView(scene, p.object_bounds, casters, light_view, p.anchor);
    if (receiving.empty() || casting.empty()) return p;
    // Across: the receivers (with a little margin so their silhouettes keep whole texels).
    const glm::dvec2 span = glm::dvec2(receiving.hi) - glm::dvec2(receiving.lo);
    const double margin = 1e-3 * std::max({span.x, span.y, 1e-6});
    const glm::dvec2 lo = glm::dvec2(receiving.lo) - margin, hi = glm::dvec2(receiving.hi) + margin;
    // Along: nearest caster (largest z) to the farthest receiver (smallest z), both with margin.
    const double z_near = std::max(casting.hi.z, receiving.hi.z), z_far = receiving.lo.z;
    const double depth_margin = 1e-3 * std::max(z_near - z_far, 1e-6);
    const glm::dmat4 ortho = glm::ortho(lo.x, hi.x, lo.y, hi.y, -(z_near + depth_margin), -(z_far - depth_margin));
    p.view_proj = ortho * light_view;
    p.valid = true;
    return p;
}

}  // namespace synvis
