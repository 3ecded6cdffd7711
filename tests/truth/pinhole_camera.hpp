// The ground truth's own camera: built from an Observer's fields in double precision, following the
// camera contract of docs/design.md (glm::lookAt + glm::perspective conventions) without calling them, so
// the truth does not inherit a mistake of the code it checks.
#pragma once
#include <glm/glm.hpp>

#include <synvis/observer.hpp>

namespace synvis::truth {

struct Ray {
    glm::dvec3 origin{0.0};
    // Not normalised: its component along the view axis is 1, so the ray parameter t is the depth of
    // the point along the view axis, the quantity GL's near and far planes clip.
    glm::dvec3 direction{0.0, 0.0, -1.0};

    glm::dvec3 at(double t) const { return origin + t * direction; }
};

class PinholeCamera {
public:
    explicit PinholeCamera(const Observer& observer);

    int width() const { return width_; }
    int height() const { return height_; }
    double nearDepth() const { return near_; }
    double farDepth() const { return far_; }
    const glm::dvec3& eye() const { return eye_; }
    const glm::dvec3& forward() const { return forward_; }

    // The ray through window point (px, py), in pixels, y up from the bottom edge of the image.
    Ray rayThrough(double px, double py) const;
    // Pixel (x, y) is sampled at its centre (x + 0.5, y + 0.5); y = 0 is the bottom row.
    Ray pixelCentreRay(int x, int y) const { return rayThrough(x + 0.5, y + 0.5); }

    // Depth of a world point along the view axis (positive in front of the eye).
    double depthOf(const glm::dvec3& world) const;
    // Window coordinates in pixels of a world point in front of the eye (depthOf(world) > 0).
    glm::dvec2 project(const glm::dvec3& world) const;

private:
    glm::dvec3 eye_, forward_, right_, up_;
    double half_height_ = 1.0;  // tan(fov_y / 2): the image plane's half-extent at depth 1
    double half_width_ = 1.0;   // aspect * half_height_
    int width_ = 1, height_ = 1;
    double near_ = 0.1, far_ = 1.0;
};

}  // namespace synvis::truth
