#include "core/query/eye_box.hpp"

#include <limits>

namespace synvis {

EyeBox eyeRelativeBox(const Bounds& bounds, const glm::dmat4& eye_model) {
    EyeBox box;
    if (bounds.empty) return box;
    box.lo = glm::dvec3(std::numeric_limits<double>::max());
    box.hi = glm::dvec3(-std::numeric_limits<double>::max());
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec4 local(corner & 1 ? bounds.hi.x : bounds.lo.x, corner & 2 ? bounds.hi.y : bounds.lo.y,
                               corner & 4 ? bounds.hi.z : bounds.lo.z, 1.0);
        const glm::dvec3 p(eye_model * local);
        box.lo = glm::min(box.lo, p);
        box.hi = glm::max(box.hi, p);
    }
    box.empty = false;
    return box;
}

double nearestDistance(const EyeBox& box) {
    if (box.empty) return 0.0;
    return glm::length(glm::max(glm::max(box.lo, -box.hi), glm::dvec3(0.0)));
}

}  // namespace synvis
