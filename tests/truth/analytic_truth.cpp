// The geometry of the analytic truth. Each rectangle is clipped to the depth range [near, far] in
// world space, projected exactly with the truth's own camera, and each pixel centre is tested
// against the projected convex polygons; the plane of the front-most one decides visibility.
#include "tests/truth/analytic_truth.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "tests/truth/pinhole_camera.hpp"

namespace synvis::truth {

PlanarShape rectangle(std::string name, glm::dvec3 centre, glm::dvec2 half_extents, bool target,
                      glm::dvec3 rotation_deg) {
    PlanarShape s;
    s.kind = PlanarShape::Kind::Rectangle;
    s.name = std::move(name);
    s.centre = centre;
    s.half_extents = glm::dvec3(half_extents, 0.0);
    s.rotation_deg = rotation_deg;
    s.target = target;
    return s;
}

PlanarShape box(std::string name, glm::dvec3 centre, glm::dvec3 half_extents, bool target,
                glm::dvec3 rotation_deg) {
    PlanarShape s = rectangle(std::move(name), centre, glm::dvec2(half_extents), target, rotation_deg);
    s.kind = PlanarShape::Kind::Box;
    s.half_extents = half_extents;
    return s;
}

glm::dmat3 rotationXYZ(const glm::dvec3& degrees) {
    const double to_radians = std::acos(-1.0) / 180.0;
    const double cx = std::cos(degrees.x * to_radians), sx = std::sin(degrees.x * to_radians);
    const double cy = std::cos(degrees.y * to_radians), sy = std::sin(degrees.y * to_radians);
    const double cz = std::cos(degrees.z * to_radians), sz = std::sin(degrees.z * to_radians);
    // glm matrices are column-major: each glm::dvec3 below is a column.
    const glm::dmat3 rx(glm::dvec3(1, 0, 0), glm::dvec3(0, cx, sx), glm::dvec3(0, -sx, cx));
    const glm::dmat3 ry(glm::dvec3(cy, 0, -sy), glm::dvec3(0, 1, 0), glm::dvec3(sy, 0, cy));
    const glm::dmat3 rz(glm::dvec3(cz, sz, 0), glm::dvec3(-sz, cz, 0), glm::dvec3(0, 0, 1));
    return rz * ry * rx;
}

namespace {

constexpr int kObstacle = -1;
constexpr int kBackground = -2;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A rectangle in world space: corners centre +- u +- v. owner: target index or kObstacle.
struct WorldRectangle {
    glm::dvec3 centre, u, v;
    int owner = kObstacle;
};

std::vector<WorldRectangle> worldRectangles(const PlanarScene& scene) {
    std::vector<WorldRectangle> out;
    int next_target = 0;
    for (const PlanarShape& shape : scene.shapes) {
        const int owner = shape.target ? next_target++ : kObstacle;
        const glm::dmat3 r = rotationXYZ(shape.rotation_deg);
        const glm::dvec3 ax = r[0] * shape.half_extents.x;
        const glm::dvec3 ay = r[1] * shape.half_extents.y;
        const glm::dvec3 az = r[2] * shape.half_extents.z;
        if (shape.kind == PlanarShape::Kind::Rectangle) {
            out.push_back({shape.centre, ax, ay, owner});
            continue;
        }
        for (double side : {-1.0, 1.0}) {
            out.push_back({shape.centre + side * ax, ay, az, owner});
            out.push_back({shape.centre + side * ay, ax, az, owner});
            out.push_back({shape.centre + side * az, ax, ay, owner});
        }
    }
    return out;
}

// Keeps the part of a convex polygon where signedDistance(vertex) >= 0 (Sutherland-Hodgman).
template <class SignedDistance>
std::vector<glm::dvec3> clipPolygon(const std::vector<glm::dvec3>& polygon, SignedDistance signedDistance) {
    std::vector<glm::dvec3> out;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const glm::dvec3& a = polygon[i];
        const glm::dvec3& b = polygon[(i + 1) % polygon.size()];
        const double da = signedDistance(a), db = signedDistance(b);
        if (da >= 0.0) out.push_back(a);
        if ((da >= 0.0) != (db >= 0.0)) out.push_back(a + (b - a) * (da / (da - db)));
    }
    return out;
}

// A rectangle as the camera sees it: the projection of its part within [near, far].
struct ScreenPolygon {
    int owner = kObstacle;
    std::vector<glm::dvec2> vertices;  // convex, in pixels
    double orientation = 0.0;          // sign of the signed area; 0: seen edge-on, no interior
    glm::dvec3 plane_point, plane_normal;
    glm::dvec2 low, high;  // bounding box, for quick rejection
};

std::vector<ScreenPolygon> screenPolygons(const std::vector<WorldRectangle>& rectangles,
                                          const PinholeCamera& camera) {
    std::vector<ScreenPolygon> out;
    for (const WorldRectangle& r : rectangles) {
        std::vector<glm::dvec3> polygon = {r.centre - r.u - r.v, r.centre + r.u - r.v, r.centre + r.u + r.v,
                                           r.centre - r.u + r.v};
        polygon = clipPolygon(polygon, [&](const glm::dvec3& p) { return camera.depthOf(p) - camera.nearDepth(); });
        polygon = clipPolygon(polygon, [&](const glm::dvec3& p) { return camera.farDepth() - camera.depthOf(p); });
        if (polygon.size() < 3) continue;
        ScreenPolygon s;
        s.owner = r.owner;
        s.plane_point = r.centre;
        s.plane_normal = glm::cross(r.u, r.v);
        double twice_area = 0.0;
        for (const glm::dvec3& p : polygon) s.vertices.push_back(camera.project(p));
        for (std::size_t i = 0; i < s.vertices.size(); ++i) {
            const glm::dvec2& a = s.vertices[i];
            const glm::dvec2& b = s.vertices[(i + 1) % s.vertices.size()];
            twice_area += a.x * b.y - a.y * b.x;
        }
        s.orientation = std::abs(twice_area) < 1e-12 ? 0.0 : (twice_area > 0.0 ? 1.0 : -1.0);
        s.low = s.high = s.vertices[0];
        for (const glm::dvec2& v : s.vertices) {
            s.low = glm::min(s.low, v);
            s.high = glm::max(s.high, v);
        }
        out.push_back(std::move(s));
    }
    return out;
}

enum class Coverage { Outside, Edge, Inside };

struct PixelTest {
    Coverage coverage = Coverage::Outside;
    bool exactly_inside = false;  // the centre is inside in exact arithmetic (boundary included)
};

double distanceToSegment(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b) {
    const glm::dvec2 ab = b - a;
    const double length2 = glm::dot(ab, ab);
    const double s = length2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
    const glm::dvec2 d = p - (a + s * ab);
    return std::sqrt(glm::dot(d, d));
}

PixelTest testPixel(const ScreenPolygon& polygon, const glm::dvec2& p, double epsilon) {
    PixelTest result;
    bool inside = polygon.orientation != 0.0;
    double boundary_distance = kInfinity;
    const std::size_t n = polygon.vertices.size();
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec2& a = polygon.vertices[i];
        const glm::dvec2& b = polygon.vertices[(i + 1) % n];
        const glm::dvec2 e = b - a, ap = p - a;
        if (polygon.orientation * (e.x * ap.y - e.y * ap.x) < 0.0) inside = false;
        boundary_distance = std::min(boundary_distance, distanceToSegment(p, a, b));
    }
    result.exactly_inside = inside;
    if (boundary_distance <= epsilon)
        result.coverage = Coverage::Edge;
    else if (inside)
        result.coverage = Coverage::Inside;
    return result;
}

