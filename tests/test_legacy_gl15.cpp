// GL 1.5 with no shaders at all: what Mesa pretends to be under the ctest entry "legacy-gl15"
// (MESA_GL_VERSION_OVERRIDE=1.5, the GLSL and FBO extensions removed with MESA_EXTENSION_OVERRIDE).
// There `auto` must fall back to cpu-readback (fixed function, compare and count on the CPU), whose
// counts must equal the independent truths; rtt-copy must refuse, naming GLSL.
// Pixels allowed to differ from a truth: centres within 0.01 px of a projected edge (analytic) or whose
// five Embree rays disagree (default scene); from one algorithm to another: none.
// Skipped in a plain `synvis_tests` run; its ctest entry passes --no-skip.
#include <doctest/doctest.h>

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <synvis/default_scene.hpp>
#include <synvis/session.hpp>
#include "tests/support/every_combination.hpp"
#include "tests/support/gl_test_fixtures.hpp"
#include "core/query/session_access.hpp"
#include "tests/truth/analytic_truth.hpp"
#include "tests/truth/embree_truth.hpp"  // defined only where SYNVIS_WITH_EMBREE builds it

using namespace synvis;
using namespace synvis::truth;
using namespace synvis::testing;

namespace {

void requireGl15Overrides() {
    requireMesaGlVersionOverride("1.5",
                                 "legacy-gl15 runs under MESA_GL_VERSION_OVERRIDE=1.5 with the GLSL and FBO "
                                 "extensions removed (ctest -R legacy-gl15 sets them)");
}

std::unique_ptr<Session> openOsmesa(const std::string& backend, int width, int height) {
    std::unique_ptr<Session> session = requireSession("osmesa", backend, width, height);
    const Caps& caps = synvis::SessionAccess::caps(*session);
    INFO("context: ", session->contextDescription(), "; caps: ", caps.versionLine());
    CHECK(caps.gl_major == 1);
    CHECK(caps.gl_minor == 5);
    CHECK_FALSE(caps.shaders);
    CHECK(caps.fixed_function);
    return session;
}

// Both algorithms on one session; the reduction is left to the back end (there is only the CPU).
std::vector<std::vector<Evaluation>> evaluateOnCpuReadback(const std::vector<const Scene*>& scenes) {
    const auto [width, height] = largestView(scenes);
    std::unique_ptr<Session> session = openOsmesa("auto", width, height);
    REQUIRE_MESSAGE(session->backendName() == "cpu-readback", "auto chose ", session->backendName(), ": ",
                    session->selectionReason());
    std::vector<std::vector<Evaluation>> out(scenes.size());
    for (std::size_t s = 0; s < scenes.size(); ++s) {
        REQUIRE(session->setScene(*scenes[s]).ok());
        for (Algorithm algorithm : allAlgorithms()) {
            const synvis::testing::Combination combination{"osmesa", "auto", algorithm, "auto"};
            INFO(combination.label(), " on ", scenes[s]->source);
            Result<QueryResult> result = session->evaluate(scenes[s]->observers.front(), algorithm);
            REQUIRE_MESSAGE(result.ok(), (result.ok() ? std::string() : result.error().message));
            CHECK(result->backend == "cpu-readback");
            CHECK(result->count_encoding == "cpu");
            CHECK(result->reduction == "cpu");
            out[s].push_back({combination, std::move(*result)});
        }
    }
    return out;
}

}  // namespace

