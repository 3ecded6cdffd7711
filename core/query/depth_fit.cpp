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
    DepthRange own{observer.near_plane, observer.far_plane, false, DepthFormat::Fixed24};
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

namespace synvis {

double depthResolutionAt(const DepthRange& range, double depth) {
    const double n = range.near_plane, f = range.far_plane;
    if (!(depth > 0.0) || !(f > n) || !(n > 0.0)) return 0.0;
    // |d window depth / d depth| = n f / ((f - n) depth^2) in either format; one step of the
    // format's window depth there, divided by it, is the distance one step spans.
    const double slope = n * f / ((f - n) * depth * depth);
    double step = 0.0;
    if (range.format == DepthFormat::Fixed24) {
        step = 1.0 / 16777215.0;  // 2^24 - 1 levels over [0, 1]
    } else {
        // Reversed: window depth n (f - depth) / (depth (f - n)), a float whose spacing shrinks
        // with it: about depth x 2^-23 at any distance when f >> n.
        const float window = float(n * (f - std::min(depth, f)) / (depth * (f - n)));
        step = double(std::nextafter(window, 2.0f)) - double(window);
    }
    return step / slope;
}

}  // namespace synvis
