// Rays through an observer's window, following docs/design.md's camera contract: view =
// glm::lookAt(eye, look_at, up), projection = glm::perspective(fov_y, width / height, near, far), pixel
// (x, y) sampled at (x + 0.5, y + 0.5) with y = 0 the bottom row. Evaluated in double precision.
#pragma once
#include <glm/glm.hpp>

#include <synvis/observer.hpp>

#include "raycast/embree_scene.hpp"

namespace synvis::raycast {

// Pixels [x0, x1) x [y0, y1); empty when x0 >= x1 or y0 >= y1.
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x0 >= x1 || y0 >= y1; }
    long long area() const { return empty() ? 0 : (long long)(x1 - x0) * (y1 - y0); }
};

class ViewRays {
public:
    // `origin`: the world point the rays' scene is stored relative to (EmbreeScene::origin()); the
    // rays start at float(eye - origin), their directions are the world's.
    explicit ViewRays(const Observer& observer, const glm::dvec3& origin = glm::dvec3(0.0));

    int width() const { return width_; }
    int height() const { return height_; }
    const glm::dvec3& eye() const { return eye_; }

    // The ray through window point (px, py); its view-axis component is 1, so t is the depth GL
    // clips, and t runs from the near plane to the far plane.
    RaySpec through(double px, double py) const;
    // The world direction through window point (px, py), not normalised (view-axis component 1).
    glm::dvec3 direction(double px, double py) const;
    // Window coordinates of a world point in front of the eye.
    glm::dvec2 project(const glm::dvec3& world) const;
    // Depth of a world point along the view axis.
    double depthOf(const glm::dvec3& world) const;

    // The pixels a box can cover: its 8 corners projected, widened by one pixel, clipped to the view;
    // the whole view when the box reaches the near plane, empty when it lies wholly behind the eye.
    PixelRect screenRect(const Bounds& box) const;

private:
    glm::dvec3 eye_, forward_, right_, up_;
    glm::dvec3 origin_{0.0};
    double x_scale_ = 1.0, y_scale_ = 1.0;  // projection[0][0] and [1][1]
    int width_ = 1, height_ = 1;
    double near_ = 0.1, far_ = 1.0;
};

}  // namespace synvis::raycast
