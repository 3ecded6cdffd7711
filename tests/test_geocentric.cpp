// World coordinates far from the origin: the same scenes moved by a geocentric offset (where DIS and
// HLA put entity positions) and by 1e7 m count exactly as at the origin, on every back end, in every
// algorithm, one query at a time and as a batched frame. Each draw's matrix is made relative to the
// observer's eye in double before it is rounded to float, so nothing is ever formed in world
// coordinates in float. A float holds 4,300,000 m only to half a metre: the same scenes with their
// positions rounded to float, as they were before, count differently (the test's own control).
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include <synvis/default_scene.hpp>
#include <synvis/frame.hpp>
#include <synvis/scene.hpp>
#include <synvis/scene_file.hpp>
#include <synvis/session.hpp>

#include "examples/synvis/scale_scene.hpp"
#include "tests/support/every_combination.hpp"
#include "tests/support/gl_skips.hpp"
#include "tests/support/scope_scene.hpp"

using namespace synvis;
using testing::countEach;
using testing::countFrame;

namespace {

const glm::dvec3 kGeocentric(-2700000.0, -4300000.0, 3850000.0);
const glm::dvec3 kUtmLike(500000.0, 0.0, 4000000.0);
const glm::dvec3 kTenMegametres(1e7, -1e7, 1e7);

// Positions on a 2^-10 m grid: exact in double at either offset (below 2^24 m a double resolves
// 2^-29 m), so moving a scene there and back loses nothing, and the counts must be the origin's bit
// for bit. (Off such a grid, t + offset rounds in its last bit: eye-relative positions then differ
// from the origin's by about 1e-9 m, which can move a silhouette by a pixel only where a pixel
// centre lies within that of an edge.)
double onGrid(double v) { return std::round(v * 1024.0) / 1024.0; }
glm::dvec3 onGrid(const glm::dvec3& v) { return {onGrid(v.x), onGrid(v.y), onGrid(v.z)}; }

Scene snapped(Scene scene) {
    for (Object& o : scene.objects) o.model[3] = glm::dvec4(onGrid(glm::dvec3(o.model[3])), 1.0);
    for (Observer& o : scene.observers) {
        o.eye = onGrid(o.eye);
        o.look_at = onGrid(o.look_at);
    }
    return scene;
}

Scene moved(Scene scene, const glm::dvec3& offset) {
    for (Object& o : scene.objects) {
        const glm::dvec3 t(o.model[3]);
        o.model[3] = glm::dvec4(t + offset, 1.0);
        REQUIRE_MESSAGE(glm::dvec3(o.model[3]) - offset == t, "the offset must be exact for this test's premise");
    }
    for (Observer& o : scene.observers) {
        o.eye += offset;
        o.look_at += offset;
    }
    return scene;
}

// What the library did before world coordinates were double: every position held in float.
Scene inFloat(Scene scene) {
    for (Object& o : scene.objects) o.model = glm::dmat4(glm::mat4(o.model));
    for (Observer& o : scene.observers) {
        o.eye = glm::dvec3(glm::vec3(o.eye));
        o.look_at = glm::dvec3(glm::vec3(o.look_at));
    }
    return scene;
}

Scene sceneFile(const char* name) {
    auto scene = loadSceneFile(std::string(SYNVIS_SOURCE_DIR) + "/docs/scenes/" + name);
    REQUIRE_MESSAGE(scene.ok(), (scene.ok() ? "" : scene.error().message));
    return *scene;
}

// The shared figures (bunny, spot, ...), turned at odd angles, behind walls: rotated meshes of
// thousands of triangles, with shadows.
Scene figuresScene() {
    cli::ScaleSceneOptions options;
    options.observers = 3;
    options.targets = 8;
    options.walls = 8;
    options.width = options.height = 192;
    options.arena_radius = 10.0f;
    options.target_models = cli::scaleSceneModels(SYNVIS_SOURCE_DIR "/data/models");
    REQUIRE_MESSAGE(!options.target_models.empty(), "data/models has no figures");
    auto scene = cli::makeScaleScene(options);
    REQUIRE_MESSAGE(scene.ok(), (scene.ok() ? "" : scene.error().message));
    scene->lights[1].shadows = true;
    return *scene;
}

struct NamedScene {
    std::string name;
    Scene scene;
};

std::vector<NamedScene> scenesUnderTest() {
    std::vector<NamedScene> scenes;
    scenes.push_back({"default", snapped(defaultScene())});
    scenes.push_back({"effects.json", snapped(sceneFile("effects.json"))});
    scenes.push_back({"shadows.json", snapped(sceneFile("shadows.json"))});
    scenes.push_back({"patrol.json", snapped(sceneFile("patrol.json"))});
    scenes.push_back({"figures", snapped(figuresScene())});
    return scenes;
}

bool sameCounts(const std::vector<QueryResult>& a, const std::vector<QueryResult>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t o = 0; o < a.size(); ++o) {
        if (a[o].targets.size() != b[o].targets.size()) return false;
        for (std::size_t t = 0; t < a[o].targets.size(); ++t) {
            const TargetResult &x = a[o].targets[t], &y = b[o].targets[t];
            if (x.total != y.total || x.visible != y.visible || x.hazy != y.hazy || x.status != y.status ||
                x.screen_rect.x != y.screen_rect.x || x.screen_rect.y != y.screen_rect.y ||
                x.screen_rect.width != y.screen_rect.width || x.screen_rect.height != y.screen_rect.height ||
                x.mean_color_difference != y.mean_color_difference)
                return false;
        }
    }
    return true;
}

