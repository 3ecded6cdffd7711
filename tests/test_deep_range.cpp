// Deep depth ranges: a scope (1 degree, near 1 cm, far 100 km) looking at a figure just behind a
// wall 1 km and 10 km away. 24-bit depth over the observer's own range resolves about 6 m at 1 km,
// so the figure used to show through the wall; the planner pulls near and far in to what is drawn,
// and the figure is hidden to the last pixel, at every near/far ratio from 1e2 to 1e9.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include <synvis/scene.hpp>
#include <synvis/scene_file.hpp>
#include <synvis/session.hpp>

#include "core/scene/mesh_primitives.hpp"
#include "tests/support/every_combination.hpp"
#include "tests/support/gl_skips.hpp"
#include "tests/support/scope_scene.hpp"

using namespace synvis;
using testing::scopeScene;

namespace {

}  // namespace

TEST_SUITE("library-gl") {

TEST_CASE("a figure 5 cm and 50 cm behind a wall at 1 km and 10 km is hidden to the last pixel (near 1 cm, far 100 km)") {
    SKIP_WITHOUT_GL();
    for (const char* backend : {"fbo-mrt", "cpu-readback"}) {
        std::unique_ptr<Session> session = testing::requireSession("egl", backend, 256, 256);
        for (double distance : {1000.0, 10000.0})
            for (double gap : {0.05, 0.5})
                for (Algorithm algorithm : {Algorithm::FalseColor, Algorithm::Color, Algorithm::Hazy}) {
                    const Scene hidden = scopeScene(distance, gap, false, 0.01f, 100000.0f);
                    const Scene open = scopeScene(distance, gap, true, 0.01f, 100000.0f);
                    REQUIRE(session->setScene(hidden).ok());
                    const auto h = session->evaluateFrame(hidden.observers, algorithm);
                    REQUIRE_MESSAGE(h.ok(), h.error().message);
                    REQUIRE(session->setScene(open).ok());
                    const auto o = session->evaluateFrame(open.observers, algorithm);
                    REQUIRE_MESSAGE(o.ok(), o.error().message);
                    const TargetResult& behind = h->observers[0].targets[0];
                    const TargetResult& beside = o->observers[0].targets[0];
                    INFO(std::string(backend), " / ", std::string(algorithmName(algorithm)), ": ", distance, " m, ", gap, " m behind: total ",
                         behind.total, ", visible ", behind.visible, ", hazy ", behind.hazy, "; beside: ", beside.visible,
                         " of ", beside.total);
                    CHECK(behind.total > 500);
                    CHECK(behind.visible == 0);
                    CHECK(behind.hazy == 0);
                    CHECK(beside.total > 500);
                    CHECK(beside.visible > 0);
                }
    }
}

TEST_CASE("near/far ratios from 1e2 to 1e9 around a wall at 1 km: the figure behind it is hidden, beside it seen") {
    SKIP_WITHOUT_GL();
    std::unique_ptr<Session> session = testing::requireSession("egl", "fbo-mrt", 256, 256);
    for (double ratio : {1e2, 1e4, 1e6, 1e7, 1e8, 1e9}) {
        const float near = float(1000.0 / std::sqrt(ratio)), far = float(1000.0 * std::sqrt(ratio));
        const Scene hidden = scopeScene(1000.0, 0.05, false, near, far);
        const Scene open = scopeScene(1000.0, 0.05, true, near, far);
        REQUIRE(session->setScene(hidden).ok());
        const auto h = session->evaluateFrame(hidden.observers, Algorithm::FalseColor);
        REQUIRE_MESSAGE(h.ok(), h.error().message);
        REQUIRE(session->setScene(open).ok());
        const auto o = session->evaluateFrame(open.observers, Algorithm::FalseColor);
        REQUIRE_MESSAGE(o.ok(), o.error().message);
        INFO("near ", near, ", far ", far);
        CHECK(h->observers[0].targets[0].total > 500);
        CHECK(h->observers[0].targets[0].visible == 0);
        CHECK(o->observers[0].targets[0].visible > 0);
        CHECK(o->observers[0].targets[0].visible == o->observers[0].targets[0].total - o->observers[0].targets[0].hidden);
    }
}

TEST_CASE("a target coplanar with an occluder: the one drawn first (file order) wins every tied pixel, every time") {
    SKIP_WITHOUT_GL();
    std::unique_ptr<Session> session = testing::requireSession("egl", "fbo-mrt", 128, 128);
    for (bool target_first : {false, true}) {
        Scene scene = scopeScene(10.0, 0.0, false, 0.1f, 100.0f);
        scene.meshes = {makeQuad(2.0f, 2.0f), makeQuad(1.0f, 1.0f)};  // the wall's plane and the figure's, both z = 10
        scene.objects[0].model = modelMatrix({0, 0, 10}, {0, 0, 0}, glm::vec3(1.0f));  // figure (mesh 1)
        scene.objects[0].mesh = 1;
        scene.objects[1].model = modelMatrix({0, 0, 10}, {0, 0, 0}, glm::vec3(1.0f));  // wall (mesh 0)
        scene.objects[1].mesh = 0;
        if (!target_first) std::swap(scene.objects[0], scene.objects[1]);
        scene.observers[0].fov_y_deg = 20.0f;
        scene.observers[0].width = scene.observers[0].height = 128;
        REQUIRE(session->setScene(scene).ok());
        for (Algorithm algorithm : {Algorithm::FalseColor, Algorithm::Color}) {
            const auto a = session->evaluateFrame(scene.observers, algorithm);
            const auto b = session->evaluate(scene.observers[0], algorithm);
            REQUIRE(a.ok());
            REQUIRE(b.ok());
            const TargetResult& t = a->observers[0].targets[0];
            const std::string order = target_first ? "figure first" : "wall first";
            INFO(order, ", ", std::string(algorithmName(algorithm)), ": ",
                 t.visible, " of ", t.total);
            CHECK(t.total > 500);
            CHECK(t.visible == (target_first ? t.total : 0));
            CHECK(b->targets[0].visible == t.visible);
        }
    }
}

}  // TEST_SUITE
