// The hazy algorithm and the effects it sees (a translucent pane, a cut-out net, an opaque wall, dense
// fog, the open; light fog with a pane; all of them on one target beside a second target), against the
// independent hazy truth, through every context, back end and reduction; colour-based and
// false-colour on the same scenes, each checked for its documented behaviour:
//   hazy:        pane -> hazy, fog -> hazy, shadow -> hazy, wall -> hidden, cut-away texels -> nothing in front
//   colour:      whatever changes the colour is "not visible": pane, fog and shadow count hidden
//   false-colour: a pane shows its own ID (hidden); fog and shadow do not touch IDs (visible)
// Pixels allowed to differ from the truth: its ambiguous ones (a centre within 0.02 px of an edge, a
// filtered alpha within 0.03 of the cut-off, depths that tie). From one combination to another: none.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <synvis/algorithm.hpp>
#include <synvis/results.hpp>
#include "tests/support/every_combination.hpp"
#include "tests/support/gl_test_fixtures.hpp"
#include "tests/truth/analytic_truth.hpp"
#include "tests/truth/hazy_truth.hpp"

using namespace synvis;
using namespace synvis::truth;
using synvis::testing::Evaluation;
using synvis::testing::frontObserver;

namespace {

// ---- scenes -------------------------------------------------------------------------------------

// The target: a box tilted so that three faces show, in a colour far from every other surface's.
HazyShape crate(glm::dvec3 centre = {0, 0, 0}, double scale = 1.0) {
    return hazyShape(box("crate", centre, glm::dvec3(1.2, 0.9, 0.8) * scale, true, {25, 35, 5}),
                   {0.90, 0.25, 0.05});
}

// In front of the left-hand half of a target at the origin: its right edge points at the origin.
PlanarShape leftHalf(const char* name) { return rectangle(name, {-2.5, 0, 5}, {2.5, 4}, false); }

// A net of cords, 32 x 32 texels (about 3 x 5 pixels each where it hangs in front of the crate): cord
// columns 1, 5, 9, ... all the way up, cord rows 2, 6, 10, 14 in the bottom half only (rows counted
// from v = 0), opaque; the rest cut away. Not symmetric, and the crate sees only the lower half, so a
// texture flipped in u or in v changes the counts.
CutOutTexture netTexture() {
    const int n = 32;
    std::vector<std::uint8_t> alpha(std::size_t(n) * std::size_t(n));
    for (int top_down_row = 0; top_down_row < n; ++top_down_row) {
        const int row = n - 1 - top_down_row;
        for (int column = 0; column < n; ++column) {
            const bool cord = column % 4 == 1 || (row < n / 2 && row % 4 == 2);
            alpha[std::size_t(top_down_row * n + column)] = cord ? 255 : 0;
        }
    }
    return {alphaTexture(n, n, alpha), 0.5};
}

HazyScene sceneWith(std::vector<HazyShape> shapes) {
    HazyScene s;
    s.shapes = std::move(shapes);
    s.net = netTexture();
    s.lights = plainLights();
    s.observer = frontObserver(160, 120);
    return s;
}

// plainLights() with the sun casting shadows: it shines from +x, +y, +z (the eye's side), along
// (-1, -2, -1.5), so a caster 2.5 above the crate's centre and (1.25, 1.875) toward the sun
// shades it.
HazyScene inSunlight(std::vector<HazyShape> shapes) {
    HazyScene s = sceneWith(std::move(shapes));
    for (Light& light : s.lights) light.shadows = light.type == Light::Type::Directional;
    return s;
}

// A horizontal slab between the sun and the crate, height y above it, whose shadow on the plane
// y = 0 covers x in [x0, x1] and z in [-1.5, 1.5] around the crate.
PlanarShape canopy(const char* name, double y, double x0, double x1) {
    const double t = y / 2.0;  // along the sun's direction, y drops 2 per unit
    return rectangle(name, {(x0 + x1) / 2.0 + t, y, 1.5 * t}, {(x1 - x0) / 2.0, 1.5}, false, {-90, 0, 0});
}

const glm::dvec3 kGlass{0.80, 0.90, 1.00};
const glm::dvec3 kWall{0.20, 0.30, 0.75};
const glm::dvec3 kCord{0.30, 0.25, 0.20};

struct HazyCase {
    std::string name;
    HazyScene hazy;
    Scene scene;            // toSynvisScene(hazy), what the library sees
    HazyTruthCounts truth;  // hazyTruth(hazy)
};

HazyCase makeCase(std::string name, HazyScene hazy) {
    HazyCase c{std::move(name), std::move(hazy), {}, {}};
    c.scene = toSynvisScene(c.hazy);
    c.scene.source = "<hazy: " + c.name + ">";
    c.truth = hazyTruth(c.hazy);
    return c;
}

std::vector<HazyCase> hazyCases() {
    std::vector<HazyCase> cases;
    cases.push_back(
        makeCase("behind a translucent pane",
                 sceneWith({crate(), hazyShape(leftHalf("pane"), kGlass, Surface::Translucent, 0.5)})));
    {
        // Hung high, so that the crate sees the net's lower half (v from 0.24 to 0.39), where the rows are.
        PlanarShape net = leftHalf("net");
        net.centre.y = 1.5;
        cases.push_back(
            makeCase("behind a cut-out net", sceneWith({crate(), hazyShape(net, kCord, Surface::CutOut)})));
    }
    cases.push_back(
        makeCase("behind an opaque wall", sceneWith({crate(), hazyShape(leftHalf("wall"), kWall)})));
    {
        // 30 units away in fog of density 0.3: exp(-9), about 1e-4 of the crate's own colour is left.
        HazyScene fog = sceneWith({crate({0, 0, -20}, 3.0)});
        fog.fog.color = {0.6f, 0.7f, 0.8f};
        fog.fog.density = 0.3f;
        cases.push_back(makeCase("in dense fog", fog));
    }
    cases.push_back(
        makeCase("in the open",
                 sceneWith({crate(), hazyShape(box("post", {-3.5, 0, 0}, {0.3, 2, 0.3}, false), kWall)})));
    {
        // Fog thin enough to leave most of the colour (exp(-0.2) at 10 units), still changing it by
        // 10 levels or more: the crate is hazy all over, through the pane and beside it.
        HazyScene fog = sceneWith({crate(), hazyShape(leftHalf("pane"), kGlass, Surface::Translucent, 0.5)});
        fog.fog.color = {0.6f, 0.7f, 0.8f};
        fog.fog.density = 0.02f;
        cases.push_back(makeCase("light fog and a pane", fog));
    }
    {
        // Every effect on one banner, side by side at depth 5 (half the banner's depth, so each strip
        // covers a quarter of it): pane, net (here smaller than a pixel per texel), wall, then the
        // open, where a second target stands in front of it.
        HazyShape banner =
            hazyShape(rectangle("banner", {0, 0, 0}, {3, 1.5}, true, {0, 10, 0}), {0.90, 0.25, 0.05});
        HazyShape post = hazyShape(box("post", {2.2, -0.3, 2}, {0.2, 2, 0.2}, true), {0.10, 0.85, 0.15});
        cases.push_back(makeCase(
            "pane, net, wall and a second target",
            sceneWith({banner, post,
                       hazyShape(rectangle("pane", {-1.125, 0, 5}, {0.375, 4}, false), kGlass,
                               Surface::Translucent, 0.5),
                       hazyShape(rectangle("net", {-0.375, 0, 5}, {0.375, 4}, false), kCord, Surface::CutOut),
                       hazyShape(rectangle("wall", {0.375, 0, 5}, {0.375, 4}, false), kWall)})));
    }
    // Shadows: the left half of the crate under a slab in view; the whole crate under a slab above the
    // view (a caster outside the frustum still shades); and a shadow-casting sun with nothing in its
    // way, where a map that shadows lit faces by itself (acne) would turn the crate hazy.
    cases.push_back(makeCase("half in a shadow", inSunlight({crate(), hazyShape(canopy("canopy", 2.5, -3, 0), kWall)})));
    cases.push_back(makeCase("in the shadow of a caster out of view",
                             inSunlight({crate(), hazyShape(canopy("cloud", 8.0, -3, 3), kWall)})));
    cases.push_back(makeCase("in the sun, casting its own shadow",
                             inSunlight({crate(), hazyShape(box("post", {-3.5, 0, 0}, {0.3, 2, 0.3}, false), kWall)})));
    return cases;
}

const HazyTargetTruth& truthOf(const HazyCase& c, const char* target) {
    const HazyTargetTruth* t = c.truth.find(target);
    REQUIRE(t != nullptr);
    return *t;
}

// Every target against the analytic truth of the same shapes, all opaque: the same coverage; where
// every surface in the scene is opaque and there is no fog, the same visible pixels.
void checkGeometryAgainstAnalyticTruth(const HazyCase& c) {
    const TruthCounts analytic = analyticTruth(geometryOnly(c.hazy));
    bool all_opaque = c.hazy.fog.density == 0.0f;
    for (const HazyShape& shape : c.hazy.shapes) all_opaque &= shape.surface == Surface::Opaque;
    for (const Light& light : c.hazy.lights) all_opaque &= !light.shadows;  // a shadow changes colours too
    for (const HazyTargetTruth& t : c.truth.targets) {
        const TargetTruth* a = analytic.find(t.name);
        REQUIRE(a != nullptr);
        INFO("target ", t.name, ": hazy truth total ", t.total, " (+-", t.total_ambiguous, "), visible ",
             t.visible, " (+-", t.visible_ambiguous, "); analytic total ", a->total, " (+-",
             a->total_ambiguous, "), visible ", a->visible, " (+-", a->visible_ambiguous, ")");
        CHECK(t.visible + t.hazy + t.hidden == t.total);
        CHECK(withinAmbiguity(t.total, a->total, t.total_ambiguous + a->total_ambiguous));
        if (all_opaque)
            CHECK(withinAmbiguity(t.visible, a->visible, t.visible_ambiguous + a->visible_ambiguous));
    }
}

// What each case is meant to show, checked on the truth itself so that a scene that drifted from its
// intent does not pass vacuously.
void checkTruthIntent(const HazyCase& c) {
    INFO("scene: ", c.name);
    checkGeometryAgainstAnalyticTruth(c);
    const HazyTargetTruth& t = truthOf(c, c.truth.targets.front().name.c_str());
    INFO("truth total ", t.total, " (+-", t.total_ambiguous, "), visible ", t.visible, " (+-",
         t.visible_ambiguous, "), hazy ", t.hazy, " (+-", t.hazy_ambiguous, "), hidden ", t.hidden, " (+-",
         t.hidden_ambiguous, "), unobstructed ", t.unobstructed, " (+-", t.unobstructed_ambiguous,
         "), colour difference [", t.min_color_difference, ", ", t.max_color_difference, "]");
    CHECK(t.total > 300);

    if (c.name == "behind a translucent pane") {
        CHECK(t.hazy > 0.3 * t.total);
        CHECK(t.visible > 0.3 * t.total);
        CHECK(t.hidden == 0);
        CHECK(t.hidden_ambiguous == 0);
        CHECK(t.unobstructed == t.visible);  // every hazy pixel is behind the pane
        CHECK(t.min_color_difference > 0.1);
    } else if (c.name == "behind a cut-out net") {
        CHECK(t.hidden > 0.1 * t.total);
        CHECK(t.hazy == 0);
        CHECK(t.hazy_ambiguous == 0);
        // The cut-away texels hide nothing: far more is visible than behind the net made solid.
        const TruthCounts solid_net = analyticTruth(geometryOnly(c.hazy));
        const TargetTruth* solid = solid_net.find("crate");
        REQUIRE(solid != nullptr);
        CHECK(t.visible > solid->visible + solid->visible_ambiguous + 0.25 * t.total);
    } else if (c.name == "behind an opaque wall") {
        CHECK(t.visible > 0.3 * t.total);
        CHECK(t.visible < 0.7 * t.total);
        CHECK(t.hazy == 0);
        CHECK(t.hazy_ambiguous == 0);
    } else if (c.name == "in dense fog") {
        CHECK(t.visible == 0);
        CHECK(t.visible_ambiguous == 0);
        CHECK(t.hidden == 0);
        CHECK(t.hidden_ambiguous == 0);
        CHECK(t.hazy == t.total);
        CHECK(t.unobstructed == t.total);
        CHECK(t.min_color_difference > 0.1);
    } else if (c.name == "in the open") {
        CHECK(t.visible == t.total);
        CHECK(t.hazy == 0);
        CHECK(t.hazy_ambiguous == 0);
        CHECK(t.hidden == 0);
        CHECK(t.max_color_difference == 0.0);
    } else if (c.name == "light fog and a pane") {
        CHECK(t.hazy == t.total);
        CHECK(t.visible == 0);
        CHECK(t.visible_ambiguous == 0);
        CHECK(t.unobstructed > 0.3 * t.total);
        CHECK(t.unobstructed < 0.7 * t.total);
    } else if (c.name == "pane, net, wall and a second target") {
        CHECK(t.visible > 0.15 * t.total);
        CHECK(t.hazy > 0.15 * t.total);
        CHECK(t.hidden > 0.3 * t.total);
        const HazyTargetTruth& post = truthOf(c, "post");
        CHECK(post.total > 100);
        CHECK(post.visible == post.total);
    } else if (c.name == "half in a shadow") {
        CHECK(t.hazy > 0.1 * t.total);  // the left half of the faces that the sun lights
        CHECK(t.visible > 0.2 * t.total);
        CHECK(t.hidden == 0);
        CHECK(t.hidden_ambiguous == 0);
        CHECK(t.unobstructed == t.total);  // nothing stands between the eye and the crate
        CHECK(t.min_color_difference > 0.05);
    } else if (c.name == "in the shadow of a caster out of view") {
        CHECK(t.hazy > 0.3 * t.total);
        CHECK(t.hidden == 0);
        CHECK(t.unobstructed == t.total);
    } else if (c.name == "in the sun, casting its own shadow") {
        CHECK(t.visible == t.total);
        CHECK(t.hazy == 0);
        CHECK(t.hazy_ambiguous == 0);
        CHECK(t.max_color_difference == 0.0);
    } else {
        FAIL("no intent stated for scene ", c.name);
    }
}

// ---- checks -------------------------------------------------------------------------------------

// One result against the truth, each algorithm by its own rule.
void checkAgainstHazyTruth(const HazyCase& c, const Evaluation& e) {
    INFO(e.combination.label());
    CHECK(e.result.width == c.truth.width);
    CHECK(e.result.height == c.truth.height);
    REQUIRE(e.result.targets.size() == c.truth.targets.size());
    for (const HazyTargetTruth& expected : c.truth.targets) {
        const TargetResult* got = synvis::testing::findTarget(e.result, expected.name);
        REQUIRE(got != nullptr);
        INFO("target ", expected.name, ": truth total ", expected.total, " (+-", expected.total_ambiguous,
             "), visible ", expected.visible, " (+-", expected.visible_ambiguous, "), hazy ", expected.hazy,
             " (+-", expected.hazy_ambiguous, "), hidden ", expected.hidden, " (+-",
             expected.hidden_ambiguous, "), unobstructed ", expected.unobstructed, " (+-",
             expected.unobstructed_ambiguous, ")");
        INFO("library total ", got->total, ", visible ", got->visible, ", hazy ", got->hazy, ", hidden ",
             got->hidden, ", mean colour difference ", got->mean_color_difference, ", status ", synvis::to_string(got->status));
        CHECK(got->visible + got->hazy + got->hidden == got->total);
        CHECK(got->status == synvis::TargetStatus::Ok);
        CHECK(withinAmbiguity(got->total, expected.total, expected.total_ambiguous));
        CHECK(got->mean_color_difference >= 0.0);
        CHECK(got->mean_color_difference <= 1.0);
        switch (e.combination.algorithm) {
            case Algorithm::Hazy:
                CHECK(withinAmbiguity(got->visible, expected.visible, expected.visible_ambiguous));
                CHECK(withinAmbiguity(got->hazy, expected.hazy, expected.hazy_ambiguous));
                CHECK(withinAmbiguity(got->hidden, expected.hidden, expected.hidden_ambiguous));
                if (got->hazy > 0) {
                    INFO("truth colour difference [", expected.min_color_difference, ", ",
                         expected.max_color_difference, "]");
                    CHECK(got->mean_color_difference >= expected.min_color_difference);
                    CHECK(got->mean_color_difference <= expected.max_color_difference);
                } else {
                    CHECK(got->mean_color_difference == 0.0);
                }
                break;
            case Algorithm::Color:  // any change of colour (pane, fog) is "not the target": hidden
                CHECK(withinAmbiguity(got->visible, expected.visible, expected.visible_ambiguous));
                CHECK(got->hazy == 0);
                break;
            case Algorithm::FalseColor:  // a pane shows its own ID; fog leaves IDs alone
                CHECK(withinAmbiguity(got->visible, expected.unobstructed, expected.unobstructed_ambiguous));
                CHECK(got->hazy == 0);
                break;
        }
    }
}

// What each case promises beyond the truth's margins: exact where the truth has no ambiguity to give.
void checkCasePromise(const HazyCase& c, const Evaluation& e) {
    if (e.combination.algorithm != Algorithm::Hazy) return;
    const TargetResult& got = e.result.targets.front();
    INFO(e.combination.label(), ": library ", got.name, " total ", got.total, ", visible ", got.visible,
         ", hazy ", got.hazy, ", hidden ", got.hidden, ", mean colour difference ",
         got.mean_color_difference);
    if (c.name == "in dense fog" || c.name == "light fog and a pane") {
        CHECK(got.visible == 0);
        CHECK(got.hidden == 0);
        CHECK(got.hazy == got.total);
        CHECK(got.mean_color_difference > 0.0);
    } else if (c.name == "in the open" || c.name == "in the sun, casting its own shadow") {
        CHECK(got.visible == got.total);
        CHECK(got.hazy == 0);
        CHECK(got.mean_color_difference == 0.0);
    } else if (c.name == "half in a shadow" || c.name == "in the shadow of a caster out of view") {
        CHECK(got.hidden == 0);
        CHECK(got.hazy > 0);
    } else if (c.name == "behind an opaque wall" || c.name == "behind a cut-out net") {
        CHECK(got.hazy == 0);
    } else if (c.name == "behind a translucent pane") {
        CHECK(got.hidden == 0);
    } else if (c.name == "pane, net, wall and a second target") {
        const TargetResult* post = synvis::testing::findTarget(e.result, "post");
        REQUIRE(post != nullptr);
        CHECK(post->visible == post->total);
    } else {
        FAIL("no promise stated for scene ", c.name);
    }
}

// Same triangles, same matrices, same rasteriser: every combination of one algorithm counts the very
// same pixels, with the same mean colour difference; every algorithm the same total.
void checkIdenticalPerAlgorithm(const std::vector<Evaluation>& evaluations) {
    for (Algorithm algorithm : allAlgorithms())
        synvis::testing::checkIdenticalAcrossCombinations(synvis::testing::ofAlgorithm(evaluations, algorithm));
    for (std::size_t i = 1; i < evaluations.size(); ++i) {
        INFO(evaluations[i].combination.label(), " vs ", evaluations[0].combination.label());
        REQUIRE(evaluations[i].result.targets.size() == evaluations[0].result.targets.size());
        for (std::size_t k = 0; k < evaluations[i].result.targets.size(); ++k)
            CHECK(evaluations[i].result.targets[k].total == evaluations[0].result.targets[k].total);
    }
}

}  // namespace

