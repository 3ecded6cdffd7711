// The observer's eye and the camera/pixel contract of docs/design.md.
#pragma once
#include <string>

#include <glm/glm.hpp>

namespace synvis {

// Positions are double, as world coordinates are (Object::model): a float holds a geocentric
// coordinate (millions of metres) only to half a metre.
struct Observer {
    std::string name = "eye";
    glm::dvec3 eye{0.0, 0.0, -100.0};
    glm::dvec3 look_at{0.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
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
    double aspect = 0.0;

    // glm::lookAt(eye, look_at, up) and glm::perspective(radians(fov_y_deg), width/height, near, far),
    // in double.
    glm::dmat4 view() const;
    glm::dmat4 projection() const;
    // The projection's width / height: `aspect` where set, else width / height.
    double aspectRatio() const { return aspect > 0.0 ? aspect : double(width) / double(height); }
    // view() with the eye at the origin: the rotation alone, which eye-relative models go through.
    glm::dmat4 viewRotation() const;
};

// The deepest view a 24-bit depth buffer draws whole: beyond near x 2^24 a surface's depth rounds to
// the far plane's (1.0), which the cleared buffer already holds, so it fails the depth test and is
// not drawn at all. Every back end's depth is 24 bits. A query first pulls near and far in to what it
// draws; where far / near is still above this, it is refused.
constexpr double kMaxFarOverNear = 16777216.0;  // 2^24
// Why these near and far cannot be drawn with, naming the limit and the fix; "" when they can.
std::string depthRangeProblem(double near_plane, double far_plane);

// The model with `eye` subtracted from its translation, in double: the object as seen from an eye
// at the origin. Nothing is ever formed in world coordinates in float, so a world moved by a
// geocentric offset draws as it does at the origin. Where the model's translation and the eye are
// exact in double both before and after the offset (multiples of 2^-29 m below 2^24 m, for
// instance), the subtraction is exact too, and every count is bit-identical to the origin's.
glm::dmat4 eyeRelativeModel(const glm::dmat4& model, const glm::dvec3& eye);

// proj * viewRotation * eyeRelativeModel, computed in double and rounded once, so every back end
// transforms vertices by the very same float matrix (identical coverage across back ends).
glm::mat4 modelViewProjection(const Observer& observer, const glm::dmat4& model);

}  // namespace synvis
