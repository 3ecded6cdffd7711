// An object's bounding box as seen from its observer's eye, in double: the eye at the origin
// (eyeRelativeModel), so a distance is the same at a geocentric offset as at the origin.
#pragma once
#include <glm/glm.hpp>

#include "core/query/screen_rect.hpp"

namespace synvis {

struct EyeBox {
    glm::dvec3 lo{0.0}, hi{0.0};
    bool empty = true;
};

// The axis-aligned bounds of the model-space box's eight corners through `eye_model`.
EyeBox eyeRelativeBox(const Bounds& bounds, const glm::dmat4& eye_model);

// From the eye (the origin) to the box's nearest point; 0 when the eye is inside.
double nearestDistance(const EyeBox& box);

}  // namespace synvis
