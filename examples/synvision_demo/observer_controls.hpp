// Moving the observer from the keyboard and mouse: the eye and the point it looks at move together,
// so a sidestep keeps the view direction (the thesis demo's a/d).
#pragma once
#include <synvis/observer.hpp>

namespace synvis_demo {

void sidestep(synvis::Observer& observer, float metres);      // + to the right
void moveForward(synvis::Observer& observer, float metres);   // + along the view direction
void turn(synvis::Observer& observer, float yaw_deg, float pitch_deg);  // + right, + up

// A step that suits the scene: a hundredth of the distance to the point looked at (at least 0.1 m).
float stepFor(const synvis::Observer& observer);

}  // namespace synvis_demo
