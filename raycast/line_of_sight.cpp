#include "raycast/line_of_sight.hpp"

#include <algorithm>

#include "raycast/view_rays.hpp"

namespace synvis::raycast {

namespace {

glm::dvec3 corner(const Bounds& box, int i) {
    return {(i & 1) ? box.high.x : box.low.x, (i & 2) ? box.high.y : box.low.y, (i & 4) ? box.high.z : box.low.z};
}

}  // namespace

const std::vector<LineOfSightTest>& classicLineOfSightTests() {
    static const std::vector<LineOfSightTest> tests = {
        {"1 ray", 1, 1}, {"5 rays", 5, 3}, {"12 rays 8-of-12", 12, 8}};
    return tests;
}

std::vector<glm::dvec3> lineOfSightDirections(const Bounds& box, const Observer& observer, int rays) {
    if (box.empty) return {};
    // The camera's frame, from the same contract as the pixel rays (ViewRays).
    const ViewRays view(observer);
    const glm::dvec3 forward = view.direction(0.5 * observer.width, 0.5 * observer.height);
    const glm::dvec3 right = view.direction(0.5 * observer.width + 1.0, 0.5 * observer.height) - forward;
    const glm::dvec3 up = view.direction(0.5 * observer.width, 0.5 * observer.height + 1.0) - forward;
    // Tangent-plane coordinates (a, b) at depth 1, in units of `right` and `up`.
    const double rr = glm::dot(right, right), uu = glm::dot(up, up);
    double a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
    for (int i = 0; i < 8; ++i) {
        const glm::dvec3 d = corner(box, i) - view.eye();
        const double depth = view.depthOf(corner(box, i));
        if (depth <= 1e-9) continue;  // a corner at or behind the eye says nothing about direction
        const double a = glm::dot(d, right) / (rr * depth), b = glm::dot(d, up) / (uu * depth);
        a0 = std::min(a0, a), a1 = std::max(a1, a), b0 = std::min(b0, b), b1 = std::max(b1, b);
    }
    if (a0 > a1) return {};
    const auto at = [&](double fa, double fb) { return forward + (a0 + fa * (a1 - a0)) * right + (b0 + fb * (b1 - b0)) * up; };
    std::vector<glm::dvec3> directions;
    if (rays == 1) {
        directions.push_back(at(0.5, 0.5));
    } else if (rays == 5) {
        directions = {at(0.5, 0.5), at(0.25, 0.5), at(0.75, 0.5), at(0.5, 0.25), at(0.5, 0.75)};
    } else {
        // Widths in pixels at depth 1 decide the grid's orientation.
        const bool wide = (a1 - a0) * std::sqrt(rr) > (b1 - b0) * std::sqrt(uu);
        const int columns = wide ? 4 : 3, rows = wide ? 3 : 4;
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < columns; ++c) directions.push_back(at((c + 0.5) / columns, (r + 0.5) / rows));
    }
    return directions;
}

std::vector<LineOfSightTarget> lineOfSight(const EmbreeScene& scene, const Observer& observer,
                                           const LineOfSightTest& test) {
    const ViewRays view(observer);
    std::vector<LineOfSightTarget> results;
    for (int object : scene.targets()) {
        LineOfSightTarget result;
        result.name = scene.scene().objects[std::size_t(object)].name;
        const Bounds& box = scene.bounds(object);
        double far_depth = 0.0;
        for (int i = 0; i < 8 && !box.empty; ++i) far_depth = std::max(far_depth, view.depthOf(corner(box, i)));
        for (const glm::dvec3& direction : lineOfSightDirections(box, observer, test.rays)) {
            RaySpec ray;
            ray.origin = glm::vec3(view.eye() - scene.origin());
            ray.direction = glm::vec3(direction);  // view-axis component 1: t is depth
            ray.t_near = 0.0f;
            ray.t_far = float(far_depth * (1.0 + 1e-6));
            const RayHit hit = scene.intersect(ray);
            ++result.cast;
            if (hit.object == object || hit.object < 0) {
                ++result.passing;
                if (hit.through_translucent) ++result.through_translucent;
            }
        }
        result.visible_fraction = result.cast ? double(result.passing) / result.cast : 0.0;
        result.visible = result.cast > 0 && result.passing >= test.threshold;
        results.push_back(result);
    }
    return results;
}

}  // namespace synvis::raycast
