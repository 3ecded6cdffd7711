#include "core/query/depth_trust.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "core/query/eye_box.hpp"
#include "core/query/screen_rect.hpp"

namespace synvis {
namespace {

// An object's box as depths along the view axis (metres in front of the eye plane).
struct DepthSpan {
    double nearest = 0.0, farthest = 0.0;
    bool empty = true;
};

DepthSpan depthSpan(const Scene& scene, const std::vector<Bounds>& mesh_bounds, const Observer& observer, int object) {
    const Object& o = scene.objects[std::size_t(object)];
    const Bounds& b = mesh_bounds[std::size_t(o.mesh)];
    DepthSpan span;
    if (b.empty) return span;
    const glm::dmat4 to_view = observer.viewRotation() * eyeRelativeModel(o.model, observer.eye);
    span.nearest = std::numeric_limits<double>::max();
    span.farthest = -std::numeric_limits<double>::max();
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec4 local(corner & 1 ? b.hi.x : b.lo.x, corner & 2 ? b.hi.y : b.lo.y, corner & 4 ? b.hi.z : b.lo.z,
                               1.0);
        const double depth = -(to_view * local).z;
        span.nearest = std::min(span.nearest, depth);
        span.farthest = std::max(span.farthest, depth);
    }
    span.empty = false;
    return span;
}

bool overlaps(const rhi::Rect& a, const rhi::Rect& b) {
    return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

bool opaque(const Scene& scene, int object) {
    const int material = scene.objects[std::size_t(object)].material;
    return material < 0 || material >= int(scene.materials.size()) || scene.materials[std::size_t(material)].alpha >= 1.0f;
}

std::string metres(double m) {
    std::ostringstream out;
    out.precision(3);
    out << m << " m";
    return out.str();
}

}  // namespace

void planDepthTrust(PassPlan& plan, const Scene& scene, const Observer& observer) {
    const double near = plan.depth.fitted ? plan.depth.near_plane : observer.near_plane;
    const double far = plan.depth.fitted ? plan.depth.far_plane : observer.far_plane;
    // One pixel's footprint across the view at depth d.
    // Each mesh's box once: a mesh's bounds are a pass over its vertices, and many targets share one.
    std::vector<Bounds> mesh_bounds;
    mesh_bounds.reserve(scene.meshes.size());
    for (const MeshData& mesh : scene.meshes) mesh_bounds.push_back(meshBounds(mesh));
    const double pixel_per_depth = 2.0 * std::tan(glm::radians(double(observer.fov_y_deg)) / 2.0) / double(observer.height);
    for (PlannedTarget& target : plan.targets) {
        if (target.skip != SkipReason::None || target.rect.empty()) continue;
        const DepthSpan own = depthSpan(scene, mesh_bounds, observer, target.object);
        if (own.empty) continue;
        // Resolution coarsens with depth in both formats: the worst is at the target's far side.
        const double deepest = std::clamp(own.farthest, near, far);
        const double resolution = depthResolutionAt(plan.depth, deepest);
        target.depth_resolution_m = resolution;
        const double pixel = deepest * pixel_per_depth;
        if (!(resolution > pixel)) continue;
        for (int other : plan.scene_draws) {
            if (other == target.object || !opaque(scene, other)) continue;
            const Object& o = scene.objects[std::size_t(other)];
            const Bounds& bounds = mesh_bounds[std::size_t(o.mesh)];
            if (bounds.empty) continue;
            const rhi::Rect rect = conservativeRect(
                screenExtent(bounds, modelViewProjection(observer, o.model), observer.width, observer.height),
                observer.width, observer.height);
            if (rect.empty() || !overlaps(rect, target.rect)) continue;
            const DepthSpan span = depthSpan(scene, mesh_bounds, observer, other);
            if (span.empty || span.nearest > own.farthest + resolution || span.farthest < own.nearest - resolution)
                continue;
            target.depth_ambiguous = "'" + o.name + "' lies within the depth resolution (" + metres(resolution) +
                                     " at " + metres(deepest) + ", coarser than a pixel's " + metres(pixel) +
                                     " there) of it on screen: depth may order them either way";
            break;
        }
    }
}

}  // namespace synvis
