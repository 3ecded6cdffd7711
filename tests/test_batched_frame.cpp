// Batched frames against the reference: every observer's scene pass on scene pages, every (observer,
// target) pass on atlas pages, each at its own pixels, counted from one read-back per page, must
// give the one-at-a-time query's counts bit for bit, on every context, back end, algorithm and
// reduction; against an independent truth (Embree rays through pixel centres) on a scene of many
// observers and targets; with figures of thousands of triangles; with targets on the view's edge
// and one that fills its view.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <synvis/frame.hpp>
#include <synvis/session.hpp>
#include <synvis/world.hpp>

#include "core/query/session_access.hpp"
#include "core/rhi/rhi.hpp"
#include "examples/synvis/scale_scene.hpp"
#include "tests/support/every_combination.hpp"
#include "tests/support/gl_skips.hpp"
#include "tests/support/mixed_scale_scene.hpp"
#if SYNVIS_WITH_EMBREE
#include "tests/truth/embree_truth.hpp"
#endif

using namespace synvis;
using synvis::testing::contextsUnderTest;
using synvis::testing::backendsUnderTest;
using synvis::testing::reductionsFor;
using synvis::testing::runsOn;

namespace {

// Observers of different sizes (tiles of several sizes on a page), boxes among walls, and the
// effects that make colour and hazy differ from false-colour: translucent walls and shadows.
Scene mixedScene(int observers, int targets, bool effects, bool shadows = true) {
    testing::MixedSceneOptions options;
    options.observers = observers;
    options.targets = targets;
    options.sizes = {{128, 96}, {96, 128}, {112, 112}, {80, 64}, {128, 128}, {64, 80}};
    options.glass = effects;
    options.shadows = shadows;
    return testing::mixedScaleScene(options);
}

void checkSameCounts(const FrameResult& got, const FrameResult& reference, const std::string& what) {
    REQUIRE(got.observers.size() == reference.observers.size());
    for (std::size_t o = 0; o < got.observers.size(); ++o) {
        const QueryResult& a = got.observers[o];
        const QueryResult& b = reference.observers[o];
        REQUIRE(a.targets.size() == b.targets.size());
        for (std::size_t t = 0; t < a.targets.size(); ++t) {
            const TargetResult& x = a.targets[t];
            const TargetResult& y = b.targets[t];
            INFO(what, ": ", a.observer, " / ", x.name, ": ", x.total, "/", x.visible, "/", x.hazy, " vs ", y.total,
                 "/", y.visible, "/", y.hazy, " (total/visible/hazy), status ", to_string(x.status), " vs ",
                 to_string(y.status));
            CHECK(x.total == y.total);
            CHECK(x.visible == y.visible);
            CHECK(x.hazy == y.hazy);
            CHECK(x.status == y.status);
            CHECK(x.screen_rect == y.screen_rect);
            CHECK(std::abs(x.mean_color_difference - y.mean_color_difference) <=
                  1e-9 * std::max(std::abs(y.mean_color_difference), 1e-300));
        }
    }
}

// Not a vacuous comparison: pixels counted, some hidden, some targets left out.
void checkNonTrivial(const FrameResult& frame, bool expect_hazy) {
    std::uint64_t total = 0, visible = 0, hazy = 0;
    int skipped = 0;
    for (const QueryResult& r : frame.observers)
        for (const TargetResult& t : r.targets) {
            total += t.total, visible += t.visible, hazy += t.hazy;
            skipped += t.status != TargetStatus::Ok;
        }
    INFO("total ", total, ", visible ", visible, ", hazy ", hazy, ", targets without a pass ", skipped);
    CHECK(total > 2000);
    CHECK(visible > 0);
    CHECK(visible + hazy < total);
    if (expect_hazy) CHECK(hazy > 0);
}

Result<FrameResult> frameOf(Session& session, const Scene& scene, Algorithm algorithm, const FrameOptions& options) {
    return session.evaluateFrame(scene.observers, algorithm, options);
}

}  // namespace

