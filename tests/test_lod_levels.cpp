// Levels of detail without GL: the closest-point and grid distance against brute force, every
// level's stated error against the real deviation found at random points on both surfaces (brute
// force over every triangle, no grid), and the level choice against distances worked by hand.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "core/lod/level_choice.hpp"
#include "core/lod/mesh_levels.hpp"
#include "core/lod/surface_distance.hpp"
#include "core/scene/mesh_primitives.hpp"
#include "core/scene/obj_loader.hpp"

using namespace synvis;

namespace {

const std::string kModelDir = SYNVIS_SOURCE_DIR "/data/models";

glm::dvec3 vertex(const MeshData& mesh, const std::vector<std::uint32_t>& indices, std::size_t i) {
    return glm::dvec3(mesh.positions[indices[i]]);
}

// A uniformly random point on a random triangle (chosen by area).
glm::dvec3 randomSurfacePoint(const MeshData& mesh, const std::vector<std::uint32_t>& indices,
                              const std::vector<double>& cumulative_area, std::mt19937_64& rng) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double pick = unit(rng) * cumulative_area.back();
    const std::size_t t = std::size_t(std::lower_bound(cumulative_area.begin(), cumulative_area.end(), pick) -
                                      cumulative_area.begin());
    double u = unit(rng), v = unit(rng);
    if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
    const glm::dvec3 a = vertex(mesh, indices, 3 * t), b = vertex(mesh, indices, 3 * t + 1),
                     c = vertex(mesh, indices, 3 * t + 2);
    return a + (b - a) * u + (c - a) * v;
}

std::vector<double> cumulativeArea(const MeshData& mesh, const std::vector<std::uint32_t>& indices) {
    std::vector<double> sums;
    double sum = 0.0;
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        const glm::dvec3 a = vertex(mesh, indices, t), b = vertex(mesh, indices, t + 1), c = vertex(mesh, indices, t + 2);
        sum += 0.5 * glm::length(glm::cross(b - a, c - a));
        sums.push_back(sum);
    }
    return sums;
}

double bruteForceDistance(const MeshData& mesh, const std::vector<std::uint32_t>& indices, const glm::dvec3& p) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        const glm::dvec3 q = closestPointOnTriangle(p, vertex(mesh, indices, t), vertex(mesh, indices, t + 1),
                                                    vertex(mesh, indices, t + 2));
        best = std::min(best, glm::length(q - p));
    }
    return best;
}

// The largest deviation found at `samples` random points of each surface from the other.
double sampledDeviation(const MeshData& mesh, const std::vector<std::uint32_t>& level, int samples, unsigned seed) {
    std::mt19937_64 rng(seed);
    const std::vector<double> full_area = cumulativeArea(mesh, mesh.indices), level_area = cumulativeArea(mesh, level);
    double worst = 0.0;
    for (int i = 0; i < samples; ++i) {
        worst = std::max(worst, bruteForceDistance(mesh, level, randomSurfacePoint(mesh, mesh.indices, full_area, rng)));
        worst = std::max(worst, bruteForceDistance(mesh, mesh.indices, randomSurfacePoint(mesh, level, level_area, rng)));
    }
    return worst;
}

void checkLevels(const MeshData& mesh, int samples) {
    const MeshLevels levels = buildMeshLevels(mesh);
    MESSAGE(mesh.name, ": ", levels.count() - 1, " coarser levels in ", levels.build_ms, " ms");
    REQUIRE(levels.count() >= 4);
    std::size_t previous_triangles = mesh.triangleCount();
    double previous_error = 0.0;
    for (int level = 1; level < levels.count(); ++level) {
        const std::vector<std::uint32_t>& indices = levelIndices(mesh, levels, level);
        const double stated = levelError(levels, level);
        const double found = sampledDeviation(mesh, indices, samples, unsigned(level));
        MESSAGE("  level ", level, ": ", indices.size() / 3, " triangles, stated error ", stated, ", found ", found);
        CAPTURE(level);
        CHECK(indices.size() / 3 < previous_triangles);
        CHECK(indices.size() / 3 >= kMinLevelTriangles);
        CHECK(stated >= previous_error);
        CHECK(found <= stated);
        for (std::uint32_t i : indices) REQUIRE(i < mesh.positions.size());
        previous_triangles = indices.size() / 3;
        previous_error = stated;
    }
}

}  // namespace

