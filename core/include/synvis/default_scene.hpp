// The built-in scene (after the 2004 thesis demo): a backdrop, the ground, a wall and a figure target.
#pragma once
#include <synvis/scene.hpp>

namespace synvis {

// One observer "eye" at (eye_x, 0, -100) looking at the origin (up +Y, 60 degrees, 512x512, near 0.1,
// far 5000). The target "figure" (5.65 wide, 18 tall, feet on the ground at the origin) is fully
// visible at eye_x = 0, about half hidden by the wall "obstacle" at eye_x = 5, and fully hidden
// for eye_x from about 10 to 30 (20 is the middle). Geometry and colours: default_scene.cpp.
Scene defaultScene(float eye_x = 0.0f);

}  // namespace synvis
