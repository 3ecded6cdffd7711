#include <synvis/observer.hpp>

#include <cmath>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

namespace synvis {

std::string depthRangeProblem(double near, double far) {
    if (!(near > 0.0) || !std::isfinite(near) || !(far > near) || !std::isfinite(far)) {
        std::ostringstream what;
        what << "near (" << near << ") and far (" << far << ") must be finite with 0 < near < far";
        return what.str();
    }
    if (far / near <= kMaxFarOverNear) return {};
    std::ostringstream what;
    what << "far / near = " << far / near << " (near " << near << ", far " << far
         << ") is deeper than a 24-bit depth buffer draws (2^24 = 16777216): every surface beyond near x 2^24 = "
         << near * kMaxFarOverNear
         << " m would get the far plane's depth and not be drawn at all; raise near to at least far / 2^24 = "
         << far / kMaxFarOverNear << " m (or bring far in)";
    return what.str();
}

glm::dmat4 Observer::view() const { return glm::lookAt(eye, look_at, up); }

glm::dmat4 Observer::viewRotation() const { return glm::lookAt(glm::dvec3(0.0), look_at - eye, up); }

glm::dmat4 Observer::projection() const {
    return glm::perspective(glm::radians(double(fov_y_deg)), aspectRatio(), double(near_plane), double(far_plane));
}

glm::dmat4 eyeRelativeModel(const glm::dmat4& model, const glm::dvec3& eye) {
    // translate(-eye) * model, written out so that an affine model's linear part is copied, not
    // multiplied by ones and zeros, and its translation is one subtraction per coordinate.
    glm::dmat4 relative = model;
    for (int c = 0; c < 4; ++c)
        if (model[c].w != 0.0) relative[c] -= glm::dvec4(eye * model[c].w, 0.0);
    return relative;
}

glm::mat4 modelViewProjection(const Observer& observer, const glm::dmat4& model) {
    return glm::mat4(observer.projection() * observer.viewRotation() * eyeRelativeModel(model, observer.eye));
}

}  // namespace synvis