TEST_SUITE("lod") {

TEST_CASE("the closest point on a triangle is as near as the nearest of a dense sampling, and on it") {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> coord(-2.0, 2.0);
    for (int trial = 0; trial < 200; ++trial) {
        const glm::dvec3 a(coord(rng), coord(rng), coord(rng)), b(coord(rng), coord(rng), coord(rng)),
            c(coord(rng), coord(rng), coord(rng)), p(coord(rng), coord(rng), coord(rng));
        const glm::dvec3 q = closestPointOnTriangle(p, a, b, c);
        // q lies in the triangle: its barycentric coordinates are all non-negative.
        const glm::dvec3 n = glm::cross(b - a, c - a);
        const double area2 = glm::dot(n, n);
        const double u = glm::dot(glm::cross(c - b, q - b), n) / area2, v = glm::dot(glm::cross(a - c, q - c), n) / area2;
        CHECK(u >= -1e-9);
        CHECK(v >= -1e-9);
        CHECK(1.0 - u - v >= -1e-9);
        const int k = 120;
        double sampled = std::numeric_limits<double>::infinity();
        for (int i = 0; i <= k; ++i)
            for (int j = 0; j <= k - i; ++j)
                sampled = std::min(sampled, glm::length(a + (b - a) * (double(i) / k) + (c - a) * (double(j) / k) - p));
        CHECK(glm::length(q - p) <= sampled + 1e-12);
        CHECK(glm::length(q - p) >= sampled - 0.6 * std::sqrt(std::max({glm::dot(b - a, b - a), glm::dot(c - a, c - a),
                                                                        glm::dot(c - b, c - b)})) / k);
    }
}

TEST_CASE("the grid's distance equals the brute-force distance, inside and outside its box") {
    const MeshData sphere = makeSphere(1.0f, 48);
    const SurfaceDistance grid(sphere.positions, sphere.indices);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> coord(-3.0, 3.0);
    for (int trial = 0; trial < 300; ++trial) {
        const glm::dvec3 p(coord(rng), coord(rng), coord(rng));
        CHECK(grid.distance(p) == doctest::Approx(bruteForceDistance(sphere, sphere.indices, p)).epsilon(1e-12));
    }
    const std::vector<std::uint32_t> none;
    CHECK(std::isinf(SurfaceDistance(sphere.positions, none).distance({0, 0, 0})));
}

TEST_CASE("a small mesh gets no coarser levels; level 0 is the mesh itself") {
    const MeshData box = makeBox({1, 2, 3});
    const MeshLevels levels = buildMeshLevels(box);
    CHECK(levels.count() == 1);
    CHECK(&levelIndices(box, levels, 0) == &box.indices);
    CHECK(levelError(levels, 0) == 0.0);
}

TEST_CASE("every level's stated error bounds the deviation at random points of both surfaces: a sphere") {
    MeshData sphere = makeSphere(1.0f, 96);
    sphere.name = "sphere";
    checkLevels(sphere, 400);
}

TEST_CASE("every level's stated error bounds the deviation at random points of both surfaces: the models") {
    for (const char* name : {"spot.obj", "stanford-bunny.obj"}) {
        Result<MeshData> mesh = loadObjMesh(kModelDir + "/" + name);
        if (!mesh) {
            MESSAGE("not tested: ", mesh.error().message);
            continue;
        }
        mesh->name = name;
        checkLevels(*mesh, 60);
    }
}

TEST_CASE("an open sheet keeps its border: every level spans the sheet's full extent") {
    // A 32 x 32 grid of quads, gently curved so simplification has something to weigh.
    MeshData sheet;
    const int n = 32;
    for (int y = 0; y <= n; ++y)
        for (int x = 0; x <= n; ++x) {
            const float fx = float(x) / n, fy = float(y) / n;
            sheet.positions.push_back({fx, fy, 0.05f * std::sin(6.0f * fx) * std::cos(5.0f * fy)});
            sheet.normals.push_back({0, 0, 1});
        }
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const std::uint32_t i = std::uint32_t(y * (n + 1) + x);
            sheet.indices.insert(sheet.indices.end(), {i, i + 1, i + std::uint32_t(n) + 2, i, i + std::uint32_t(n) + 2,
                                                       i + std::uint32_t(n) + 1});
        }
    const MeshLevels levels = buildMeshLevels(sheet);
    REQUIRE(levels.count() >= 2);
    for (int level = 1; level < levels.count(); ++level) {
        // Every border vertex of the sheet is still used by the level (locked borders).
        std::vector<bool> used(sheet.positions.size(), false);
        for (std::uint32_t i : levelIndices(sheet, levels, level)) used[i] = true;
        int border_kept = 0, border = 0;
        for (int y = 0; y <= n; ++y)
            for (int x = 0; x <= n; ++x)
                if (x == 0 || y == 0 || x == n || y == n) {
                    ++border;
                    border_kept += used[std::size_t(y * (n + 1) + x)] ? 1 : 0;
                }
        CAPTURE(level);
        CHECK(border_kept == border);
    }
}

