// Counts that depth cannot be trusted with say so. A scope (1 degree, near 1 cm, far 100 km) with
// its own rifle's muzzle 0.5 m in front of the eye: the planner can pull near out only to the
// muzzle, and 24-bit depth over 0.5 m .. 10 km resolves about 12 m at 10 km, coarser than a pixel's
// 0.68 m there. A figure 0.5 m behind a wall at 10 km then ties with the wall and shows through: its
// count is marked depth_ambiguous, naming the wall, rather than looking certain. Without the muzzle
// the range is fitted to the wall and the figure is hidden and trusted; beside the wall nothing
// occludes it and it is trusted however coarse depth is.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include <synvis/default_scene.hpp>
#include <synvis/scene.hpp>
#include <synvis/scene_file.hpp>
#include <synvis/session.hpp>

#include "core/query/session_access.hpp"
#include "core/rhi/device_declaration.hpp"
#include "core/scene/mesh_primitives.hpp"
#include "tests/support/every_combination.hpp"
#include "tests/support/gl_skips.hpp"
#include "tests/support/scope_scene.hpp"

using namespace synvis;

namespace {

constexpr double kWallDistance = 10000.0, kGap = 0.5;

Scene scopeWithMuzzle(bool muzzle, bool beside) {
    Scene scene = testing::scopeScene(kWallDistance, kGap, beside, 0.01f, 100000.0f);
    scene.source = "<scope with muzzle>";
    scene.meshes.push_back(makeBox({0.001f, 0.001f, 0.05f}));
    scene.materials.push_back({"steel", {0.2f, 0.2f, 0.2f}});
    // In the view's corner (the view is 8.7 mm across at 0.5 m), away from the figure.
    if (muzzle) scene.objects.push_back({"muzzle", 2, 2, false, modelMatrix({0.0035, -0.0035, 0.525}, {0, 0, 0}, {1, 1, 1})});
    return scene;
}

// 24-bit depth's step at view depth d, for near n and far f: (f - n) d^2 / (f n (2^24 - 1)).
double fixed24Resolution(double n, double f, double d) { return (f - n) * d * d / (f * n * 16777215.0); }

struct Both {
    TargetResult one_at_a_time, batched;
};

Both figureIn(Session& session, const Scene& scene, Algorithm algorithm) {
    REQUIRE(session.setScene(scene).ok());
    const auto one = session.evaluate(scene.observers[0], algorithm);
    REQUIRE_MESSAGE(one.ok(), (one.ok() ? "" : one.error().message));
    const auto frame = session.evaluateFrame(scene.observers, algorithm);
    REQUIRE_MESSAGE(frame.ok(), (frame.ok() ? "" : frame.error().message));
    return {one->targets[0], frame->observers[0].targets[0]};
}

}  // namespace

