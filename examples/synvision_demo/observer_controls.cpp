#include "observer_controls.hpp"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace synvis_demo {

namespace {

// In double, as the observer's position is.
glm::dvec3 forwardOf(const synvis::Observer& o) { return glm::normalize(o.look_at - o.eye); }
glm::dvec3 rightOf(const synvis::Observer& o) { return glm::normalize(glm::cross(forwardOf(o), o.up)); }

}  // namespace

void sidestep(synvis::Observer& observer, float metres) {
    const glm::dvec3 offset = rightOf(observer) * double(metres);
    observer.eye += offset;
    observer.look_at += offset;
}

void moveForward(synvis::Observer& observer, float metres) {
    const glm::dvec3 offset = forwardOf(observer) * double(metres);
    observer.eye += offset;
    observer.look_at += offset;
}

void turn(synvis::Observer& observer, float yaw_deg, float pitch_deg) {
    const double distance = glm::length(observer.look_at - observer.eye);
    glm::dvec3 forward = forwardOf(observer);
    const glm::dvec3 up = glm::normalize(observer.up);
    const glm::dmat4 yaw = glm::rotate(glm::dmat4(1.0), glm::radians(-double(yaw_deg)), up);
    forward = glm::dvec3(yaw * glm::dvec4(forward, 0.0));
    // Pitch stops short of straight up or down, where lookAt's up vector would be degenerate.
    const double elevation = std::asin(std::clamp(glm::dot(forward, up), -1.0, 1.0));
    const double limit = glm::radians(85.0);
    const double pitch = std::clamp(elevation + glm::radians(double(pitch_deg)), -limit, limit) - elevation;
    const glm::dvec3 right = glm::normalize(glm::cross(forward, up));
    forward = glm::dvec3(glm::rotate(glm::dmat4(1.0), pitch, right) * glm::dvec4(forward, 0.0));
    observer.look_at = observer.eye + glm::normalize(forward) * distance;
}

float stepFor(const synvis::Observer& observer) {
    return std::max(0.1f, float(glm::length(observer.look_at - observer.eye) / 100.0));
}

}  // namespace synvis_demo
