// The observers the tests stand at: an eye looking at a point, y up, in one call.
// Header-only: the build compiles tests/*.cpp and tests/truth/*.cpp only.
#pragma once
#include <string>
#include <utility>

#include <glm/glm.hpp>

#include <synvis/observer.hpp>

namespace synvis::testing {

inline Observer observerLookingAt(glm::vec3 eye, glm::vec3 look_at, float fov_y_deg, int width, int height,
                                  float near_plane, float far_plane, std::string name = "eye") {
    Observer o;
    o.name = std::move(name);
    o.eye = eye;
    o.look_at = look_at;
    o.up = {0.0f, 1.0f, 0.0f};
    o.fov_y_deg = fov_y_deg;
    o.width = width;
    o.height = height;
    o.near_plane = near_plane;
    o.far_plane = far_plane;
    return o;
}

}  // namespace synvis::testing
