#include "core/query/depth_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/query/screen_rect.hpp"

namespace synvis {
namespace {

// A relative margin either side: the boxes' depths are computed in double, the pipeline's in float.
constexpr double kMargin = 1e-3;

}  // namespace

DepthRange fitDepthRange(const Scene& scene, const Observer& observer, const std::vector<int>& drawn) {
    DepthRange own{observer.near_plane, observer.far_plane, false};
    const glm::dmat4 view = observer.viewRotation();
    double nearest = std::numeric_limits<double>::max(), farthest = 0.0;
    for (int i : drawn) {
        const Object& object = scene.objects[std::size_t(i)];
        const Bounds b = meshBounds(scene.meshes[std::size_t(object.mesh)]);
        if (b.empty) continue;
        const glm::dmat4 to_view = view * eyeRelativeModel(object.model, observer.eye);
        for (int corner = 0; corner < 8; ++corner) {
            const glm::dvec3 local(corner & 1 ? b.hi.x : b.lo.x, corner & 2 ? b.hi.y : b.lo.y, corner & 4 ? b.hi.z : b.lo.z);
            const double depth = -(to_view * glm::dvec4(local, 1.0)).z;  // the eye looks down -z
            nearest = std::min(nearest, depth);
            farthest = std::max(farthest, depth);
        }
    }
    if (!(farthest > 0.0) || !(nearest > double(observer.near_plane))) return own;
    DepthRange fit;
    fit.near_plane = std::max(observer.near_plane, float(nearest * (1.0 - kMargin)));
    fit.far_plane = std::min(observer.far_plane, float(farthest * (1.0 + kMargin)));
    if (!(fit.far_plane > fit.near_plane)) return own;
    fit.fitted = fit.near_plane > observer.near_plane || fit.far_plane < observer.far_plane;
    return fit.fitted ? fit : own;
}

Observer withDepthRange(const Observer& observer, const DepthRange& range) {
    Observer drawn = observer;
    if (range.fitted) {
        drawn.near_plane = range.near_plane;
        drawn.far_plane = range.far_plane;
    }
    return drawn;
}

}  // namespace synvis
