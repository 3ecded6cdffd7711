#include "core/lod/level_choice.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/query/eye_box.hpp"
#include "core/query/screen_rect.hpp"

namespace synvis {

double pixelsPerMetre(const Observer& observer, double distance) {
    const double half_fov = glm::radians(double(observer.fov_y_deg)) / 2.0;
    return double(observer.height) / (2.0 * distance * std::tan(half_fov));
}

double pixelsPerMetreBound(const Observer& observer, double distance) {
    // A length at eye distance d at angle theta off the axis has depth d cos(theta) and, across the
    // ray, projects 1/cos(theta) larger again: 1/cos^2 at most, at the view's corner.
    const double tan_y = std::tan(glm::radians(double(observer.fov_y_deg)) / 2.0);
    const double tan_x = tan_y * observer.aspectRatio();
    const double tan_corner2 = tan_x * tan_x + tan_y * tan_y;
    return pixelsPerMetre(observer, distance) * (1.0 + tan_corner2);
}

double nearestDistance(const Observer& observer, const MeshData& mesh, const glm::dmat4& model) {
    return synvis::nearestDistance(eyeRelativeBox(meshBounds(mesh), eyeRelativeModel(model, observer.eye)));
}

double largestScale(const glm::dmat4& model) {
    // The spectral norm of the linear part, bounded by its Frobenius norm would overstate a plain
    // scale by sqrt(3); the largest column length is exact for rotation * scale, which is what
    // scene transforms are (translate * rotate * scale).
    const glm::dmat3 m(model);
    return std::max({glm::length(m[0]), glm::length(m[1]), glm::length(m[2])});
}

double pixelsPerMetreOver(const Observer& observer, const MeshData& mesh, const glm::dmat4& model) {
    const Bounds b = meshBounds(mesh);
    if (b.empty) return 0.0;
    // In view space the eye looks down -z. Over the box, x^2 + y^2 (convex) peaks at a corner and
    // the depth (linear) is least at one: their ratio bounds tan^2 of every point's angle off the axis.
    const glm::dmat4 to_view = observer.viewRotation() * eyeRelativeModel(model, observer.eye);
    double radial2 = 0.0, depth = std::numeric_limits<double>::max();
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 local(corner & 1 ? b.hi.x : b.lo.x, corner & 2 ? b.hi.y : b.lo.y, corner & 4 ? b.hi.z : b.lo.z);
        const glm::dvec3 v = glm::dvec3(to_view * glm::dvec4(local, 1.0));
        radial2 = std::max(radial2, v.x * v.x + v.y * v.y);
        depth = std::min(depth, -v.z);
    }
    const double tan_y = std::tan(glm::radians(double(observer.fov_y_deg)) / 2.0);
    const double tan_x = tan_y * observer.aspectRatio();
    const double view_corner2 = tan_x * tan_x + tan_y * tan_y;
    const double nearest = nearestDistance(observer, mesh, model);
    if (!(nearest > 0.0)) return std::numeric_limits<double>::infinity();
    // Where the box reaches the eye plane, only the view's own corner bounds the angle.
    const double tan2 = depth > 0.0 ? std::min(radial2 / (depth * depth), view_corner2) : view_corner2;
    // The projection's Jacobian at depth z and off-axis tangent t stretches by at most
    // (f / z) sqrt(1 + t^2), f the focal length in pixels; z >= the box's least depth.
    const double focal = double(observer.height) / (2.0 * tan_y);
    const double by_depth = depth > 0.0 ? focal / depth * std::sqrt(1.0 + tan2) : std::numeric_limits<double>::infinity();
    // The same bound from the nearest distance d (z = d cos, so f / z = (f / d) sqrt(1 + t^2)).
    const double by_distance = focal / nearest * (1.0 + tan2);
    return std::min(by_depth, by_distance);
}

double silhouetteBandFraction(const Observer& observer, const Object& object, const MeshData& mesh, double error_px) {
    const ScreenExtent extent =
        screenExtent(meshBounds(mesh), modelViewProjection(observer, object.model), observer.width, observer.height);
    if (extent.straddles_eye || !extent.inView()) return std::numeric_limits<double>::infinity();
    const double w = extent.x1 - extent.x0, h = extent.y1 - extent.y0;
    if (!(w > 0.0 && h > 0.0)) return std::numeric_limits<double>::infinity();
    return error_px * 2.0 * (w + h) / (w * h);
}

int chooseLevel(const Observer& observer, const Object& object, const MeshData& mesh, const MeshLevels& levels,
                double bound_px, double relative) {
    if (!(bound_px > 0.0) || levels.coarser.empty()) return 0;
    const double px_per_metre = pixelsPerMetreOver(observer, mesh, object.model);
    if (!std::isfinite(px_per_metre)) return 0;
    const double px_per_unit = px_per_metre * largestScale(object.model);
    int chosen = 0;
    for (int level = 1; level < levels.count(); ++level) {
        const double error_px = levelError(levels, level) * px_per_unit;
        if (error_px > bound_px) continue;
        // Levels coarsen in order, so the band only grows: the first too wide ends the search.
        if (relative > 0.0 && silhouetteBandFraction(observer, object, mesh, error_px) > relative) break;
        chosen = level;
    }
    return chosen;
}

}  // namespace synvis