TEST_SUITE("legacy-gl15" * doctest::skip()) {

TEST_CASE("GL 1.5 without shaders: auto falls back to cpu-readback; rtt-copy and fbo-mrt refuse") {
    SKIP_WITHOUT_GL();
    requireGl15Overrides();
    {
        std::unique_ptr<Session> session = openOsmesa("auto", 64, 64);
        CHECK(session->backendName() == "cpu-readback");
        INFO("selection: ", session->selectionReason());
        CHECK(session->selectionReason().find("rtt-copy skipped") != std::string::npos);

        // No GPU reduction exists without shaders: asking for one is refused, not silently replaced.
        const Scene scene = toSynvisScene({{rectangle("panel", {0, 0, 0}, {1, 1}, true)}, frontObserver(64, 64)});
        REQUIRE(session->setScene(scene).ok());
        QueryOptions query;
        query.reduction = *parseReduction("copy-reduce:16");
        Result<QueryResult> refused = session->evaluate(scene.observers.front(), Algorithm::FalseColor, query);
        REQUIRE_FALSE(refused.ok());
        INFO("copy-reduce:16 refused with: ", refused.error().message);
        CHECK(refused.error().kind == ErrorKind::Unavailable);
        CHECK(refused.error().message.find("shaders") != std::string::npos);
    }
    for (const std::string& backend : std::vector<std::string>{"rtt-copy", "fbo-mrt"}) {
        SessionOptions options;
        options.context = "osmesa";
        options.backend = backend;
        Result<std::unique_ptr<Session>> refused = Session::create(options);
        REQUIRE_FALSE(refused.ok());
        INFO(backend, " refused with: ", refused.error().message);
        CHECK(refused.error().kind == ErrorKind::Unavailable);
        CHECK(refused.error().message.find("GLSL") != std::string::npos);
        CHECK(refused.error().message.find("no GLSL") != std::string::npos);  // what the context has
    }
}

TEST_CASE("GL 1.5: cpu-readback counts what the analytic truth counts on planar scenes") {
    SKIP_WITHOUT_GL();
    requireGl15Overrides();
    const Observer small = frontObserver(128, 96);
    const std::vector<PlanarCase> cases = {
        makePlanarCase("in the open", {{tiltedCrate("crate", {0, 0, 0}, true),
                                        box("post", {-3.5, 0, 0}, {0.3, 2, 0.3}, false)},
                                       small}),
        makePlanarCase("half behind a wall", {{tiltedCrate("crate", {0, 0, 0}, true), rightHalfWall()}, small}),
        makePlanarCase("two targets overlapping", {{tiltedCrate("crate", {0.8, 0.3, 2}, true),
                                                    rectangle("sign", {-0.5, -0.2, 0}, {2, 1.5}, true, {0, 20, 0}),
                                                    box("post", {-2.5, 0, 3}, {0.2, 3, 0.2}, false)},
                                                   small}),
        makePlanarCase("odd size 97x61",
                       {{tiltedCrate("crate", {0, 0, 0}, true), rightHalfWall()}, frontObserver(97, 61)}),
    };
    const std::vector<std::vector<Evaluation>> evaluations = evaluateOnCpuReadback(scenePointers(cases));
    for (std::size_t i = 0; i < cases.size(); ++i) {
        INFO("scene: ", cases[i].name);
        synvis::testing::checkAgainstTruth(evaluations[i], cases[i].truth);
        synvis::testing::checkIdenticalAcrossCombinations(evaluations[i]);
    }
}

TEST_CASE("GL 1.5: cpu-readback counts what Embree counts on the default scene at eye_x 0, 5, 20") {
    SKIP_WITHOUT_GL();
    requireGl15Overrides();
#if SYNVIS_WITH_EMBREE
    const std::vector<float> eye_positions = {0.0f, 5.0f, 20.0f};
    const std::vector<Scene> scenes = defaultScenesAt(eye_positions);
    const std::vector<std::vector<Evaluation>> evaluations = evaluateOnCpuReadback(scenePointers(scenes));
    for (std::size_t i = 0; i < scenes.size(); ++i) {
        INFO("default scene at eye_x ", eye_positions[i]);
        Result<TruthCounts> rays = embreeTruth(scenes[i], scenes[i].observers.front());
        REQUIRE_MESSAGE(rays.ok(), (rays.ok() ? std::string() : rays.error().message));
        synvis::testing::checkAgainstTruth(evaluations[i], *rays);
        synvis::testing::checkIdenticalAcrossCombinations(evaluations[i]);
    }
#else
    MESSAGE("not run: the default scene's truth is ray-cast, and this build has no SYNVIS_WITH_EMBREE");
#endif
}

}  // TEST_SUITE("legacy-gl15")