std::string countsText(const std::vector<QueryResult>& results) {
    std::string text;
    for (const QueryResult& r : results)
        for (const TargetResult& t : r.targets)
            text += r.observer + "/" + t.name + ": " + std::to_string(t.visible) + "+" + std::to_string(t.hazy) + " of " +
                    std::to_string(t.total) + "; ";
    return text;
}

}  // namespace

TEST_SUITE("library-gl") {

TEST_CASE("scenes moved by a geocentric, a UTM-like and a 1e7 m offset count bit for bit as at the origin, on every back end") {
    SKIP_WITHOUT_GL();
    const std::vector<NamedScene> scenes = scenesUnderTest();
    for (const std::string& backend : testing::backendsUnderTest()) {
        std::unique_ptr<Session> session = testing::requireSession("osmesa", backend, 512, 512);
        for (const NamedScene& named : scenes) {
            for (Algorithm algorithm : {Algorithm::Color, Algorithm::FalseColor, Algorithm::Hazy}) {
                CAPTURE(backend);
                CAPTURE(named.name);
                CAPTURE(algorithmName(algorithm));
                const auto at_origin = countEach(*session, named.scene, algorithm);
                for (const glm::dvec3& offset : {kGeocentric, kUtmLike, kTenMegametres}) {
                    CAPTURE(offset.x);
                    const Scene far_away = moved(named.scene, offset);
                    const auto there = countEach(*session, far_away, algorithm);
                    CHECK_MESSAGE(sameCounts(at_origin, there),
                                  "origin: " << countsText(at_origin) << "\noffset: " << countsText(there));
                    const auto batched = countFrame(*session, far_away, algorithm);
                    CHECK_MESSAGE(sameCounts(countFrame(*session, named.scene, algorithm), batched),
                                  "batched at the offset: " << countsText(batched));
                }
            }
        }
    }
}

TEST_CASE("the same scenes with positions rounded to float at the geocentric offset count differently (control)") {
    SKIP_WITHOUT_GL();
    std::unique_ptr<Session> session = testing::requireSession("egl", "fbo-mrt", 512, 512);
    int scenes_that_differ = 0;
    for (const NamedScene& named : scenesUnderTest()) {
        const auto at_origin = countEach(*session, named.scene, Algorithm::Hazy);
        const auto in_float = countEach(*session, inFloat(moved(named.scene, kGeocentric)), Algorithm::Hazy);
        if (!sameCounts(at_origin, in_float)) {
            ++scenes_that_differ;
            MESSAGE(named.name << " at the origin: " << countsText(at_origin) << "\n  in float at the offset: "
                               << countsText(in_float));
        }
    }
    // Float's half-metre steps move figures a few metres across by whole pixels: most scenes change.
    CHECK(scenes_that_differ >= 3);
}

TEST_CASE("a position beyond float's range is refused, however exact in double") {
    const char* text = R"({"synvis_scene": 1, "meshes": {"b": {"box": [1, 1, 1]}}, "materials": {"m": {"color": [1, 1, 1]}},
        "objects": [{"name": "far", "mesh": "b", "material": "m", "transform": {"translate": [1e39, 0, 0]}}],
        "observers": [{"eye": [0, 0, -10], "look_at": [0, 0, 0]}]})";
    auto scene = parseSceneJson(text, "", "far.json");
    REQUIRE_FALSE(scene.ok());
    // Each draw rounds its eye-relative matrix to float: 1e39 m would be infinite there.
    CHECK(scene.error().message.find("objects[0].transform.translate[0]") != std::string::npos);
    CHECK(scene.error().message.find("finite numbers") != std::string::npos);
}

}  // TEST_SUITE
