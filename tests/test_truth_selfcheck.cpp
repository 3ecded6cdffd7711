// The ground truths checked against hand-computed numbers and against each other, with no GL:
// the end-to-end tests trust them, so they earn that trust here.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <synvis/observer.hpp>
#include "tests/support/observers.hpp"
#include "tests/truth/analytic_truth.hpp"
#include "tests/truth/pinhole_camera.hpp"
#if SYNVIS_WITH_EMBREE
#include "tests/truth/embree_truth.hpp"
#endif

using namespace synvis;
using namespace synvis::truth;

namespace {

// Eye on +Z looking at the origin, 90 degrees, 100 x 100: at depth d one world unit spans 50 / d
// pixels, and the origin projects onto the corner shared by pixels (49..50, 49..50).
Observer handObserver(float eye_z = 10.0f) {
    return synvis::testing::observerLookingAt({0.0f, 0.0f, eye_z}, {0.0f, 0.0f, 0.0f}, 90.0f, 100, 100, 0.1f, 5000.0f);
}

// A rectangle facing the eye at z = 0 spanning [x0, x1] x [y0, y1].
PlanarShape facingRectangle(const char* name, double x0, double x1, double y0, double y1, double z, bool target) {
    return rectangle(name, {(x0 + x1) / 2, (y0 + y1) / 2, z}, {(x1 - x0) / 2, (y1 - y0) / 2}, target);
}

#if SYNVIS_WITH_EMBREE
TruthCounts embreeOf(const PlanarScene& planar) {
    const Scene scene = toSynvisScene(planar);
    Result<TruthCounts> counts = embreeTruth(scene, planar.observer);
    REQUIRE_MESSAGE(counts.ok(), (counts.ok() ? std::string() : counts.error().message));
    return *counts;
}

void checkAgreement(const TargetTruth& a, const TargetTruth& b) {
    INFO(a.name, ": total ", a.total, " (+-", a.total_ambiguous, ") vs ", b.total, " (+-", b.total_ambiguous,
         "), visible ", a.visible, " (+-", a.visible_ambiguous, ") vs ", b.visible, " (+-", b.visible_ambiguous, ")");
    CHECK(withinAmbiguity(a.total, b.total, a.total_ambiguous + b.total_ambiguous));
    CHECK(withinAmbiguity(a.visible, b.visible, a.visible_ambiguous + b.visible_ambiguous));
}
#endif

struct NamedTruth {
    std::string name;
    TruthCounts counts;
};

// Both truths of `planar`, for the hand-counted checks that each must pass: the analytic one, and
// the ray-cast one where Embree is built in.
std::vector<NamedTruth> everyTruth(const PlanarScene& planar) {
    std::vector<NamedTruth> truths = {{"analytic", analyticTruth(planar)}};
#if SYNVIS_WITH_EMBREE
    truths.push_back({"embree", embreeOf(planar)});
#else
    MESSAGE("the ray-cast truth not checked: this build has no SYNVIS_WITH_EMBREE");
#endif
    return truths;
}

}  // namespace