TEST_SUITE("frame-gl") {
    TEST_CASE("batched frames count what one query at a time counts, on every context, back end, algorithm and reduction") {
        SKIP_WITHOUT_GL();
        // Hazy with shadows: each target alone a pass of its own after its self-shadow map. Colour
        // and false-colour without: the targets of an atlas page drawn in one pass.
        const Scene shadowed = mixedScene(6, 10, true), unshadowed = mixedScene(6, 10, true, false);
        for (const std::string& context : contextsUnderTest()) {
            for (const std::string& backend : backendsUnderTest()) {
                if (!runsOn(backend, context)) continue;
                auto session = testing::requireSession(context, backend, 128, 128);
                for (Algorithm algorithm : allAlgorithms()) {
                    const Scene& scene = algorithm == Algorithm::Hazy ? shadowed : unshadowed;
                    REQUIRE(session->setScene(scene).ok());
                    Result<FrameResult> batched = frameOf(*session, scene, algorithm, {});
                    REQUIRE_MESSAGE(batched.ok(), context, "/", backend, ": ", batched.error().message);
                    CHECK(batched->batched);
                    // Views overlap on a page only where their targets do not; targets of one view overlap.
                    CHECK(batched->scene_pages >= 1);
                    CHECK(batched->scene_pages < 6);
                    CHECK(batched->atlas_pages > 1);
                    checkNonTrivial(*batched, algorithm == Algorithm::Hazy);
                    for (const std::string& reduction : reductionsFor(backend)) {
                        FrameOptions reference;
                        reference.batch = false;
                        reference.reduction = *parseReduction(reduction);
                        Result<FrameResult> one_by_one = frameOf(*session, scene, algorithm, reference);
                        REQUIRE_MESSAGE(one_by_one.ok(), context, "/", backend, "/", reduction, ": ",
                                        one_by_one.error().message);
                        CHECK_FALSE(one_by_one->batched);
                        const std::string what = context + "/" + backend + "/" + algorithmName(algorithm) + "/" + reduction;
                        checkSameCounts(*batched, *one_by_one, what);
                    }
                }
            }
        }
    }

    TEST_CASE("targets on a view's edge and a target that fills its view: nothing bleeds between passes on a page") {
        SKIP_WITHOUT_GL();
        Scene scene = mixedScene(4, 8, false);
        for (Observer& o : scene.observers) o.width = o.height = 100;
        // The fourth observer stands before target 0, which fills its view (a rectangle as large as a page).
        const glm::vec3 at(scene.objects[scene.targetIndices()[0]].model[3]);
        scene.observers[3].eye = at + glm::vec3(0.0f, 0.0f, -0.6f);
        scene.observers[3].look_at = at;
        scene.observers[3].near_plane = 0.01f;
        auto session = testing::requireSession("egl", "fbo-mrt", 128, 128);
        REQUIRE(session->setScene(scene).ok());
        FrameOptions reference;
        reference.batch = false;
        reference.reduction = *parseReduction("cpu");
        for (Algorithm algorithm : {Algorithm::FalseColor, Algorithm::Color}) {
            Result<FrameResult> batched = frameOf(*session, scene, algorithm, {});
            Result<FrameResult> one_by_one = frameOf(*session, scene, algorithm, reference);
            REQUIRE(batched.ok());
            REQUIRE(one_by_one.ok());
            checkSameCounts(*batched, *one_by_one, algorithmName(algorithm));
            int on_edge = 0;
            bool fills_view = false;
            for (const QueryResult& r : batched->observers)
                for (const TargetResult& t : r.targets) {
                    if (t.screen_rect.empty()) continue;
                    on_edge += t.screen_rect.x == 0 || t.screen_rect.y == 0 || t.screen_rect.x + t.screen_rect.width == 100 ||
                               t.screen_rect.y + t.screen_rect.height == 100;
                    fills_view |= t.screen_rect.width == 100 && t.screen_rect.height == 100 && t.total > 5000;
                }
            CHECK_MESSAGE(on_edge >= 2, "the scene must put targets on tile edges for this test to mean anything");
            CHECK_MESSAGE(fills_view, "observer 3 must see target 0 fill its view");
        }
    }

#if SYNVIS_WITH_EMBREE
    TEST_CASE("a batched frame of 8 observers and 16 targets against Embree rays through pixel centres") {
        SKIP_WITHOUT_GL();
        Scene scene = mixedScene(8, 16, false);
        auto session = testing::requireSession("egl", "fbo-mrt", 128, 128);
        REQUIRE(session->setScene(scene).ok());
        Result<FrameResult> frame = frameOf(*session, scene, Algorithm::FalseColor, {});
        REQUIRE(frame.ok());
        REQUIRE(frame->batched);
        std::uint64_t counted = 0;
        for (std::size_t o = 0; o < scene.observers.size(); ++o) {
            Result<truth::TruthCounts> truth = truth::embreeTruth(scene, scene.observers[o]);
            REQUIRE(truth.ok());
            const QueryResult& got = frame->observers[o];
            REQUIRE(got.targets.size() == truth->targets.size());
            for (std::size_t t = 0; t < got.targets.size(); ++t) {
                const truth::TargetTruth& expected = truth->targets[t];
                const TargetResult& x = got.targets[t];
                INFO(got.observer, " / ", x.name, ": ", x.total, "/", x.visible, " vs truth ", expected.total, " (+-",
                     expected.total_ambiguous, ") / ", expected.visible, " (+-", expected.visible_ambiguous, ")");
                CHECK(truth::withinAmbiguity(x.total, expected.total, expected.total_ambiguous));
                CHECK(truth::withinAmbiguity(x.visible, expected.visible, expected.visible_ambiguous));
                counted += x.total;
            }
        }
        CHECK(counted > 2000);
    }
#endif

    TEST_CASE("figures of thousands of triangles: batched equals one at a time in every algorithm") {
        SKIP_WITHOUT_GL();
        const std::vector<std::string> models = cli::scaleSceneModels(SYNVIS_SOURCE_DIR "/data/models");
        if (models.empty()) {
            MESSAGE("not tested: no models in data/models");
            return;
        }
        cli::ScaleSceneOptions options;
        options.observers = 12;
        options.targets = 24;
        options.walls = 16;
        options.width = options.height = 128;
        options.arena_radius = 10.0f;
        options.target_models = models;
        options.seed = 3;
        Result<Scene> made = cli::makeScaleScene(options);
        REQUIRE(made.ok());
        Scene scene = std::move(*made);
        scene.lights[1].shadows = true;
        for (const char* backend : {"fbo-mrt", "cpu-readback"}) {
            auto session = testing::requireSession("egl", backend, 128, 128);
            REQUIRE(session->setScene(scene).ok());
            FrameOptions reference;
            reference.batch = false;
            reference.reduction = *parseReduction("cpu");
            for (Algorithm algorithm : allAlgorithms()) {
                Result<FrameResult> batched = frameOf(*session, scene, algorithm, {});
                Result<FrameResult> one_by_one = frameOf(*session, scene, algorithm, reference);
                REQUIRE(batched.ok());
                REQUIRE(one_by_one.ok());
                checkSameCounts(*batched, *one_by_one, std::string(backend) + "/" + algorithmName(algorithm) + ", figures");
                checkNonTrivial(*batched, false);
            }
        }
    }

    TEST_CASE("a world: entities move, hide and appear, observers come and go, and nothing is uploaded again") {
        SKIP_WITHOUT_GL();
        auto session = testing::requireSession("egl", "fbo-mrt", 128, 128);
        Result<std::unique_ptr<World>> made = World::create(*session, mixedScene(4, 8, false));
        REQUIRE_MESSAGE(made.ok(), made.error().message);
        World& world = **made;
        REQUIRE(world.evaluate(Algorithm::FalseColor).ok());
        const rhi::GlObjectCounts settled = SessionAccess::device(*session).liveGlObjects();

        // Frame 2: targets walk, one hides, a wall appears before observer 0, observer 2 leaves.
        const std::vector<EntityId> targets = world.targetIds();
        REQUIRE(targets.size() == 8);
        for (std::size_t i = 0; i < targets.size(); ++i) {
            glm::mat4 model = world.entity(targets[i])->model;
            model[3] += glm::vec4(0.7f * float(i % 3) - 0.7f, 0.0f, 0.5f, 0.0f);
            REQUIRE(world.setTransform(targets[i], model).ok());
        }
        REQUIRE(world.setVisible(targets[5], false).ok());
        const Observer first = world.scene().observers[0];
        Entity wall{"new wall", 1, 1, glm::mat4(1.0f), false, true};
        wall.model[3] = glm::vec4(glm::mix(first.eye, first.look_at, 0.3f), 1.0f);
        REQUIRE(world.addEntity(wall).ok());
        REQUIRE(world.removeObserver(world.observerIds()[2]).ok());

        Result<FrameResult> moved = world.evaluate(Algorithm::FalseColor);
        REQUIRE(moved.ok());
        CHECK(moved->observers.size() == 3);
        CHECK(moved->observers[0].targets.size() == 7);
        CHECK(SessionAccess::device(*session).liveGlObjects() == settled);

        // The reference: the same world as a plain scene, in a session of its own, one query at a time.
        const Scene now = world.scene();
        auto fresh = testing::requireSession("egl", "fbo-mrt", 128, 128);
        REQUIRE(fresh->setScene(now).ok());
        FrameOptions reference;
        reference.batch = false;
        Result<FrameResult> expected = fresh->evaluateFrame(now.observers, Algorithm::FalseColor, reference);
        REQUIRE(expected.ok());
        checkSameCounts(*moved, *expected, "world after moves");

        // Misuse is an error with a hint, not a crash.
        CHECK_FALSE(world.setTransform(9999, glm::mat4(1.0f)).ok());
        CHECK(world.removeEntity(targets[0]).ok());
        CHECK_FALSE(world.setVisible(targets[0], true).ok());  // removed
        Entity bad{"bad", 99, 0, glm::mat4(1.0f), true, true};
        Result<EntityId> refused = world.addEntity(bad);
        REQUIRE_FALSE(refused.ok());
        CHECK(refused.error().message.find("mesh 99") != std::string::npos);
        glm::mat4 nan_model(1.0f);
        nan_model[3][0] = std::nanf("");
        CHECK_FALSE(world.setTransform(targets[1], nan_model).ok());
    }

    TEST_CASE("targets beyond an observer's range are out_of_range and cost it no pass") {
        SKIP_WITHOUT_GL();
        Scene scene = mixedScene(4, 12, false);
        auto session = testing::requireSession("egl", "fbo-mrt", 128, 128);
        REQUIRE(session->setScene(scene).ok());
        Result<FrameResult> unlimited = frameOf(*session, scene, Algorithm::FalseColor, {});
        REQUIRE(unlimited.ok());
        for (Observer& o : scene.observers) o.range = 15.0f;  // the ring is 15 m out: the far side is beyond
        Result<FrameResult> ranged = frameOf(*session, scene, Algorithm::FalseColor, {});
        REQUIRE(ranged.ok());
        int out_of_range = 0;
        for (std::size_t o = 0; o < scene.observers.size(); ++o)
            for (std::size_t t = 0; t < ranged->observers[o].targets.size(); ++t) {
                const TargetResult& r = ranged->observers[o].targets[t];
                const TargetResult& u = unlimited->observers[o].targets[t];
                if (r.status == TargetStatus::OutOfRange) {
                    ++out_of_range;
                    CHECK(r.total == 0);
                    CHECK(r.screen_rect.empty());
                } else {
                    CHECK(r.total == u.total);  // in range: the same counts as without a range
                    CHECK(r.visible == u.visible);
                }
            }
        CHECK(out_of_range > 0);
        CHECK(ranged->pairs_drawn < unlimited->pairs_drawn);
        FrameOptions reference;
        reference.batch = false;
        Result<FrameResult> one_by_one = frameOf(*session, scene, Algorithm::FalseColor, reference);
        REQUIRE(one_by_one.ok());
        checkSameCounts(*ranged, *one_by_one, "with a range");
    }
}
