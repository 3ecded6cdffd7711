// Reversed Z with 32-bit float depth on fbo-mrt (DeviceDeclaration::scene_depth): the projection's
// depth row alone changes (x, y and w, and so coverage, bit for bit the 24-bit path's), a scope
// whose near the planner cannot pull in (something reaches its near plane) still parts a figure
// 0.5 m behind a wall at 10 km, where 24-bit depth shows it through the wall, ordinary scenes count
// exactly as with 24-bit depth one at a time and batched, a coplanar tie still goes to the first
// drawn, and the caps and `synvis info` say which depth a back end draws.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <synvis/default_scene.hpp>
#include <synvis/scene.hpp>
#include <synvis/scene_file.hpp>
#include <synvis/session.hpp>

#include "core/query/depth_fit.hpp"
#include "core/query/session_access.hpp"
#include "core/rhi/device_declaration.hpp"
#include "core/rhi/backend.hpp"
#include "core/scene/mesh_primitives.hpp"
#include "tests/support/every_combination.hpp"
#include "tests/support/gl_skips.hpp"
#include "tests/support/scope_scene.hpp"
#include "tests/support/gl_test_fixtures.hpp"

using namespace synvis;
using testing::countEach;
using testing::countFrame;

namespace {

const char* const kTwentyFourBit = "clip_control";  // the mask that takes fbo-mrt back to 24-bit depth

Observer frontObserver(float near, float far) {
    Observer o;
    o.name = "o";
    o.eye = {0.3, -0.2, 0.1};
    o.look_at = {0.5, 0.4, 50.0};
    o.fov_y_deg = 30.0f;
    o.width = 64;
    o.height = 48;
    o.near_plane = near;
    o.far_plane = far;
    return o;
}

// A scope (1 degree, near 1 cm, far 100 km) at a wall 40 m square and 20 cm thick 10 km away, a
// figure 0.5 m behind it (or beside it), and a thin post from the eye to 0.6 m out in the view's
// corner: it reaches the near plane, so the planner keeps the observer's own near and far.
Scene scopeScene(bool beside) {
    Scene scene = testing::scopeScene(10000.0, 0.5, beside, 0.01f, 100000.0f);
    scene.meshes.push_back(makeBox({0.002f, 0.002f, 0.6f}));
    scene.objects.push_back({"post", 2, 0, false, modelMatrix({0.005, 0.005, 0.3}, {0, 0, 0}, glm::dvec3(1.0))});
    return scene;
}

Scene sceneFile(const char* name) {
    auto scene = loadSceneFile(std::string(SYNVIS_SOURCE_DIR) + "/docs/scenes/" + name);
    REQUIRE_MESSAGE(scene.ok(), (scene.ok() ? "" : scene.error().message));
    return *scene;
}

// An fbo-mrt session with reversed float depth, or (with kTwentyFourBit) 24-bit; a case stops
// (skipped) where this context has no glClipControl or float depth.
std::unique_ptr<Session> fboMrtSession(const std::string& disable, int width = 256, int height = 256) {
    std::unique_ptr<Session> session = testing::requireSession("egl", "fbo-mrt", width, height, disable);
    return session;
}

bool drawsReversed(Session& session) {
    return SessionAccess::device(session).declaration().scene_depth == DepthFormat::ReversedFloat32;
}

// Every target's counts, rectangle and colour difference, or the first that differs.
std::string firstDifference(const std::vector<QueryResult>& a, const std::vector<QueryResult>& b) {
    if (a.size() != b.size()) return "observer counts differ";
    for (std::size_t o = 0; o < a.size(); ++o) {
        if (a[o].targets.size() != b[o].targets.size()) return "target counts differ";
        for (std::size_t t = 0; t < a[o].targets.size(); ++t) {
            const TargetResult &x = a[o].targets[t], &y = b[o].targets[t];
            if (x.total != y.total || x.visible != y.visible || x.hazy != y.hazy || x.status != y.status ||
                x.screen_rect.x != y.screen_rect.x || x.screen_rect.y != y.screen_rect.y ||
                x.screen_rect.width != y.screen_rect.width || x.screen_rect.height != y.screen_rect.height ||
                x.mean_color_difference != y.mean_color_difference)
                return "observer " + std::to_string(o) + " target " + x.name + ": " + std::to_string(x.visible) + "/" +
                       std::to_string(x.hazy) + "/" + std::to_string(x.total) + " vs " + std::to_string(y.visible) +
                       "/" + std::to_string(y.hazy) + "/" + std::to_string(y.total);
        }
    }
    return {};
}

}  // namespace

