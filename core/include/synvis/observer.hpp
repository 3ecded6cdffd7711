// The observer's eye and the camera/pixel contract of DESIGN.md.
#pragma once
#include <string>

#include <glm/glm.hpp>

namespace synvis {

struct Observer {
    std::string name = "eye";
    glm::vec3 eye{0.0f, 0.0f, -100.0f};
    glm::vec3 look_at{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fov_y_deg = 60.0f;
    int width = 512;
    int height = 512;
    float near_plane = 0.1f;
    float far_plane = 5000.0f;
    // Metres; a target whose bounding box lies wholly farther is "out_of_range" and costs nothing.
    // 0: no limit.
    float range = 0.0f;
    // The projection's width / height; 0 (the default): width / height. A supersampled query draws
    // the observer at sx x sy samples per pixel (a 2x1 grid among them) and keeps its pixels' aspect.
    float aspect = 0.0f;

    // glm::lookAt(eye, look_at, up) and glm::perspective(radians(fov_y_deg), width/height, near, far).
    glm::mat4 view() const;
    glm::mat4 projection() const;
};

// The deepest view a 24-bit depth buffer draws whole: beyond near x 2^24 a surface's depth rounds to
// the far plane's (1.0), which the cleared buffer already holds, so it fails the depth test and is
// not drawn at all. Every back end's depth is 24 bits. A query first pulls near and far in to what it
// draws; where far / near is still above this, it is refused.
constexpr double kMaxFarOverNear = 16777216.0;  // 2^24
// Why these near and far cannot be drawn with, naming the limit and the fix; "" when they can.
std::string depthRangeProblem(double near_plane, double far_plane);

// proj * view * model, computed in double and rounded once, so every back end transforms
// vertices by the very same float matrix (identical coverage across back ends).
glm::mat4 modelViewProjection(const Observer& observer, const glm::mat4& model);

}  // namespace synvis