TEST_SUITE("truth") {

TEST_CASE("the truth camera reads the lookAt / perspective contract") {
    Observer o = handObserver();
    o.width = 3;
    o.height = 3;
    const PinholeCamera camera(o);
    // The middle pixel of an odd image looks straight along the view axis.
    const Ray centre = camera.pixelCentreRay(1, 1);
    CHECK(centre.direction.x == doctest::Approx(0.0));
    CHECK(centre.direction.y == doctest::Approx(0.0));
    CHECK(centre.direction.z == doctest::Approx(-1.0));
    // The top edge is fov/2 above the axis: tan(45 deg) = 1 at depth 1; y = 0 is the bottom row.
    CHECK(camera.rayThrough(1.5, 3.0).direction.y == doctest::Approx(1.0));
    CHECK(camera.rayThrough(1.5, 0.0).direction.y == doctest::Approx(-1.0));

    // A wide image: the horizontal half-extent is aspect * tan(fov/2), and x grows to the right.
    o.width = 200;
    o.height = 100;
    const PinholeCamera wide(o);
    CHECK(wide.rayThrough(200.0, 50.0).direction.x == doctest::Approx(2.0));
    // Right = forward x up: looking down -Z with +Y up, right is +X.
    CHECK(wide.project({1.0, 0.0, 0.0}).x > 100.0);
    // t along a ray is the depth along the view axis.
    const Ray r = wide.rayThrough(17.25, 80.5);
    CHECK(wide.depthOf(r.at(7.0)) == doctest::Approx(7.0));
    const glm::dvec2 back = wide.project(r.at(7.0));
    CHECK(back.x == doctest::Approx(17.25));
    CHECK(back.y == doctest::Approx(80.5));
}

TEST_CASE("the observer's matrices put points where the truth camera does") {
    // The library's Observer::view()/projection() against the truth's own reading of the contract.
    Observer o;
    o.eye = {3.0f, 4.0f, -50.0f};
    o.look_at = {-2.0f, 1.0f, 7.0f};
    o.up = {0.1f, 1.0f, 0.2f};
    o.fov_y_deg = 47.0f;
    o.width = 97;
    o.height = 61;
    const PinholeCamera camera(o);
    const glm::dmat4 mvp = glm::dmat4(o.projection()) * glm::dmat4(o.view());
    for (const glm::dvec3& p : {glm::dvec3(0, 0, 0), glm::dvec3(5, -3, 10), glm::dvec3(-7, 6, 40)}) {
        const glm::dvec4 clip = mvp * glm::dvec4(p, 1.0);
        const glm::dvec2 window((clip.x / clip.w + 1.0) * 0.5 * o.width, (clip.y / clip.w + 1.0) * 0.5 * o.height);
        const glm::dvec2 truth = camera.project(p);
        CHECK(std::abs(window.x - truth.x) < 1e-3);
        CHECK(std::abs(window.y - truth.y) < 1e-3);
        CHECK(clip.w == doctest::Approx(camera.depthOf(p)).epsilon(1e-5));
    }
}

TEST_CASE("a fronto-parallel rectangle covers the hand-counted pixels") {
    // At depth 10 one unit is 5 px, x = 0 at px 50. x in [-1.13, 2.31] spans px [44.35, 61.55]: centres
    // 44.5 .. 61.5, 18 columns. y in [-0.57, 0.71] spans [47.15, 53.55]: centres 47.5 .. 53.5, 7 rows.
    // Every edge is at least 0.05 px from a centre, so no pixel is ambiguous.
    PlanarScene scene{{facingRectangle("square", -1.13, 2.31, -0.57, 0.71, 0.0, true)}, handObserver()};
    for (const NamedTruth& truth : everyTruth(scene)) {
        INFO(truth.name, " truth");
        REQUIRE(truth.counts.targets.size() == 1);
        CHECK(truth.counts.targets[0].total == 18 * 7);
        CHECK(truth.counts.targets[0].visible == 18 * 7);
        CHECK(truth.counts.targets[0].total_ambiguous == 0);
        CHECK(truth.counts.targets[0].visible_ambiguous == 0);
    }
}

TEST_CASE("edges through pixel centres make exactly those pixels ambiguous") {
    // x in [-1.9, 1.9] spans px [40.5, 59.5]: both vertical edges run through a column of centres.
    // y in [-2, 2] spans [40, 60]: 20 rows, edges between centres. 18 x 20 pixels are certain, and
    // the 2 x 20 centres on the edges are GL's to decide.
    PlanarScene scene{{facingRectangle("square", -1.9, 1.9, -2.0, 2.0, 0.0, true)}, handObserver()};
    for (const NamedTruth& truth : everyTruth(scene)) {
        INFO(truth.name, " truth");
        const TargetTruth& t = truth.counts.targets.at(0);
        CHECK(t.total_ambiguous == 40);
        CHECK(t.visible_ambiguous == 40);
        CHECK(t.total >= 360);
        CHECK(t.total <= 400);
    }
}

TEST_CASE("a nearer rectangle hides the hand-counted part") {
    // Target [-2, 2]^2 at depth 10: px [40, 60]^2, 400 pixels. Obstacle at z = 5 (depth 5, 10 px per
    // unit) over x in [0, 3], y in [-3, 3]: px [50, 80] x [20, 80], so it hides the target's 10
    // right-hand columns: 200 hidden, 200 visible, every edge half a pixel from any centre.
    PlanarScene scene{{facingRectangle("target", -2, 2, -2, 2, 0.0, true),
                       facingRectangle("wall", 0, 3, -3, 3, 5.0, false)},
                      handObserver()};
    for (const NamedTruth& truth : everyTruth(scene)) {
        INFO(truth.name, " truth");
        const TargetTruth& t = truth.counts.targets.at(0);
        CHECK(t.total == 400);
        CHECK(t.visible == 200);
        CHECK(t.total_ambiguous == 0);
        CHECK(t.visible_ambiguous == 0);
    }
}

TEST_CASE("targets behind the eye, beside the view or past the far plane cover nothing") {
    Observer near_far = handObserver();
    near_far.far_plane = 50.0f;
    PlanarScene scene{{box("behind", {0, 0, 20}, {2, 2, 2}, true),
                       box("beside", {100, 0, 0}, {2, 2, 2}, true),
                       box("beyond_far", {0, 0, -100}, {20, 20, 2}, true),
                       // 0.3 px wide, centred on pixel (50, 50)'s centre: exactly one pixel.
                       box("speck_on_centre", {0.1, 0.1, 0}, {0.03, 0.03, 0.03}, true),
                       // As small, centred on a pixel corner: every centre is 0.5 px away.
                       box("speck_on_corner", {-0.4, -0.4, 0}, {0.03, 0.03, 0.03}, true)},
                      near_far};
    for (const NamedTruth& truth : everyTruth(scene)) {
        INFO(truth.name, " truth");
        for (const char* name : {"behind", "beside", "beyond_far", "speck_on_corner"}) {
            CAPTURE(name);
            REQUIRE(truth.counts.find(name) != nullptr);
            CHECK(truth.counts.find(name)->total == 0);
            CHECK(truth.counts.find(name)->total_ambiguous == 0);
        }
        const TargetTruth* speck = truth.counts.find("speck_on_centre");
        REQUIRE(speck != nullptr);
        CHECK(speck->total == 1);
        CHECK(speck->visible == 1);
        CHECK(speck->total_ambiguous == 0);
    }
}

TEST_CASE("a floor reaching behind the eye is clipped at the near plane") {
    // Eye at the origin looking down -Z, 90 degrees, over a 2000 x 2000 floor at y = -1 centred under
    // it. A ray through window row centre py goes down by v = py/50 - 1 per unit of depth and meets the
    // floor at depth 1/-v, inside the floor while that is <= 1000: every row below py = 49.95, i.e. the
    // 50 bottom rows, all 100 columns (the side edges stay outside the view). Half the floor is behind
    // the eye: without near-plane clipping its projection would be wrong.
    Observer o = handObserver(0.0f);
    o.look_at = {0.0f, 0.0f, -1.0f};
    PlanarScene scene{{rectangle("floor", {0, -1, 0}, {1000, 1000}, true, {-90, 0, 0})}, o};
    for (const NamedTruth& truth : everyTruth(scene)) {
        INFO(truth.name, " truth");
        const TargetTruth& t = truth.counts.targets.at(0);
        CHECK(t.total == 5000);
        CHECK(t.visible == 5000);
        CHECK(t.total_ambiguous == 0);
    }
}

#if SYNVIS_WITH_EMBREE
TEST_CASE("analytic and ray-cast truths agree on rotated, overlapping and clipped shapes") {
    // The size is set below, once for each of two sizes.
    Observer o = synvis::testing::observerLookingAt({4.0f, 3.0f, 12.0f}, {0.0f, 0.0f, 0.0f}, 50.0f, 1, 1, 0.5f, 100.0f);
    PlanarScene scene{{box("crate", {0, 0, 0}, {1.5, 1.0, 2.0}, true, {20, 35, 10}),
                       rectangle("sign", {1.0, 1.5, 3.0}, {1.2, 0.8}, true, {0, 25, 40}),
                       box("pillar", {-1.5, 0, 4}, {0.4, 3, 0.4}, false, {0, 15, 0}),
                       // Reaches past the eye: clipped at the near plane.
                       rectangle("ground", {0, -2, 0}, {40, 40}, false, {-90, 0, 0}),
                       // In the lower right of the view, its nearest corners in front of the near plane.
                       box("close_crate", {4.22, 2.62, 11.32}, {0.25, 0.25, 0.25}, true, {10, 20, 30})},
                      o};
    for (const glm::ivec2& size : {glm::ivec2(97, 61), glm::ivec2(256, 192)}) {
        scene.observer.width = size.x;
        scene.observer.height = size.y;
        CAPTURE(size.x);
        const TruthCounts a = analyticTruth(scene);
        const TruthCounts e = embreeOf(scene);
        REQUIRE(a.targets.size() == e.targets.size());
        for (const TargetTruth& t : a.targets) {
            const TargetTruth& r = *e.find(t.name);
            MESSAGE(size.x, "x", size.y, " ", t.name, ": total ", t.total, " +-", t.total_ambiguous, ", visible ",
                    t.visible, " +-", t.visible_ambiguous, "; rays: ", r.total, " +-", r.total_ambiguous, ", ",
                    r.visible, " +-", r.visible_ambiguous);
            CHECK(t.total > 0);
            CHECK(t.visible > 0);
            checkAgreement(t, r);
        }
    }
    // The near plane does cut close_crate: moved nearer to the eye, it would cover more.
    const std::uint64_t clipped = analyticTruth(scene).find("close_crate")->total;
    scene.observer.near_plane = 0.05f;
    CHECK(analyticTruth(scene).find("close_crate")->total > clipped);
}
#endif

}  // TEST_SUITE("truth")
