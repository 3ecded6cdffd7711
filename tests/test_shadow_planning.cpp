// The planner's shadow rule seen from the device's counters: a shadow map for the whole scene and
// one per target drawn alone, only where a light casts shadows and the algorithm compares shaded
// colours; none for false-colour or without shadows. Counts always equal the unplanned run's, and
// every back end's.
#include <doctest/doctest.h>

#include <memory>
#include <string>
#include <vector>

#include <synvis/scene_file.hpp>
#include <synvis/session.hpp>
#include "core/query/session_access.hpp"
#include "tests/support/every_combination.hpp"

using namespace synvis;

namespace {

Scene shadowScene(bool shadows) {
    auto loaded = loadSceneFile(std::string(SYNVIS_SOURCE_DIR) + "/docs/scenes/shadows.json");
    REQUIRE_MESSAGE(loaded, (loaded ? "" : loaded.error().message));
    for (Light& light : loaded->lights) light.shadows = shadows && light.type == Light::Type::Directional;
    return std::move(*loaded);
}

struct Run {
    QueryResult result;
    rhi::Counters counters;
};

Run evaluate(Session& session, const Scene& scene, Algorithm algorithm, bool plan) {
    QueryOptions options;
    options.plan = plan;
    options.reduction = *parseReduction("cpu");
    synvis::SessionAccess::device(session).resetCounters();
    auto result = session.evaluate(scene.observers[0], algorithm, options);
    REQUIRE_MESSAGE(result, (result ? "" : result.error().message));
    return {std::move(*result), synvis::SessionAccess::device(session).counters()};
}

void checkSameCounts(const QueryResult& a, const QueryResult& b) {
    REQUIRE(a.targets.size() == b.targets.size());
    for (std::size_t i = 0; i < a.targets.size(); ++i) {
        CAPTURE(a.targets[i].name);
        CHECK(a.targets[i].total == b.targets[i].total);
        CHECK(a.targets[i].visible == b.targets[i].visible);
        CHECK(a.targets[i].hazy == b.targets[i].hazy);
    }
}

}  // namespace

TEST_SUITE("hazy-gl") {
    TEST_CASE("shadow maps only where shadows change what is compared; counts as unplanned, on every back end") {
        SKIP_WITHOUT_GL();
        const Scene with_shadows = shadowScene(true);
        const Scene without_shadows = shadowScene(false);
        std::vector<QueryResult> hazy_per_backend;
        for (const std::string backend : {"fbo-mrt", "rtt-copy", "cpu-readback"}) {
            CAPTURE(backend);
#if !SYNVIS_WITH_OSMESA
            if (backend == "rtt-copy") {
                MESSAGE("rtt-copy not tested: it needs a drawable, and this build has no SYNVIS_WITH_OSMESA");
                continue;
            }
#endif
            const std::unique_ptr<Session> session =
                synvis::testing::requireSession(backend == "rtt-copy" ? "osmesa" : "egl", backend);
            REQUIRE(session->setScene(with_shadows));
            const long long targets = (long long)with_shadows.targetIndices().size();
            for (Algorithm algorithm : allAlgorithms()) {
                CAPTURE(algorithmName(algorithm));
                const Run planned = evaluate(*session, with_shadows, algorithm, true);
                const Run unplanned = evaluate(*session, with_shadows, algorithm, false);
                checkSameCounts(planned.result, unplanned.result);
                CHECK(unplanned.counters.shadow_maps == 1 + targets);  // everything drawn
                if (algorithm == Algorithm::FalseColor) {
                    CHECK(planned.counters.shadow_maps == 0);
                } else {
                    // The whole scene's map, and each target's own (it shadows only itself alone).
                    CHECK(planned.counters.shadow_maps == 1 + targets);
                }
                if (algorithm == Algorithm::Hazy) hazy_per_backend.push_back(planned.result);
            }
            // The shadow scene's intent: one target in the sun, one in the shadow, one half in it.
            const QueryResult& hazy = hazy_per_backend.back();
            REQUIRE(hazy.targets.size() == 3);
            CHECK(hazy.targets[0].hazy == 0);
            CHECK(hazy.targets[0].visible == hazy.targets[0].total);
            CHECK(hazy.targets[1].visible == 0);
            CHECK(hazy.targets[1].hazy == hazy.targets[1].total);
            CHECK(hazy.targets[2].hazy > hazy.targets[2].total / 3);
            CHECK(hazy.targets[2].visible > hazy.targets[2].total / 3);

            REQUIRE(session->setScene(without_shadows));
            for (Algorithm algorithm : allAlgorithms()) {
                CAPTURE(algorithmName(algorithm));
                const Run planned = evaluate(*session, without_shadows, algorithm, true);
                const Run unplanned = evaluate(*session, without_shadows, algorithm, false);
                checkSameCounts(planned.result, unplanned.result);
                CHECK(planned.counters.shadow_maps == 0);
                CHECK(unplanned.counters.shadow_maps == 0);
                for (const TargetResult& t : planned.result.targets) CHECK(t.hazy == 0);
            }
        }
        for (std::size_t i = 1; i < hazy_per_backend.size(); ++i) checkSameCounts(hazy_per_backend[i], hazy_per_backend[0]);
    }
}
