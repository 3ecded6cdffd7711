// Back end raycast: the pipeline's passes by Embree rays, with no GL context. Its counts against the
// independent truths (analytic planar scenes, the hazy truth with panes, nets, fog and shadows, one
// Embree ray per pixel on real meshes), every algorithm; batched frames equal to one at a time;
// samples, levels of detail, World-style object moves; and, where GL is, against fbo-mrt: counts that
// differ only by pixels whose centre lies within the truth's edge epsilon of an edge.
#include <doctest/doctest.h>

#if SYNVIS_WITH_EMBREE

#include <sys/stat.h>

#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include <synvis/algorithm.hpp>
#include <synvis/frame.hpp>
#include <synvis/results.hpp>
#include <synvis/session.hpp>

#include "core/scene/mesh_primitives.hpp"
#include "core/scene/obj_loader.hpp"
#include "tests/support/gl_skips.hpp"
#include "tests/support/gl_test_fixtures.hpp"
#include "tests/support/observers.hpp"
#include "tests/truth/analytic_truth.hpp"
#include "tests/truth/embree_truth.hpp"
#include "tests/truth/hazy_truth.hpp"

using namespace synvis;
using namespace synvis::truth;
using synvis::testing::frontObserver;

namespace {

const Algorithm kAlgorithms[] = {Algorithm::FalseColor, Algorithm::Color, Algorithm::Hazy};

std::unique_ptr<Session> openSession(const Scene& scene, const std::string& backend = "raycast",
                                     const std::string& context = "auto") {
    SessionOptions options;
    options.backend = backend;
    options.context = context;
    auto session = Session::create(options);
    REQUIRE_MESSAGE(session.ok(), (session.ok() ? std::string() : session.error().message));
    Status set = (*session)->setScene(scene);
    REQUIRE_MESSAGE(set.ok(), (set.ok() ? std::string() : set.error().message));
    return std::move(*session);
}

QueryResult evaluate(Session& session, const Observer& observer, Algorithm algorithm, const QueryOptions& options = {}) {
    auto result = session.evaluate(observer, algorithm, options);
    REQUIRE_MESSAGE(result.ok(), (result.ok() ? std::string() : result.error().message));
    return *result;
}

const TargetResult& targetOf(const QueryResult& result, const std::string& name) {
    for (const TargetResult& t : result.targets)
        if (t.name == name) return t;
    FAIL("no target " << name);
    return result.targets.front();
}

// A crate half behind a wall, a second target beside it, a post in front of part of that.
PlanarScene planarScene() {
    PlanarScene s;
    s.shapes = {synvis::testing::tiltedCrate("crate", {0, 0, 0}, true), synvis::testing::rightHalfWall(),
                box("pillar", {-2.6, 0.2, -1}, {0.5, 1.5, 0.5}, true), box("post", {-2.3, 0, 3}, {0.15, 2, 0.15}, false)};
    s.observer = frontObserver(160, 120);
    return s;
}

// ---- the hazy truth's effects (as tests/test_hazy_truth.cpp builds them) ---------------------------

HazyShape crate(glm::dvec3 centre = {0, 0, 0}, double scale = 1.0) {
    return hazyShape(box("crate", centre, glm::dvec3(1.2, 0.9, 0.8) * scale, true, {25, 35, 5}), {0.90, 0.25, 0.05});
}
PlanarShape leftHalf(const char* name) { return rectangle(name, {-2.5, 0, 5}, {2.5, 4}, false); }
CutOutTexture netTexture() {
    const int n = 32;
    std::vector<std::uint8_t> alpha(std::size_t(n) * std::size_t(n));
    for (int top_down_row = 0; top_down_row < n; ++top_down_row) {
        const int row = n - 1 - top_down_row;
        for (int column = 0; column < n; ++column)
            alpha[std::size_t(top_down_row * n + column)] = (column % 4 == 1 || (row < n / 2 && row % 4 == 2)) ? 255 : 0;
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
HazyScene inSunlight(std::vector<HazyShape> shapes) {
    HazyScene s = sceneWith(std::move(shapes));
    for (Light& light : s.lights) light.shadows = light.type == Light::Type::Directional;
    return s;
}
PlanarShape canopy(const char* name, double y, double x0, double x1) {
    const double t = y / 2.0;
    return rectangle(name, {(x0 + x1) / 2.0 + t, y, 1.5 * t}, {(x1 - x0) / 2.0, 1.5}, false, {-90, 0, 0});
}
const glm::dvec3 kGlass{0.80, 0.90, 1.00}, kWall{0.20, 0.30, 0.75}, kCord{0.30, 0.25, 0.20};

struct HazyCase {
    std::string name;
    HazyScene hazy;
};

std::vector<HazyCase> hazyCases() {
    std::vector<HazyCase> cases;
    cases.push_back({"behind a translucent pane", sceneWith({crate(), hazyShape(leftHalf("pane"), kGlass, Surface::Translucent, 0.5)})});
    PlanarShape net = leftHalf("net");
    net.centre.y = 1.5;
    cases.push_back({"behind a cut-out net", sceneWith({crate(), hazyShape(net, kCord, Surface::CutOut)})});
    cases.push_back({"behind an opaque wall", sceneWith({crate(), hazyShape(leftHalf("wall"), kWall)})});
    HazyScene fog = sceneWith({crate({0, 0, -20}, 3.0)});
    fog.fog.color = {0.6f, 0.7f, 0.8f};
    fog.fog.density = 0.3f;
    cases.push_back({"in dense fog", fog});
    HazyScene light_fog = sceneWith({crate(), hazyShape(leftHalf("pane"), kGlass, Surface::Translucent, 0.5)});
    light_fog.fog.color = {0.6f, 0.7f, 0.8f};
    light_fog.fog.density = 0.02f;
    cases.push_back({"light fog and a pane", light_fog});
    cases.push_back({"two panes", sceneWith({crate(), hazyShape(leftHalf("pane"), kGlass, Surface::Translucent, 0.5),
                                             hazyShape(rectangle("pane 2", {-1, 0.5, 3}, {2, 1}, false), kWall,
                                                       Surface::Translucent, 0.3)})});
    cases.push_back({"half in a shadow", inSunlight({crate(), hazyShape(canopy("canopy", 2.5, -3, 0), kWall)})});
    cases.push_back({"in the shadow of a caster out of view", inSunlight({crate(), hazyShape(canopy("cloud", 8.0, -3, 3), kWall)})});
    cases.push_back({"in the sun, casting its own shadow",
                     inSunlight({crate(), hazyShape(box("post", {-3.5, 0, 0}, {0.3, 2, 0.3}, false), kWall)})});
    return cases;
}

void checkAgainstHazyTruth(const HazyTruthCounts& truth, const QueryResult& result, Algorithm algorithm) {
    INFO("algorithm ", std::string(algorithmName(algorithm)));
    for (const HazyTargetTruth& expected : truth.targets) {
        const TargetResult& got = targetOf(result, expected.name);
        INFO("target ", expected.name, ": truth total ", expected.total, " (+-", expected.total_ambiguous, "), visible ",
             expected.visible, " (+-", expected.visible_ambiguous, "), hazy ", expected.hazy, " (+-",
             expected.hazy_ambiguous, "), hidden ", expected.hidden, " (+-", expected.hidden_ambiguous,
             "), unobstructed ", expected.unobstructed, " (+-", expected.unobstructed_ambiguous, "); raycast total ",
             got.total, ", visible ", got.visible, ", hazy ", got.hazy, ", hidden ", got.hidden);
        CHECK(got.visible + got.hazy + got.hidden == got.total);
        CHECK(withinAmbiguity(got.total, expected.total, expected.total_ambiguous));
        switch (algorithm) {
            case Algorithm::Hazy:
                CHECK(withinAmbiguity(got.visible, expected.visible, expected.visible_ambiguous));
                CHECK(withinAmbiguity(got.hazy, expected.hazy, expected.hazy_ambiguous));
                CHECK(withinAmbiguity(got.hidden, expected.hidden, expected.hidden_ambiguous));
                break;
            case Algorithm::Color:
                CHECK(withinAmbiguity(got.visible, expected.visible, expected.visible_ambiguous));
                break;
            case Algorithm::FalseColor:
                CHECK(withinAmbiguity(got.visible, expected.unobstructed, expected.unobstructed_ambiguous));
                break;
        }
    }
}

bool fileExists(const std::string& path) {
    struct stat info;
    return ::stat(path.c_str(), &info) == 0;
}

// The Stanford bunny behind a crate (tests/test_model_truth.cpp's scene, smaller).
Result<Scene> bunnyScene() {
    Result<MeshData> bunny = loadObjMesh(SYNVIS_SOURCE_DIR "/data/models/stanford-bunny.obj");
    if (!bunny) return bunny.error();
    glm::vec3 low = bunny->positions.front(), high = low;
    for (const glm::vec3& p : bunny->positions) low = glm::min(low, p), high = glm::max(high, p);
    const float scale = 20.0f / std::max(high.x - low.x, std::max(high.y - low.y, high.z - low.z));
    Scene scene;
    scene.source = "<bunny behind a crate>";
    scene.materials.push_back({});
    scene.materials.back().color = {0.80f, 0.62f, 0.40f};
    scene.materials.push_back({});
    scene.materials.back().color = {0.20f, 0.30f, 0.75f};
    scene.meshes.push_back(std::move(*bunny));
    scene.meshes.push_back(makeBox({10, 14, 4}));
    Object b;
    b.name = "bunny";
    b.mesh = 0;
    b.material = 0;
    b.target = true;
    b.model = glm::translate(glm::rotate(glm::scale(glm::mat4(1.0f), glm::vec3(scale)), glm::radians(200.0f),
                                         glm::vec3(0, 1, 0)),
                             -0.5f * (low + high));
    scene.objects.push_back(b);
    Object c;
    c.name = "crate";
    c.mesh = 1;
    c.material = 1;
    c.model = glm::translate(glm::mat4(1.0f), glm::vec3(-7.0f, -4.0f, -18.0f));
    scene.objects.push_back(c);
    scene.lights.push_back({Light::Type::Ambient, glm::vec3(0.35f), glm::vec3(0, -1, 0), false});
    scene.lights.push_back({Light::Type::Directional, glm::vec3(0.65f), glm::normalize(glm::vec3(-1, -2, 1.5f)), false});
    scene.observers.push_back(
        synvis::testing::observerLookingAt({0.0f, 6.0f, -60.0f}, {0.0f, 0.0f, 0.0f}, 30.0f, 192, 192, 0.5f, 1000.0f));
    return scene;
}

}  // namespace

TEST_SUITE("raycast-backend") {

TEST_CASE("raycast makes no GL context and counts the analytic truth, every algorithm") {
    const PlanarScene planar = planarScene();
    const TruthCounts truth = analyticTruth(planar);
    const Scene scene = toSynvisScene(planar);
    auto session = openSession(scene);
    CHECK(session->backendName() == "raycast");
    CHECK(session->contextName() == "none");
    for (Algorithm algorithm : kAlgorithms) {
        const QueryResult result = evaluate(*session, planar.observer, algorithm);
        CHECK(result.context == "none");
        for (const TargetTruth& t : truth.targets) {
            const TargetResult& got = targetOf(result, t.name);
            INFO(std::string(algorithmName(algorithm)), " ", t.name, ": truth total ", t.total, " (+-", t.total_ambiguous,
                 ") visible ", t.visible, " (+-", t.visible_ambiguous, "); raycast ", got.total, " / ", got.visible);
            CHECK(t.total > 100);
            CHECK(withinAmbiguity(got.total, t.total, t.total_ambiguous));
            CHECK(withinAmbiguity(got.visible, t.visible, t.visible_ambiguous));
        }
    }
}

TEST_CASE("raycast: a GL context named for it is refused, context none is accepted") {
    SessionOptions options;
    options.backend = "raycast";
    options.context = "egl";
    auto refused = Session::create(options);
    REQUIRE_FALSE(refused.ok());
    CHECK(refused.error().kind == ErrorKind::BadInput);
    options.context = "none";
    CHECK(Session::create(options).ok());
    options.backend = "auto";  // auto with context none: the back end that needs none
    auto chosen = Session::create(options);
    REQUIRE(chosen.ok());
    CHECK((*chosen)->backendName() == "raycast");
}

TEST_CASE("raycast against the hazy truth: panes, nets, walls, fog and shadow rays, every algorithm") {
    for (const HazyCase& c : hazyCases()) {
        INFO("scene: ", c.name);
        const HazyTruthCounts truth = hazyTruth(c.hazy);
        Scene scene = toSynvisScene(c.hazy);
        auto session = openSession(scene);
        for (Algorithm algorithm : kAlgorithms)
            checkAgainstHazyTruth(truth, evaluate(*session, c.hazy.observer, algorithm), algorithm);
    }
}

TEST_CASE("raycast: a batched frame counts what one observer at a time counts") {
    const PlanarScene planar = planarScene();
    Scene scene = toSynvisScene(planar);
    std::vector<Observer> observers = {planar.observer, planar.observer, planar.observer};
    observers[1].name = "left";
    observers[1].eye += glm::dvec3(-1.5, 0.5, 0.0);
    observers[2].name = "small";
    observers[2].width = 97;
    observers[2].height = 61;
    auto session = openSession(scene);
    for (Algorithm algorithm : kAlgorithms) {
        FrameOptions batched;
        batched.batch = true;
        FrameOptions one_by_one;
        one_by_one.batch = false;
        auto a = session->evaluateFrame(observers, algorithm, batched);
        auto b = session->evaluateFrame(observers, algorithm, one_by_one);
        REQUIRE_MESSAGE(a.ok(), (a.ok() ? std::string() : a.error().message));
        REQUIRE(b.ok());
        CHECK(a->not_batched_reason.empty());
        REQUIRE(a->observers.size() == b->observers.size());
        for (std::size_t o = 0; o < a->observers.size(); ++o)
            for (std::size_t t = 0; t < a->observers[o].targets.size(); ++t) {
                const TargetResult& x = a->observers[o].targets[t];
                const TargetResult& y = b->observers[o].targets[t];
                INFO(std::string(algorithmName(algorithm)), " observer ", o, " target ", x.name);
                CHECK(x.total == y.total);
                CHECK(x.visible == y.visible);
                CHECK(x.hazy == y.hazy);
            }
    }
}

TEST_CASE("raycast: samples are the regular grid's rays; levels of detail and moved objects draw") {
    const PlanarScene planar = planarScene();
    Scene scene = toSynvisScene(planar);
    auto session = openSession(scene);
    // 4 samples: the 2 x 2 grid of the truth's own camera at twice the size.
    QueryOptions four;
    four.samples = 4;
    const QueryResult sampled = evaluate(*session, planar.observer, Algorithm::FalseColor, four);
    PlanarScene doubled = planar;
    doubled.observer.width *= 2;
    doubled.observer.height *= 2;
    const TruthCounts truth = analyticTruth(doubled);
    for (const TargetTruth& t : truth.targets) {
        const TargetResult& got = targetOf(sampled, t.name);
        INFO(t.name, ": truth in samples ", t.total, " (+-", t.total_ambiguous, ") / ", t.visible, "; raycast ",
             got.total, " / ", got.visible, " at ", sampled.samples_per_pixel, " samples per pixel");
        CHECK(withinAmbiguity(got.total, t.total, t.total_ambiguous));
        CHECK(withinAmbiguity(got.visible, t.visible, t.visible_ambiguous));
    }
    // Moving an object between queries (as a World edit does): the counts follow, nothing re-uploaded.
    Scene moved = scene;
    for (Object& o : moved.objects)
        if (o.name == "wall") o.model = glm::translate(glm::dmat4(1.0), glm::dvec3(20, 0, 0)) * o.model;
    auto moved_session = openSession(moved);
    const QueryResult open = evaluate(*moved_session, planar.observer, Algorithm::FalseColor);
    CHECK(targetOf(open, "crate").visible > targetOf(evaluate(*session, planar.observer, Algorithm::FalseColor), "crate").visible);
}

TEST_CASE("raycast: real meshes against one Embree ray per pixel, every algorithm, and levels of detail") {
    if (!fileExists(SYNVIS_SOURCE_DIR "/data/models/stanford-bunny.obj"))
        SYNVIS_SKIP("the test mesh stanford-bunny.obj is not in data/models");
    Result<Scene> scene = bunnyScene();
    REQUIRE(scene.ok());
    const Observer& observer = scene->observers.front();
    Result<TruthCounts> truth = embreeTruth(*scene, observer);
    REQUIRE(truth.ok());
    const TargetTruth* t = truth->find("bunny");
    REQUIRE(t != nullptr);
    auto session = openSession(*scene);
    for (Algorithm algorithm : {Algorithm::FalseColor, Algorithm::Color}) {
        const TargetResult got = targetOf(evaluate(*session, observer, algorithm), "bunny");
        INFO(std::string(algorithmName(algorithm)), ": truth ", t->total, " (+-", t->total_ambiguous, ") / ", t->visible, " (+-",
             t->visible_ambiguous, "); raycast ", got.total, " / ", got.visible);
        CHECK(withinAmbiguity(got.total, t->total, t->total_ambiguous));
        CHECK(withinAmbiguity(got.visible, t->visible, t->visible_ambiguous));
    }
    QueryOptions lod;
    lod.lod_error_px = 1.0;
    const TargetResult coarse = targetOf(evaluate(*session, observer, Algorithm::FalseColor, lod), "bunny");
    MESSAGE("bunny at lod_error_px 1: total ", coarse.total, " of ", t->total, " at full detail");
    CHECK(std::abs(double(coarse.total) - double(t->total)) < 0.05 * double(t->total));
}

TEST_CASE("raycast: threads change nothing but the time") {
    const PlanarScene planar = planarScene();
    Scene scene = toSynvisScene(planar);
    ::setenv("SYNVIS_RAYCAST_THREADS", "1", 1);
    auto one = openSession(scene);
    ::unsetenv("SYNVIS_RAYCAST_THREADS");
    auto all = openSession(scene);
    CHECK(one->implementationChoices().find("1 thread ") != std::string::npos);
    for (Algorithm algorithm : kAlgorithms) {
        const QueryResult a = evaluate(*one, planar.observer, algorithm);
        const QueryResult b = evaluate(*all, planar.observer, algorithm);
        for (std::size_t i = 0; i < a.targets.size(); ++i) {
            CHECK(a.targets[i].visible == b.targets[i].visible);
            CHECK(a.targets[i].hazy == b.targets[i].hazy);
            CHECK(a.targets[i].total == b.targets[i].total);
        }
    }
}

}  // TEST_SUITE("raycast-backend")

TEST_SUITE("raycast-backend-gl") {

// Against the rasteriser: a count may differ only by pixels the truth calls ambiguous (centre within
// 0.01 px of a projected edge, 0.02 px for meshes): those pixels are counted by the truths and bound
// the difference; on these scenes they are a few percent of a target's pixels at most.
TEST_CASE("raycast against fbo-mrt: differences only at edge pixels, bounded") {
    SKIP_WITHOUT_CONTEXT("egl");
    const PlanarScene planar = planarScene();
    const TruthCounts truth = analyticTruth(planar);
    const Scene scene = toSynvisScene(planar);
    auto rays = openSession(scene);
    auto gl = openSession(scene, "fbo-mrt", "egl");
    for (Algorithm algorithm : kAlgorithms) {
        const QueryResult a = evaluate(*rays, planar.observer, algorithm);
        const QueryResult b = evaluate(*gl, planar.observer, algorithm);
        for (const TargetTruth& t : truth.targets) {
            const TargetResult& x = targetOf(a, t.name);
            const TargetResult& y = targetOf(b, t.name);
            MESSAGE(std::string(algorithmName(algorithm)), " ", t.name, ": raycast ", x.total, " / ", x.visible, ", fbo-mrt ",
                    y.total, " / ", y.visible, "; edge pixels ", t.total_ambiguous, " / ", t.visible_ambiguous);
            CHECK(t.total_ambiguous < t.total / 10);
            CHECK(withinAmbiguity(x.total, y.total, t.total_ambiguous));
            CHECK(withinAmbiguity(x.visible, y.visible, t.visible_ambiguous));
        }
    }
}

TEST_CASE("synvis run --backend raycast counts where no EGL can load; fbo-mrt on egl is exit 3 there") {
    const std::string broken = "env -u DISPLAY -u WAYLAND_DISPLAY __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent "
                               "LIBGL_DRIVERS_PATH=/nonexistent ";
    const synvis::testing::CliRun gl = synvis::testing::runCli("run --backend fbo-mrt --context egl", broken);
    INFO("fbo-mrt stderr: ", gl.err);
    CHECK(gl.exit_code == 3);
    const synvis::testing::CliRun rays = synvis::testing::runCli("run --backend raycast -v", broken);
    INFO("raycast stderr: ", rays.err);
    CHECK(rays.exit_code == 0);
    CHECK(rays.out.find("raycast") != std::string::npos);
    CHECK(rays.err.find("raycast on none") != std::string::npos);
}

}  // TEST_SUITE("raycast-backend-gl")

#endif  // SYNVIS_WITH_EMBREE
