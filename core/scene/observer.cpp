#include <synvis/observer.hpp>

#include <glm/gtc/matrix_transform.hpp>

namespace synvis {

glm::mat4 Observer::view() const { return glm::lookAt(eye, look_at, up); }

glm::mat4 Observer::projection() const {
    return glm::perspective(glm::radians(fov_y_deg), float(width) / float(height), near_plane, far_plane);
}

glm::mat4 modelViewProjection(const Observer& observer, const glm::mat4& model) {
    const glm::dmat4 mvp = glm::dmat4(observer.projection()) * glm::dmat4(observer.view()) * glm::dmat4(model);
    return glm::mat4(mvp);
}

}  // namespace synvis
