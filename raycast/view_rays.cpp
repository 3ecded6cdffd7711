#include "raycast/view_rays.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace synvis::raycast {

ViewRays::ViewRays(const Observer& observer, const glm::dvec3& origin)
    : eye_(observer.eye), width_(observer.width), height_(observer.height), near_(observer.near_plane),
      far_(observer.far_plane) {
    origin_ = origin;
    const glm::dmat4 view = glm::lookAt(glm::dvec3(observer.eye), glm::dvec3(observer.look_at), glm::dvec3(observer.up));
    const glm::dmat4 projection = glm::perspective(glm::radians(double(observer.fov_y_deg)),
                                                   double(width_) / double(height_), near_, far_);
    // Rows of the view rotation are the camera's axes in world space; the camera looks along -z.
    right_ = glm::dvec3(view[0][0], view[1][0], view[2][0]);
    up_ = glm::dvec3(view[0][1], view[1][1], view[2][1]);
    forward_ = -glm::dvec3(view[0][2], view[1][2], view[2][2]);
    x_scale_ = projection[0][0];
    y_scale_ = projection[1][1];
}

glm::dvec3 ViewRays::direction(double px, double py) const {
    const double ndc_x = 2.0 * px / width_ - 1.0, ndc_y = 2.0 * py / height_ - 1.0;
    return forward_ + (ndc_x / x_scale_) * right_ + (ndc_y / y_scale_) * up_;
}

RaySpec ViewRays::through(double px, double py) const {
    RaySpec ray;
    ray.origin = glm::vec3(eye_ - origin_);
    ray.direction = glm::vec3(direction(px, py));
    ray.t_near = float(near_);
    ray.t_far = float(far_);
    return ray;
}

double ViewRays::depthOf(const glm::dvec3& world) const { return glm::dot(world - eye_, forward_); }

glm::dvec2 ViewRays::project(const glm::dvec3& world) const {
    const glm::dvec3 d = world - eye_;
    const double depth = glm::dot(d, forward_);
    const double ndc_x = glm::dot(d, right_) * x_scale_ / depth, ndc_y = glm::dot(d, up_) * y_scale_ / depth;
    return {(ndc_x + 1.0) * 0.5 * width_, (ndc_y + 1.0) * 0.5 * height_};
}

PixelRect ViewRays::screenRect(const Bounds& box) const {
    if (box.empty) return {};
    PixelRect whole{0, 0, width_, height_};
    glm::dvec2 low(1e300), high(-1e300);
    int behind = 0;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 p((corner & 1) ? box.high.x : box.low.x, (corner & 2) ? box.high.y : box.low.y,
                           (corner & 4) ? box.high.z : box.low.z);
        const double depth = depthOf(p);
        if (depth <= 0.0) ++behind;
        if (depth <= near_) continue;
        const glm::dvec2 w = project(p);
        low = glm::min(low, w);
        high = glm::max(high, w);
    }
    if (behind == 8) return {};
    if (low.x > high.x) return {};
    // A box that reaches the near plane projects without bound: take the whole view.
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 p((corner & 1) ? box.high.x : box.low.x, (corner & 2) ? box.high.y : box.low.y,
                           (corner & 4) ? box.high.z : box.low.z);
        if (depthOf(p) <= near_) return whole;
    }
    PixelRect rect;
    rect.x0 = int(std::clamp(std::floor(low.x) - 1.0, 0.0, double(width_)));
    rect.y0 = int(std::clamp(std::floor(low.y) - 1.0, 0.0, double(height_)));
    rect.x1 = int(std::clamp(std::ceil(high.x) + 1.0, 0.0, double(width_)));
    rect.y1 = int(std::clamp(std::ceil(high.y) + 1.0, 0.0, double(height_)));
    return rect;
}

}  // namespace synvis::raycast