// The truth's own cases need no GL: suite "hazy". The library against them: suite "hazy-gl".
TEST_SUITE("hazy") {
    TEST_CASE("hazy truth: each scene shows what it is meant to, and agrees with the analytic truth") {
        const std::vector<HazyCase> cases = hazyCases();
        for (const HazyCase& c : cases) checkTruthIntent(c);
        // The pane and the wall have the same geometry: what one makes hazy the other hides.
        const HazyTargetTruth& pane = truthOf(cases[0], "crate");
        const HazyTargetTruth& wall = truthOf(cases[2], "crate");
        REQUIRE(cases[0].name == "behind a translucent pane");
        REQUIRE(cases[2].name == "behind an opaque wall");
        CHECK(pane.visible == wall.visible);
        CHECK(pane.hazy == wall.hidden);
    }

    TEST_CASE("hazy truth: cut-away texels hide nothing, cords hide what is behind them") {
        // A target filling the view behind a net filling the view: hidden exactly where the cords are.
        HazyScene s =
            sceneWith({hazyShape(rectangle("backdrop", {0, 0, 0}, {100, 100}, true), {0.9, 0.25, 0.05}),
                       hazyShape(rectangle("net", {0, 0, 5}, {2.5, 4}, false), kCord, Surface::CutOut)});
        const HazyTruthCounts truth = hazyTruth(s);
        const HazyTargetTruth& t = truth.targets.at(0);
        INFO("total ", t.total, ", visible ", t.visible, " (+-", t.visible_ambiguous, "), hidden ", t.hidden,
             " (+-", t.hidden_ambiguous, ")");
        CHECK(t.total == 160u * 120u);
        // In the bottom half cords are 1 column in 4 and 1 row in 4: 7 texels of each 4 x 4, and bilinear
        // filtering keeps, besides, the corner of each hole texel next to a crossing where
        // (1 - fx)(1 - fy) <= 1/2, an area of ln 2 / 2 - 1/4 texels: (6 + 2 ln 2) / 16 in all. In the top
        // half only the columns: 1/4. The view sees as much of either half. The net covers x in
        // [-2.5, 2.5] of the 7.70 units the view spans at depth 5, and more than the view's height; 2% of
        // the view allows for the rows the view cuts through.
        const double kept = ((6.0 + 2.0 * std::log(2.0)) / 16.0 + 0.25) / 2.0;
        const double net_fraction = 5.0 / (2.0 * 5.0 * std::tan(glm::radians(30.0)) * 160.0 / 120.0);
        const double expected_hidden = kept * net_fraction * double(t.total);
        INFO("expected hidden about ", expected_hidden);
        CHECK(std::abs(double(t.hidden) - expected_hidden) < 0.02 * double(t.total));
        CHECK(t.hazy == 0);
    }
}  // TEST_SUITE("hazy")

TEST_SUITE("hazy-gl") {
    TEST_CASE(
        "hazy, colour and false-colour on panes, nets, walls and fog: every combination matches the truth") {
        SKIP_WITHOUT_GL();
        const std::vector<HazyCase> cases = hazyCases();
        std::vector<const Scene*> scenes;
        for (const HazyCase& c : cases) scenes.push_back(&c.scene);
        const std::vector<std::vector<Evaluation>> evaluations =
            synvis::testing::evaluateEveryCombination(scenes, allAlgorithms());
        for (std::size_t i = 0; i < cases.size(); ++i) {
            INFO("scene: ", cases[i].name);
            REQUIRE_FALSE(evaluations[i].empty());
            for (const Evaluation& e : evaluations[i]) {
                checkAgainstHazyTruth(cases[i], e);
                checkCasePromise(cases[i], e);
            }
            checkIdenticalPerAlgorithm(evaluations[i]);
        }
    }
}  // TEST_SUITE("hazy-gl")
