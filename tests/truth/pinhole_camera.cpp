#include "tests/truth/pinhole_camera.hpp"

#include <cassert>
#include <cmath>

namespace synvis::truth {

namespace {

glm::dvec3 normalised(const glm::dvec3& v) { return v / std::sqrt(glm::dot(v, v)); }

}  // namespace

PinholeCamera::PinholeCamera(const Observer& observer)
    : eye_(observer.eye),
      width_(observer.width),
      height_(observer.height),
      near_(observer.near_plane),
      far_(observer.far_plane) {
    assert(width_ > 0 && height_ > 0);
    // lookAt's frame: forward towards look_at, right = forward x up, and the camera's up completes it.
    forward_ = normalised(glm::dvec3(observer.look_at) - eye_);
    right_ = normalised(glm::cross(forward_, glm::dvec3(observer.up)));
    up_ = glm::cross(right_, forward_);
    const double pi = std::acos(-1.0);
    half_height_ = std::tan(double(observer.fov_y_deg) * pi / 360.0);
    half_width_ = half_height_ * double(width_) / double(height_);
}

Ray PinholeCamera::rayThrough(double px, double py) const {
    // Window -> normalised device coordinates in [-1, 1], then onto the image plane at depth 1.
    const double ndc_x = 2.0 * px / width_ - 1.0;
    const double ndc_y = 2.0 * py / height_ - 1.0;
    Ray ray;
    ray.origin = eye_;
    ray.direction = forward_ + (ndc_x * half_width_) * right_ + (ndc_y * half_height_) * up_;
    return ray;
}

double PinholeCamera::depthOf(const glm::dvec3& world) const { return glm::dot(world - eye_, forward_); }

glm::dvec2 PinholeCamera::project(const glm::dvec3& world) const {
    const glm::dvec3 d = world - eye_;
    const double depth = glm::dot(d, forward_);
    const double ndc_x = glm::dot(d, right_) / (depth * half_width_);
    const double ndc_y = glm::dot(d, up_) / (depth * half_height_);
    return {(ndc_x + 1.0) * 0.5 * width_, (ndc_y + 1.0) * 0.5 * height_};
}

}  // namespace synvis::truth
