// Planar scenes with exact analytic truth, through every context, back end, algorithm and reduction.
// The only pixels allowed to differ from the truth are its ambiguous ones: centres within 0.01 px
// of a projected edge (GL's tie-breaking rule decides those) or surfaces tied in depth. The scenes
// avoid depth ties, so in practice only edge pixels may differ.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tests/support/every_combination.hpp"
#include "tests/support/gl_test_fixtures.hpp"
#include "tests/truth/analytic_truth.hpp"
#include "tests/truth/pinhole_camera.hpp"

using namespace synvis;
using namespace synvis::truth;
using namespace synvis::testing;

namespace {

PlanarCase makeCase(std::string name, PlanarScene planar) {
    return makePlanarCase(std::move(name), std::move(planar));
}

std::vector<PlanarCase> planarCases() {
    std::vector<PlanarCase> cases;
    const Observer small = frontObserver(128, 96);

    cases.push_back(makeCase("in the open", {{tiltedCrate("crate", {0, 0, 0}, true),
                                              box("post", {-3.5, 0, 0}, {0.3, 2, 0.3}, false)},
                                             small}));
    cases.push_back(makeCase("half behind an obstacle", {{tiltedCrate("crate", {0, 0, 0}, true), rightHalfWall()}, small}));
    cases.push_back(makeCase("fully hidden", {{tiltedCrate("crate", {0, 0, 0}, true),
                                               box("bunker", {0, 0, 4}, {2, 2, 0.5}, false, {0, 10, 0})},
                                              small}));
    cases.push_back(makeCase("outside the frustum", {{tiltedCrate("crate", {30, 0, 0}, true)}, small}));
    cases.push_back(makeCase("behind the eye", {{tiltedCrate("crate", {0, 0, 20}, true)}, small}));

    // Far away and smaller than a pixel: 0.3 px across at depth 2000, once centred on a pixel centre
    // (it covers exactly that pixel) and once on a pixel corner (it covers none). The planner may not
    // skip the first: "total" counts pixel centres covered, whatever the target's size.
    {
        const PinholeCamera camera(small);
        const double depth = 2000.0;
        const double half = 0.15 * depth * 2.0 * std::tan(glm::radians(30.0)) / small.height;
        const glm::dvec3 on_centre = camera.rayThrough(70.5, 40.5).at(depth);
        const glm::dvec3 on_corner = camera.rayThrough(31.0, 61.0).at(depth);
        cases.push_back(makeCase("sub-pixel far away", {{box("speck_on_centre", on_centre, glm::dvec3(half), true),
                                                          box("speck_on_corner", on_corner, glm::dvec3(half), true)},
                                                         small}));
    }

    cases.push_back(makeCase("filling the whole view", {{rectangle("hangar", {0, 0, 0}, {100, 100}, true)}, small}));
    cases.push_back(makeCase("two targets overlapping", {{tiltedCrate("crate", {0.8, 0.3, 2}, true),
                                                          rectangle("sign", {-0.5, -0.2, 0}, {2, 1.5}, true, {0, 20, 0}),
                                                          box("post", {-2.5, 0, 3}, {0.2, 3, 0.2}, false)},
                                                         small}));
    {
        Observer low = small;
        low.eye = {0.0f, 1.0f, 10.0f};
        low.look_at = {0.0f, 0.0f, 0.0f};
        cases.push_back(makeCase("floor reaching behind the eye",
                                 {{rectangle("floor", {0, -1, 0}, {60, 60}, true, {-90, 0, 0}),
                                   tiltedCrate("crate", {1, 0, 0}, false)},
                                  low}));
    }
    // Rotated 90 degrees about Y, seen exactly edge-on: it projects onto the vertical line between
    // columns 63 and 64 and covers no pixel centre.
    cases.push_back(makeCase("seen edge-on", {{rectangle("blade", {0, 0, 0}, {3, 3}, true, {0, 90, 0})}, small}));
    cases.push_back(makeCase("odd size 97x61", {{tiltedCrate("crate", {0, 0, 0}, true), rightHalfWall()},
                                                frontObserver(97, 61)}));
    cases.push_back(makeCase("wide 640x360", {{tiltedCrate("crate", {0, 0, 0}, true), rightHalfWall(),
                                               rectangle("sign", {-2.5, 1.5, -1}, {1, 0.6}, true, {10, -30, 0})},
                                              frontObserver(640, 360)}));
    return cases;
}

const TargetTruth& truthOf(const PlanarCase& c, const char* target) {
    const TargetTruth* t = c.truth.find(target);
    REQUIRE(t != nullptr);
    return *t;
}

// What each case is meant to show, checked on the truth itself so that a scene that drifted from its
// intent does not pass vacuously.
void checkCaseIntent(const PlanarCase& c) {
    const int pixels = c.planar.observer.width * c.planar.observer.height;
    if (c.name == "in the open") {
        CHECK(truthOf(c, "crate").total > 300);
        CHECK(truthOf(c, "crate").visible == truthOf(c, "crate").total);
    } else if (c.name == "half behind an obstacle" || c.name == "odd size 97x61" || c.name == "wide 640x360") {
        const TargetTruth& t = truthOf(c, "crate");
        CHECK(t.visible > 0.3 * t.total);
        CHECK(t.visible < 0.7 * t.total);
    } else if (c.name == "fully hidden") {
        CHECK(truthOf(c, "crate").total > 300);
        CHECK(truthOf(c, "crate").visible == 0);
        CHECK(truthOf(c, "crate").visible_ambiguous == 0);
    } else if (c.name == "outside the frustum" || c.name == "behind the eye" || c.name == "seen edge-on") {
        for (const TargetTruth& t : c.truth.targets) {
            CHECK(t.total == 0);
            CHECK(t.total_ambiguous == 0);
        }
    } else if (c.name == "sub-pixel far away") {
        CHECK(truthOf(c, "speck_on_centre").total == 1);
        CHECK(truthOf(c, "speck_on_centre").total_ambiguous == 0);
        CHECK(truthOf(c, "speck_on_corner").total == 0);
        CHECK(truthOf(c, "speck_on_corner").total_ambiguous == 0);
    } else if (c.name == "filling the whole view") {
        CHECK(truthOf(c, "hangar").total == std::uint64_t(pixels));
        CHECK(truthOf(c, "hangar").total_ambiguous == 0);
    } else if (c.name == "two targets overlapping") {
        const TargetTruth& sign = truthOf(c, "sign");
        CHECK(sign.visible > 0.2 * sign.total);
        CHECK(sign.visible < 0.9 * sign.total);
    } else if (c.name == "floor reaching behind the eye") {
        CHECK(truthOf(c, "floor").total > std::uint64_t(pixels / 3));
    }
}

}  // namespace

TEST_SUITE("backends") {

TEST_CASE("planar scenes: every combination matches the analytic truth and every other") {
    SKIP_WITHOUT_GL();
    const std::vector<PlanarCase> cases = planarCases();
    const std::vector<std::vector<Evaluation>> evaluations =
        synvis::testing::evaluateEveryCombination(synvis::testing::scenePointers(cases));

    for (std::size_t i = 0; i < cases.size(); ++i) {
        const PlanarCase& c = cases[i];
        INFO("scene: ", c.name, " (", c.planar.observer.width, "x", c.planar.observer.height, ")");
        checkCaseIntent(c);
        // Edge pixels (within 0.01 px of an edge) may go either way against the truth...
        synvis::testing::checkAgainstTruth(evaluations[i], c.truth);
        // ...but never differently from one combination to another.
        synvis::testing::checkIdenticalAcrossCombinations(evaluations[i]);
    }
}

}  // TEST_SUITE("backends")
