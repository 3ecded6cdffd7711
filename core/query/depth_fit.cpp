#include "core/query/depth_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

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
    if (range.format == DepthFormat::Fixed24) return (1.0 / 16777215.0) / slope;  // 2^24 - 1 levels over [0, 1]
    // Reversed: window depth n (f - depth) / (depth (f - n)), a float whose spacing shrinks toward
    // the far plane (0). But the vertex stage forms clip depth as A z + B in float, terms of size
    // about n that cancel toward far: their rounding, about 2^-23 of them, spans depth x 2^-23
    // whatever the stored float could tell apart.
    const float window = float(n * (f - std::min(depth, f)) / (depth * (f - n)));
    const double stored = (double(std::nextafter(window, 2.0f)) - double(window)) / slope;
    return std::max(stored, depth * (1.0 / 8388608.0));
}

}  // namespace synvis

namespace synvis {

glm::dmat4 projectionFor(const Observer& drawn, DepthFormat format) {
    glm::dmat4 p = drawn.projection();
    if (format != DepthFormat::ReversedFloat32) return p;
    // Reversed Z into float depth. GL's row spends float's dense steps near 0 on the near plane,
    // where 24 bits were already plenty, and leaves the far surfaces n/d steps that are coarse;
    // mapping near to 1 and far to 0 puts float's exponent where the distance is, so one step spans
    // about depth x 2^-23 at any distance (depthResolutionAt). The device draws with clip depth
    // [0, 1] (glClipControl), so window depth = z_ndc = z_clip / w_clip with w_clip = d = -z_view:
    //   z_ndc = A + B / d, 1 at d = n and 0 at d = f  =>  A = -n / (f - n), B = n f / (f - n),
    //   z_clip = A d + B = (n / (f - n)) z_view + n f / (f - n).
    // Only row 2 (glm: element [column][2]) changes; rows x, y and w stay GL's, bit for bit.
    const double n = double(drawn.near_plane), f = double(drawn.far_plane);
    p[0][2] = 0.0;
    p[1][2] = 0.0;
    p[2][2] = n / (f - n);
    p[3][2] = n * f / (f - n);
    return p;
}

glm::mat4 modelViewProjectionFor(const Observer& drawn, const glm::dmat4& model, DepthFormat format) {
    if (format != DepthFormat::ReversedFloat32) return modelViewProjection(drawn, model);
    return glm::mat4(projectionFor(drawn, format) * drawn.viewRotation() * eyeRelativeModel(model, drawn.eye));
}

// Float's exponent reaches 2^-126 (normal) and its window depth at distance d is about n / d, so
// reversed float depth still parts surfaces at far / near = 1e30; 2^100 (about 1.3e30) keeps that
// margin and every matrix entry (n / (f - n), n f / (f - n)) finite and normal in float.
constexpr double kMaxFloatFarOverNear = 1.2676506002282294e30;  // 2^100

std::string depthRangeProblemFor(double near, double far, DepthFormat format) {
    if (format != DepthFormat::ReversedFloat32) return depthRangeProblem(near, far);
    if (!(near > 0.0) || !std::isfinite(near) || !(far > near) || !std::isfinite(far))
        return depthRangeProblem(near, far);  // the same words for a range that is no range
    const double a = near / (far - near), b = near * far / (far - near);
    const auto floatNormal = [](double v) {
        return std::isfinite(v) && v >= double(std::numeric_limits<float>::min()) &&
               v <= double(std::numeric_limits<float>::max());
    };
    if (far / near <= kMaxFloatFarOverNear && floatNormal(a) && floatNormal(b)) return {};
    std::ostringstream what;
    what << "far / near = " << far / near << " (near " << near << ", far " << far
         << ") is past what reversed 32-bit float depth draws (far / near up to 2^100, with the projection's "
            "depth row n / (f - n) = "
         << a << " and n f / (f - n) = " << b << " normal floats): raise near to at least far / 2^100 = "
         << far / kMaxFloatFarOverNear << " m (or bring far in)";
    return what.str();
}

}  // namespace synvis
