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

glm::mat4 Observer::view() const { return glm::lookAt(eye, look_at, up); }

glm::mat4 Observer::projection() const {
    const float drawn_aspect = aspect > 0.0f ? aspect : float(width) / float(height);
    return glm::perspective(glm::radians(fov_y_deg), drawn_aspect, near_plane, far_plane);
}

glm::mat4 modelViewProjection(const Observer& observer, const glm::mat4& model) {
    const glm::dmat4 mvp = glm::dmat4(observer.projection()) * glm::dmat4(observer.view()) * glm::dmat4(model);
    return glm::mat4(mvp);
}

}  // namespace synvis
