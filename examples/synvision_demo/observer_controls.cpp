#include "observer_controls.hpp"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace synvis_demo {

namespace {

glm::vec3 forwardOf(const synvis::Observer& o) { return glm::normalize(o.look_at - o.eye); }
glm::vec3 rightOf(const synvis::Observer& o) { return glm::normalize(glm::cross(forwardOf(o), o.up)); }

}  // namespace

void sidestep(synvis::Observer& observer, float metres) {
    const glm::vec3 offset = rightOf(observer) * metres;
    observer.eye += offset;
    observer.look_at += offset;
}

void moveForward(synvis::Observer& observer, float metres) {
    const glm::vec3 offset = forwardOf(observer) * metres;
    observer.eye += offset;
    observer.look_at += offset;
}

void turn(synvis::Observer& observer, float yaw_deg, float pitch_deg) {
    const float distance = glm::length(observer.look_at - observer.eye);
    glm::vec3 forward = forwardOf(observer);
    const glm::vec3 up = glm::normalize(observer.up);
    const glm::mat4 yaw = glm::rotate(glm::mat4(1.0f), glm::radians(-yaw_deg), up);
    forward = glm::vec3(yaw * glm::vec4(forward, 0.0f));
    // Pitch stops short of straight up or down, where lookAt's up vector would be degenerate.
    const float elevation = std::asin(std::clamp(glm::dot(forward, up), -1.0f, 1.0f));
    const float limit = glm::radians(85.0f);
    const float pitch = std::clamp(elevation + glm::radians(pitch_deg), -limit, limit) - elevation;
    const glm::vec3 right = glm::normalize(glm::cross(forward, up));
    forward = glm::vec3(glm::rotate(glm::mat4(1.0f), pitch, right) * glm::vec4(forward, 0.0f));
    observer.look_at = observer.eye + glm::normalize(forward) * distance;
}

float stepFor(const synvis::Observer& observer) {
    return std::max(0.1f, glm::length(observer.look_at - observer.eye) / 100.0f);
}

}  // namespace synvis_demo
