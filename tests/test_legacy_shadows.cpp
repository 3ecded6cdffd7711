// Shadows on the old-hardware paths: rtt-copy under simulated GL 2.1 (GLSL 1.10, shadow2DProj,
// depth copied from the drawable) and cpu-readback under simulated GL 1.5 (fixed function,
// ARB_shadow through texgen) count what fbo-mrt on the unmodified GL 4.5 context counts, run by the
// CLI in a child process with the overrides removed. docs/scenes/shadows.json: one target in the
// sun, one in a canopy's shadow, one half in it. Skipped in a plain run, like their suites.
#include <doctest/doctest.h>

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <synvis/scene_file.hpp>
#include <synvis/session.hpp>
#include "tests/support/gl_test_fixtures.hpp"

using namespace synvis;
using namespace synvis::testing;

namespace {

const std::string kShadowScene = std::string(SYNVIS_SOURCE_DIR) + "/docs/scenes/shadows.json";

// fbo-mrt on the real context: the overrides removed from the child's environment.
std::vector<TargetResult> modernCounts(const std::string& algorithm) {
    const CliRun run = runCli("run " + shellQuoted(kShadowScene) + " --backend fbo-mrt --context egl --algorithm " +
                                  algorithm + " --json",
                              "env -u MESA_GL_VERSION_OVERRIDE -u MESA_GLSL_VERSION_OVERRIDE -u MESA_EXTENSION_OVERRIDE "
                              "-u SYNVIS_DISABLE ");
    REQUIRE_MESSAGE(run.exit_code == 0, run.err);
    const nlohmann::json results = nlohmann::json::parse(run.out);
    std::vector<TargetResult> targets;
    for (const auto& t : results.at(0).at("targets")) targets.push_back(targetFromJson(t));
    return targets;
}

void checkShadowsOnLegacy(const std::string& expected_backend) {
    auto scene = loadSceneFile(kShadowScene);
    REQUIRE_MESSAGE(scene, (scene ? "" : scene.error().message));
    SessionOptions options;
    options.context = "osmesa";
    auto session = Session::create(options);
    REQUIRE_MESSAGE(session, (session ? "" : session.error().message));
    REQUIRE((*session)->backendName() == expected_backend);
    REQUIRE((*session)->setScene(*scene));
    for (const char* algorithm : {"hazy", "color"}) {
        CAPTURE(algorithm);
        auto result = (*session)->evaluate(scene->observers[0], *parseAlgorithm(algorithm));
        REQUIRE_MESSAGE(result, (result ? "" : result.error().message));
        CHECK(result->warnings.empty());
        const std::vector<TargetResult> modern = modernCounts(algorithm);
        REQUIRE(modern.size() == result->targets.size());
        for (std::size_t i = 0; i < modern.size(); ++i) {
            CAPTURE(modern[i].name);
            CHECK(result->targets[i].total == modern[i].total);
            CHECK(result->targets[i].visible == modern[i].visible);
            CHECK(result->targets[i].hazy == modern[i].hazy);
        }
        if (std::string(algorithm) == "hazy") {
            CHECK(result->targets[1].hazy == result->targets[1].total);  // in the canopy's shadow
            CHECK(result->targets[2].hazy > result->targets[2].total / 3);
        }
    }
}

}  // namespace

TEST_SUITE("legacy-gl21" * doctest::skip()) {
    TEST_CASE("GL 2.1: rtt-copy's shadows count what fbo-mrt's count on GL 4.5") {
        SKIP_WITHOUT_GL();
        requireMesaGlVersionOverride("2.1", "legacy-gl21 runs under MESA_GL_VERSION_OVERRIDE=2.1 (ctest -R legacy-gl21)");
        checkShadowsOnLegacy("rtt-copy");
    }
}

TEST_SUITE("legacy-gl15" * doctest::skip()) {
    TEST_CASE("GL 1.5: cpu-readback's fixed-function shadows count what fbo-mrt's count on GL 4.5") {
        SKIP_WITHOUT_GL();
        requireMesaGlVersionOverride("1.5", "legacy-gl15 runs under MESA_GL_VERSION_OVERRIDE=1.5 (ctest -R legacy-gl15)");
        checkShadowsOnLegacy("cpu-readback");
    }
}