TEST_SUITE("library-gl") {

TEST_CASE("a figure behind a wall at 10 km that 24-bit depth cannot part from it is depth_ambiguous, naming the wall; reversed float depth hides it") {
    SKIP_WITHOUT_GL();
    // The muzzle's box starts 0.5 m out; the figure's far side is 10,000.9 m out.
    const double near_at_least = 0.5 * (1.0 - 1e-3), far_at_most = 10000.9 * (1.0 + 1e-3);
    const double expected = fixed24Resolution(near_at_least, far_at_most, 10000.9);
    struct Config {
        const char* backend;
        const char* disable;
    };
    for (const Config config : {Config{"fbo-mrt", ""}, Config{"fbo-mrt", "clip_control"}, Config{"rtt-copy", ""},
                                Config{"cpu-readback", ""}}) {
        std::unique_ptr<Session> session = testing::requireSession("osmesa", config.backend, 256, 256, config.disable);
        const std::string backend = std::string(config.backend) + (*config.disable ? " without clip_control" : "");
        const bool reversed = SessionAccess::device(*session).declaration().scene_depth == DepthFormat::ReversedFloat32;
        for (Algorithm algorithm : {Algorithm::FalseColor, Algorithm::Color, Algorithm::Hazy}) {
            const Both behind = figureIn(*session, scopeWithMuzzle(true, false), algorithm);
            for (const TargetResult* t : {&behind.one_at_a_time, &behind.batched}) {
                INFO(backend, " / ", algorithmName(algorithm), ": ", t->visible, " of ", t->total, " visible, resolution ",
                     t->depth_resolution_m, " m (24-bit: about ", expected, " m)");
                CHECK(t->total > 500);
                if (reversed) {
                    // Reversed float depth parts them: hidden, and trusted.
                    CHECK(t->status == TargetStatus::Ok);
                    CHECK(t->visible == 0);
                    // About depth x 2^-23: 1.2 mm at 10 km.
                    CHECK(t->depth_resolution_m == doctest::Approx(10000.9 / 8388608.0).epsilon(0.01));
                    continue;
                }
                CHECK(t->status == TargetStatus::DepthAmbiguous);
                CHECK(t->depth_ambiguous_reason.find("'wall'") != std::string::npos);
                CHECK(t->depth_resolution_m == doctest::Approx(expected).epsilon(0.01));
                CHECK(t->depth_resolution_m > 10.0);  // the "6 m at 1 km" in kind: far coarser than the gap
                // The wrong count it guards against: through 12 m of depth the 0.5 m gap does not show.
                CHECK(t->visible > 0);
            }
            if (algorithm == Algorithm::FalseColor)
                MESSAGE(backend << ": behind the wall " << behind.one_at_a_time.visible << " of "
                                << behind.one_at_a_time.total << " visible, " << std::string(to_string(behind.one_at_a_time.status))
                                << ", depth resolution " << behind.one_at_a_time.depth_resolution_m << " m");
            CHECK(behind.batched.visible == behind.one_at_a_time.visible);

            const Both fitted = figureIn(*session, scopeWithMuzzle(false, false), algorithm);
            CHECK(fitted.one_at_a_time.status == TargetStatus::Ok);
            CHECK(fitted.one_at_a_time.visible == 0);
            CHECK(fitted.one_at_a_time.depth_resolution_m < 0.01);
            CHECK(fitted.batched.status == TargetStatus::Ok);

            const Both beside = figureIn(*session, scopeWithMuzzle(true, true), algorithm);
            CHECK(beside.one_at_a_time.status == TargetStatus::Ok);
            CHECK(beside.one_at_a_time.visible > 500);
            CHECK(beside.batched.status == TargetStatus::Ok);
        }
    }
}

TEST_CASE("ordinary scenes: every counted target carries its depth resolution and none is depth_ambiguous") {
    SKIP_WITHOUT_GL();
    std::vector<Scene> scenes = {defaultScene()};
    for (const char* file : {"effects.json", "shadows.json", "patrol.json"}) {
        auto loaded = loadSceneFile(std::string(SYNVIS_SOURCE_DIR) + "/docs/scenes/" + file);
        REQUIRE(loaded.ok());
        scenes.push_back(*loaded);
    }
    for (const std::string& backend : testing::backendsUnderTest()) {
        std::unique_ptr<Session> session = testing::requireSession("osmesa", backend, 512, 512);
        for (const Scene& scene : scenes) {
            REQUIRE(session->setScene(scene).ok());
            const auto frame = session->evaluateFrame(scene.observers, Algorithm::Hazy);
            REQUIRE(frame.ok());
            for (const QueryResult& r : frame->observers)
                for (const TargetResult& t : r.targets) {
                    INFO(backend, " / ", scene.source, " / ", r.observer, " / ", t.name, ": ", to_string(t.status), " ",
                         t.depth_ambiguous_reason);
                    CHECK(t.status != TargetStatus::DepthAmbiguous);
                    if (t.total > 0) CHECK(t.depth_resolution_m > 0.0);
                    if (t.total > 0) CHECK(t.depth_resolution_m < 0.05);
                }
        }
    }
}

TEST_CASE("the JSON carries depth_resolution_m, and depth_ambiguous_reason with that status") {
    SKIP_WITHOUT_GL();
    std::unique_ptr<Session> session = testing::requireSession("osmesa", "cpu-readback", 256, 256);
    const Scene scene = scopeWithMuzzle(true, false);
    REQUIRE(session->setScene(scene).ok());
    const auto r = session->evaluate(scene.observers[0], Algorithm::FalseColor);
    REQUIRE(r.ok());
    const auto j = nlohmann::json::parse(toJson(*r));
    const auto& t = j["targets"][0];
    CHECK(t["status"] == "depth_ambiguous");
    CHECK(t["depth_resolution_m"].get<double>() == doctest::Approx(r->targets[0].depth_resolution_m));
    CHECK(t["depth_ambiguous_reason"].get<std::string>().find("'wall'") != std::string::npos);
}

}  // TEST_SUITE