TEST_CASE("the level chosen is the coarsest whose error projects within the bound (worked by hand)") {
    // 90 degrees, 200 x 200: at 100 m a metre spans 200 / (2 * 100 * tan 45) = 1 px on the axis; at
    // the corner of the view (tan^2 = 1 + 1) up to 3 times that, which the bound allows for.
    Observer observer;
    observer.eye = {0, 0, 0};
    observer.look_at = {0, 0, -1};
    observer.fov_y_deg = 90.0f;
    observer.width = observer.height = 200;
    CHECK(pixelsPerMetre(observer, 100.0) == doctest::Approx(1.0));
    CHECK(pixelsPerMetreBound(observer, 100.0) == doctest::Approx(3.0));

    MeshData mesh = makeBox({2, 2, 2});  // bounds -1..1: nearest point 100 m away when centred at 101
    MeshLevels levels;
    for (double error : {0.1, 0.2, 0.4, 0.8}) levels.coarser.push_back({mesh.indices, error});
    Object object;
    object.model = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -101));
    // On the axis: least depth 100, tan^2 at most (1 + 1) / 100^2, so a metre spans at most
    // 100 / 100 * sqrt(1.0002) px: the levels cost 0.1, 0.2, 0.4 and 0.8 px (and a hair).
    CHECK(pixelsPerMetreOver(observer, mesh, object.model) == doctest::Approx(std::sqrt(1.0002)));
    CHECK(chooseLevel(observer, object, mesh, levels, 1.0) == 4);
    CHECK(chooseLevel(observer, object, mesh, levels, 0.5) == 3);
    CHECK(chooseLevel(observer, object, mesh, levels, 0.29) == 2);
    CHECK(chooseLevel(observer, object, mesh, levels, 0.05) == 0);
    CHECK(chooseLevel(observer, object, mesh, levels, 0.0) == 0);
    // Scaled twice as large (and 201 m away, so again 100 m to its nearest face): twice the pixels.
    object.model = glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -102)), glm::vec3(2.0f));
    CHECK(nearestDistance(observer, mesh, object.model) == doctest::Approx(100.0));
    CHECK(chooseLevel(observer, object, mesh, levels, 1.0) == 3);
    // At the edge of the view (x = 99..101 at depth 100..102): tan^2 up to 10202 / 100^2, so a metre
    // spans up to sqrt(2.0202) = 1.421 px; from the nearest distance, 100 / 140.72 * 2.0202 = 1.436.
    object.model = glm::translate(glm::mat4(1.0f), glm::vec3(100, 0, -101));
    CHECK(pixelsPerMetreOver(observer, mesh, object.model) == doctest::Approx(std::sqrt(2.0202)));
    CHECK(chooseLevel(observer, object, mesh, levels, 1.0) == 3);
    CHECK(chooseLevel(observer, object, mesh, levels, 0.5) == 2);
    // The eye inside the bounds: full detail whatever the bound.
    object.model = glm::mat4(1.0f);
    CHECK(chooseLevel(observer, object, mesh, levels, 100.0) == 0);
}