TEST_SUITE("core") {

TEST_CASE("the reversed depth row: window depth 1 at near and 0 at far, rows x, y and w the 24-bit path's bit for bit") {
    const Observer o = frontObserver(0.5f, 2000.0f);
    const glm::dmat4 standard = o.projection(), reversed = projectionFor(o, DepthFormat::ReversedFloat32);
    CHECK(projectionFor(o, DepthFormat::Fixed24) == standard);
    for (int column = 0; column < 4; ++column)
        for (int row : {0, 1, 3}) CHECK(reversed[column][row] == standard[column][row]);
    const auto windowDepth = [&](double d) {
        const glm::dvec4 clip = reversed * glm::dvec4(0.1, -0.2, -d, 1.0);
        return clip.z / clip.w;  // clip depth [0, 1]: window depth itself
    };
    CHECK(windowDepth(0.5) == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(std::abs(windowDepth(2000.0)) < 1e-12);
    CHECK(windowDepth(10.0) > windowDepth(11.0));  // nearer is larger
    // n (f - d) / (d (f - n)), as depthResolutionAt reckons it
    CHECK(windowDepth(100.0) == doctest::Approx(0.5 * 1900.0 / (100.0 * 1999.5)).epsilon(1e-12));

    // Every object's mvp: rows x, y and w equal to modelViewProjection's in float, bit for bit.
    const glm::dmat4 model = modelMatrix({3.25, -1.5, 40.0}, {10, 33, -7}, {1.5, 0.75, 2.0});
    const glm::mat4 a = modelViewProjection(o, model);
    const glm::mat4 b = modelViewProjectionFor(o, model, DepthFormat::ReversedFloat32);
    for (int column = 0; column < 4; ++column)
        for (int row : {0, 1, 3}) CHECK(a[column][row] == b[column][row]);
    CHECK(a[2][2] != b[2][2]);
    CHECK(modelViewProjectionFor(o, model, DepthFormat::Fixed24) == a);
}

TEST_CASE("depth resolution at 1 km and 10 km (near 1 cm, far 100 km): 24-bit fixed and reversed 32-bit float") {
    DepthRange fixed{0.01f, 100000.0f, false, DepthFormat::Fixed24};
    DepthRange reversed = fixed;
    reversed.format = DepthFormat::ReversedFloat32;
    const double f1 = depthResolutionAt(fixed, 1000.0), f10 = depthResolutionAt(fixed, 10000.0);
    const double r1 = depthResolutionAt(reversed, 1000.0), r10 = depthResolutionAt(reversed, 10000.0);
    MESSAGE("depth resolution, near 0.01 m, far 100 km: 24-bit fixed ", f1, " m at 1 km, ", f10,
            " m at 10 km; reversed 32-bit float ", r1, " m at 1 km, ", r10, " m at 10 km");
    CHECK(f1 > 5.0);   // about 6 m
    CHECK(f10 > 500.0);  // about 600 m: a figure 0.5 m behind a wall ties with it
    CHECK(r1 < 1000.0 * std::ldexp(1.0, -22));  // about depth x 2^-23
    CHECK(r10 < 10000.0 * std::ldexp(1.0, -22));
    CHECK(r10 < 0.01);
}

TEST_CASE("the depth-range refusal: 24-bit refuses far / near past 2^24; reversed float only what float cannot hold") {
    CHECK(depthRangeProblemFor(0.01, 100000.0, DepthFormat::Fixed24).empty());
    CHECK_FALSE(depthRangeProblemFor(1e-4, 1e4, DepthFormat::Fixed24).empty());  // 1e8 > 2^24
    CHECK(depthRangeProblemFor(1e-4, 1e4, DepthFormat::ReversedFloat32).empty());
    CHECK(depthRangeProblemFor(1e-6, 1e20, DepthFormat::ReversedFloat32).empty());  // 1e26
    const std::string past = depthRangeProblemFor(1e-20, 1e20, DepthFormat::ReversedFloat32);  // 1e40
    CHECK(past.find("reversed 32-bit float") != std::string::npos);
    CHECK(past.find("2^100") != std::string::npos);
    CHECK_FALSE(depthRangeProblemFor(0.0, 1.0, DepthFormat::ReversedFloat32).empty());
    CHECK_FALSE(depthRangeProblemFor(1.0, INFINITY, DepthFormat::ReversedFloat32).empty());
    CHECK_FALSE(depthRangeProblemFor(1e-45, 1.0, DepthFormat::ReversedFloat32).empty());  // n f / (f - n) not a float
    CHECK(std::string(depthFormatText(DepthFormat::ReversedFloat32)) == "32-bit float, reversed");
    CHECK(std::string(depthFormatText(DepthFormat::Fixed24)) == "24-bit fixed");
}

}  // TEST_SUITE

TEST_SUITE("depth-gl") {

TEST_CASE("fbo-mrt declares reversed float depth where clip_control and depth_buffer_float are; masked, 24-bit; other back ends 24-bit") {
    SKIP_WITHOUT_GL();
    std::unique_ptr<Session> reversed = fboMrtSession("");
    const Caps& caps = SessionAccess::device(*reversed).caps();
    INFO(caps.versionLine());
    const DepthFormat declared = SessionAccess::device(*reversed).declaration().scene_depth;
    CHECK((declared == DepthFormat::ReversedFloat32) == (caps.clip_control && caps.depth_buffer_float));
    if (declared != DepthFormat::ReversedFloat32) {
        testing::recordSkip("this context has no glClipControl or float depth: fbo-mrt draws 24-bit depth");
        return;
    }
    CHECK(sceneDepthText("fbo-mrt", caps) == "32-bit float, reversed");
    CHECK(sceneDepthText("rtt-copy", caps) == "24-bit fixed");
    CHECK(SessionAccess::device(*reversed).choices().find("depth: 32-bit float, reversed") != std::string::npos);
    for (const char* mask : {"clip_control", "depth_buffer_float", "GL_ARB_clip_control"}) {
        std::unique_ptr<Session> fixed = fboMrtSession(mask);
        const Caps& masked = SessionAccess::device(*fixed).caps();
        INFO(mask);
        CHECK(SessionAccess::device(*fixed).declaration().scene_depth == DepthFormat::Fixed24);
        CHECK(sceneDepthText("fbo-mrt", masked) == "24-bit fixed");
    }
    std::unique_ptr<Session> cpu = testing::requireSession("egl", "cpu-readback", 64, 64);
    CHECK(SessionAccess::device(*cpu).declaration().scene_depth == DepthFormat::Fixed24);

    const Scene scene = scopeScene(false);
    REQUIRE(reversed->setScene(scene).ok());
    const std::string plan = reversed->explain(scene.observers[0], Algorithm::Hazy);
    CHECK(plan.find("depth: 32-bit float, reversed") != std::string::npos);
    std::unique_ptr<Session> fixed = fboMrtSession(kTwentyFourBit);
    REQUIRE(fixed->setScene(scene).ok());
    CHECK(fixed->explain(scene.observers[0], Algorithm::Hazy).find("depth: 24-bit fixed") != std::string::npos);
}

TEST_CASE("synvis info: clip_control and depth_buffer_float among the caps, each back end's depth") {
    SKIP_WITHOUT_GL();
    const testing::CliRun info = testing::runCli("info --json");
    INFO("stderr: ", info.err);
    REQUIRE(info.exit_code == 0);
    const nlohmann::json report = nlohmann::json::parse(info.out, nullptr, false);
    REQUIRE(report.is_object());
    bool seen_reversed = false;
    for (const nlohmann::json& context : report["contexts"]) {
        if (context.value("works", false) != true) continue;
        const nlohmann::json& flags = context["caps"]["capabilities"];
        REQUIRE(flags.contains("clip_control"));
        REQUIRE(flags.contains("depth_buffer_float"));
        const bool both = flags["clip_control"] == true && flags["depth_buffer_float"] == true;
        for (const nlohmann::json& backend : context["backends"]) {
            const std::string expected = backend["name"] == "fbo-mrt" && both ? "32-bit float, reversed" : "24-bit fixed";
            CHECK(backend["depth"] == expected);
            seen_reversed = seen_reversed || expected != "24-bit fixed";
        }
    }
    const testing::CliRun text = testing::runCli("info");
    REQUIRE(text.exit_code == 0);
    if (seen_reversed) CHECK(text.out.find("can run (depth: 32-bit float, reversed)") != std::string::npos);
    CHECK(text.out.find("clip_control") != std::string::npos);
}

TEST_CASE("a scope the planner cannot fit (near 1 cm, far 100 km): reversed float depth hides a figure 0.5 m behind a wall at 10 km, 24-bit shows it") {
    SKIP_WITHOUT_GL();
    std::unique_ptr<Session> reversed = fboMrtSession("");
    if (!drawsReversed(*reversed)) {
        testing::recordSkip("this context has no glClipControl or float depth: fbo-mrt draws 24-bit depth");
        return;
    }
    std::unique_ptr<Session> fixed = fboMrtSession(kTwentyFourBit);
    REQUIRE_FALSE(drawsReversed(*fixed));
    const Scene hidden = scopeScene(false), open = scopeScene(true);
    REQUIRE(reversed->setScene(hidden).ok());
    const std::string plan = reversed->explain(hidden.observers[0], Algorithm::FalseColor);
    REQUIRE_MESSAGE(plan.find("depth range: near") == std::string::npos, plan);  // the post reaches near: not fitted
    for (Algorithm algorithm : {Algorithm::FalseColor, Algorithm::Color, Algorithm::Hazy}) {
        for (bool batched : {false, true}) {
            const auto count = [&](Session& session, const Scene& scene) {
                return batched ? countFrame(session, scene, algorithm) : countEach(session, scene, algorithm);
            };
            const TargetResult behind = count(*reversed, hidden)[0].targets[0];
            const TargetResult beside = count(*reversed, open)[0].targets[0];
            const TargetResult through = count(*fixed, hidden)[0].targets[0];
            MESSAGE(std::string(algorithmName(algorithm)), std::string(batched ? " batched" : " one at a time"),
                    ": figure 0.5 m behind the wall at 10 km, reversed float: visible ", behind.visible, ", hazy ",
                    behind.hazy, " of ", behind.total, "; beside: ", beside.visible, " of ", beside.total,
                    "; 24-bit: visible ", through.visible, ", hazy ", through.hazy, " of ", through.total);
            CHECK(behind.total > 500);
            CHECK(behind.visible == 0);
            CHECK(behind.hazy == 0);
            CHECK(beside.total > 500);
            CHECK(beside.visible > 0);
            CHECK(beside.visible == beside.total);
            // The control: 24-bit depth ties the figure with the wall, and the first drawn shows.
            CHECK(through.total == behind.total);
            CHECK(through.visible + through.hazy > through.total / 2);
        }
    }
}

TEST_CASE("reversed float depth counts exactly as 24-bit on ordinary scenes, one at a time and batched, in every algorithm") {
    SKIP_WITHOUT_GL();
    std::unique_ptr<Session> reversed = fboMrtSession("", 512, 512);
    if (!drawsReversed(*reversed)) {
        testing::recordSkip("this context has no glClipControl or float depth: fbo-mrt draws 24-bit depth");
        return;
    }
    std::unique_ptr<Session> fixed = fboMrtSession(kTwentyFourBit, 512, 512);
    struct Named {
        const char* name;
        Scene scene;
    };
    Scene shadows = sceneFile("shadows.json");
    bool shadowed = false;
    for (const Light& light : shadows.lights) shadowed = shadowed || light.shadows;
    REQUIRE(shadowed);
    const std::vector<Named> scenes = {{"default", defaultScene()}, {"effects.json", sceneFile("effects.json")},
                                       {"shadows.json", shadows}};
    for (const Named& named : scenes)
        for (Algorithm algorithm : {Algorithm::FalseColor, Algorithm::Color, Algorithm::Hazy}) {
            INFO(named.name, " / ", std::string(algorithmName(algorithm)));
            const std::vector<QueryResult> each_r = countEach(*reversed, named.scene, algorithm);
            const std::vector<QueryResult> each_f = countEach(*fixed, named.scene, algorithm);
            const std::vector<QueryResult> frame_r = countFrame(*reversed, named.scene, algorithm);
            const std::vector<QueryResult> frame_f = countFrame(*fixed, named.scene, algorithm);
            long long visible = 0, total = 0;
            for (const QueryResult& r : each_r)
                for (const TargetResult& t : r.targets) visible += t.visible, total += t.total;
            CHECK(total > 0);
            CHECK(visible > 0);
            CHECK(firstDifference(each_r, each_f) == "");
            CHECK(firstDifference(frame_r, frame_f) == "");
            CHECK(firstDifference(frame_r, each_r) == "");
        }
}

TEST_CASE("coplanar with reversed float depth: the first drawn wins every tied pixel, as with 24-bit") {
    SKIP_WITHOUT_GL();
    for (const char* disable : {"", kTwentyFourBit}) {
        std::unique_ptr<Session> session = fboMrtSession(disable, 128, 128);
        INFO(std::string(disable[0] ? "24-bit" : "reversed float"), " depth");
        for (bool target_first : {false, true}) {
            Scene scene = scopeScene(false);
            scene.objects.pop_back();  // no post: the range is fitted, as an ordinary scene's is
            scene.meshes = {makeQuad(2.0f, 2.0f), makeQuad(1.0f, 1.0f)};  // both in the plane z = 10
            scene.objects[0].model = modelMatrix({0, 0, 10}, {0, 0, 0}, glm::dvec3(1.0));  // figure
            scene.objects[0].mesh = 1;
            scene.objects[1].model = modelMatrix({0, 0, 10}, {0, 0, 0}, glm::dvec3(1.0));  // wall
            scene.objects[1].mesh = 0;
            if (!target_first) std::swap(scene.objects[0], scene.objects[1]);
            scene.observers[0].fov_y_deg = 20.0f;
            scene.observers[0].near_plane = 0.1f;
            scene.observers[0].far_plane = 100.0f;
            scene.observers[0].width = scene.observers[0].height = 128;
            for (Algorithm algorithm : {Algorithm::FalseColor, Algorithm::Color, Algorithm::Hazy}) {
                const TargetResult each = countEach(*session, scene, algorithm)[0].targets[0];
                const TargetResult frame = countFrame(*session, scene, algorithm)[0].targets[0];
                INFO(std::string(target_first ? "figure first" : "wall first"), ", ", std::string(algorithmName(algorithm)), ": ",
                     each.visible, " of ", each.total);
                CHECK(each.total > 500);
                CHECK(each.visible == (target_first ? each.total : 0));
                CHECK(frame.visible == each.visible);
                CHECK(frame.total == each.total);
            }
        }
    }
}

}  // TEST_SUITE