// Ray parameter (= depth along the view axis) where the ray meets the polygon's plane; NaN edge-on.
double hitDepth(const ScreenPolygon& polygon, const Ray& ray) {
    const double along = glm::dot(polygon.plane_normal, ray.direction);
    const double scale = std::sqrt(glm::dot(polygon.plane_normal, polygon.plane_normal) *
                                   glm::dot(ray.direction, ray.direction));
    if (std::abs(along) <= 1e-12 * scale) return kNaN;
    return glm::dot(polygon.plane_normal, polygon.plane_point - ray.origin) / along;
}

struct Hit {
    int owner;
    PixelTest test;
    double depth;
};

}  // namespace

TruthCounts analyticTruth(const PlanarScene& scene, const AnalyticOptions& options) {
    const PinholeCamera camera(scene.observer);
    const std::vector<ScreenPolygon> polygons = screenPolygons(worldRectangles(scene), camera);

    TruthCounts counts;
    counts.width = camera.width();
    counts.height = camera.height();
    for (const PlanarShape& shape : scene.shapes)
        if (shape.target) counts.targets.push_back({shape.name});
    const int target_count = int(counts.targets.size());

    // GL's window depth of a point at view depth t, in [0, 1].
    const double n = camera.nearDepth(), f = camera.farDepth();
    const auto windowDepth = [&](double t) { return f / (f - n) * (1.0 - n / t); };
    const double eps = options.edge_epsilon_px;

    std::vector<Hit> hits;
    std::vector<int> candidates;
    for (int y = 0; y < camera.height(); ++y) {
        for (int x = 0; x < camera.width(); ++x) {
            const glm::dvec2 centre(x + 0.5, y + 0.5);
            const Ray ray = camera.pixelCentreRay(x, y);
            hits.clear();
            for (const ScreenPolygon& polygon : polygons) {
                if (centre.x < polygon.low.x - eps || centre.x > polygon.high.x + eps ||
                    centre.y < polygon.low.y - eps || centre.y > polygon.high.y + eps)
                    continue;
                const PixelTest test = testPixel(polygon, centre, eps);
                if (test.coverage == Coverage::Outside) continue;
                hits.push_back({polygon.owner, test, hitDepth(polygon, ray)});
            }

            // Total: each target alone. Certain when one of its faces holds the centre with margin.
            for (int k = 0; k < target_count; ++k) {
                bool exact = false, certain = false, near_edge = false;
                for (const Hit& h : hits) {
                    if (h.owner != k) continue;
                    exact |= h.test.exactly_inside;
                    certain |= h.test.coverage == Coverage::Inside;
                    near_edge |= h.test.coverage == Coverage::Edge;
                }
                counts.targets[k].total += exact ? 1 : 0;
                counts.targets[k].total_ambiguous += (!certain && near_edge) ? 1 : 0;
            }

            // Visible: the owner of the nearest exact hit.
            int front_owner = kBackground;
            double front_depth = kInfinity;
            double certain_depth = kInfinity;  // nearest hit that holds the centre with margin
            for (const Hit& h : hits) {
                if (std::isnan(h.depth)) continue;
                if (h.test.exactly_inside && h.depth < front_depth) {
                    front_depth = h.depth;
                    front_owner = h.owner;
                }
                if (h.test.coverage == Coverage::Inside) certain_depth = std::min(certain_depth, h.depth);
            }
            if (front_owner >= 0) ++counts.targets[front_owner].visible;

            // Every owner that could be front-most: a hit near its edge or tied in depth with the
            // certain front-most hit, or the background where no hit is certain.
            candidates.clear();
            if (certain_depth == kInfinity) candidates.push_back(kBackground);
            const double certain_window_depth = certain_depth == kInfinity ? kInfinity : windowDepth(certain_depth);
            for (const Hit& h : hits) {
                if (h.test.coverage == Coverage::Outside) continue;
                const bool could_be_in_front =
                    std::isnan(h.depth) || windowDepth(h.depth) <= certain_window_depth + options.depth_epsilon;
                if (could_be_in_front && std::find(candidates.begin(), candidates.end(), h.owner) == candidates.end())
                    candidates.push_back(h.owner);
            }
            if (candidates.size() > 1)
                for (int owner : candidates)
                    if (owner >= 0) ++counts.targets[owner].visible_ambiguous;
        }
    }
    return counts;
}

}  // namespace synvis::truth