TEST_CASE("the relative bound keeps a small object at full detail and a large one coarse (worked by hand)") {
    // 90 degrees, 200 x 200: a point at view depth z and x metres across lands at 100 + 100 x / z px.
    Observer observer;
    observer.eye = {0, 0, 0};
    observer.look_at = {0, 0, -1};
    observer.fov_y_deg = 90.0f;
    observer.width = observer.height = 200;
    MeshData mesh = makeBox({2, 2, 2});

    // A 2 m box whose near face is 100 m away projects to 2 x 2 px: a band of e px around it is
    // e * 2 (2 + 2) / (2 * 2) = 2e of its area, so no level of 0.1 px or more moves less than 2%.
    Object small;
    small.model = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -101));
    CHECK(silhouetteBandFraction(observer, small, mesh, 1.0) == doctest::Approx(2.0));
    MeshLevels levels;
    for (double error : {0.1, 0.2, 0.4, 0.8}) levels.coarser.push_back({mesh.indices, error});
    CHECK(chooseLevel(observer, small, mesh, levels, 1.0) == 4);        // the pixel bound alone
    CHECK(chooseLevel(observer, small, mesh, levels, 1.0, 0.02) == 0);  // 0.2 of its area at the least
    CHECK(chooseLevel(observer, small, mesh, levels, 1.0, 0.5) == 2);   // 0.2 px: a band of 0.4; 0.4 px: 0.8

    // Scaled 20 times, its near face still 100 m away: 40 x 40 px, a band of e px is
    // e * 2 * 80 / 1600 = 0.1 e of it. A model unit spans 20 * sqrt(1 + 800 / 100^2) px at most, so
    // errors of 0.001, 0.004, 0.02 and 0.1 units cost 0.0208, 0.0831, 0.416 and 2.08 px.
    Object large;
    large.model = glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -120)), glm::vec3(20.0f));
    CHECK(silhouetteBandFraction(observer, large, mesh, 1.0) == doctest::Approx(0.1));
    MeshLevels fine;
    for (double error : {0.001, 0.004, 0.02, 0.1}) fine.coarser.push_back({mesh.indices, error});
    CHECK(chooseLevel(observer, large, mesh, fine, 1.0) == 3);         // 0.416 px within 1 px
    CHECK(chooseLevel(observer, large, mesh, fine, 1.0, 0.02) == 2);   // 0.0416 of the area > 2%; 0.0083 within
    CHECK(chooseLevel(observer, large, mesh, fine, 1.0, 0.05) == 3);   // 0.0416 within 5%
    CHECK(chooseLevel(observer, large, mesh, fine, 0.0, 0.05) == 0);   // no pixel bound: full detail
}

TEST_CASE("the pixels-per-metre bounds hold for short segments anywhere in the view, any direction") {
    Observer observer;
    observer.eye = {1, 2, 3};
    observer.look_at = {4, 1, -7};
    observer.fov_y_deg = 70.0f;
    observer.width = 320;
    observer.height = 200;
    const glm::dmat4 vp = glm::dmat4(observer.projection()) * glm::dmat4(observer.view());
    auto window = [&](const glm::dvec3& p) {
        const glm::dvec4 c = vp * glm::dvec4(p, 1.0);
        return glm::dvec2((c.x / c.w + 1.0) * 0.5 * observer.width, (c.y / c.w + 1.0) * 0.5 * observer.height);
    };
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const MeshData box = makeBox({1, 1, 1});
    const glm::dvec3 eye(observer.eye);
    const glm::dvec3 forward = glm::normalize(glm::dvec3(observer.look_at) - eye);
    int inside = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        const glm::dvec3 p = eye + 50.0 * glm::normalize(forward + 0.9 * glm::dvec3(unit(rng), unit(rng), unit(rng)));
        const glm::dvec4 clip = vp * glm::dvec4(p, 1.0);
        if (std::abs(clip.x) > clip.w || std::abs(clip.y) > clip.w) continue;  // outside the view
        ++inside;
        const glm::dvec3 d = 1e-4 * glm::normalize(glm::dvec3(unit(rng), unit(rng), unit(rng)));
        const double pixels = glm::length(window(p + d) - window(p));
        CHECK(pixels <= pixelsPerMetreBound(observer, glm::length(p - eye)) * glm::length(d) * (1.0 + 1e-6));
        // A 1 m box around p, turned at random: no segment in it and in view projects longer than its
        // bound (which the view's corner caps: what lies outside the view is not drawn).
        const glm::mat4 model = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(p)), float(unit(rng) * 3.0),
                                            glm::normalize(glm::vec3(unit(rng), unit(rng), 1.0f)));
        const double bound = pixelsPerMetreOver(observer, box, model);
        const glm::dvec3 in_box =
            glm::dvec3(glm::dmat4(model) * glm::dvec4(0.4 * unit(rng), 0.4 * unit(rng), 0.4 * unit(rng), 1.0));
        const glm::dvec4 in_box_clip = vp * glm::dvec4(in_box, 1.0);
        if (std::abs(in_box_clip.x) > in_box_clip.w || std::abs(in_box_clip.y) > in_box_clip.w) continue;
        CHECK(glm::length(window(in_box + d) - window(in_box)) <= bound * glm::length(d) * (1.0 + 1e-6));
    }
    CHECK(inside > 500);
}

}  // TEST_SUITE
