// The capability mask (SessionOptions::disable, SYNVIS_DISABLE) on the unmodified GL 4.5 context: it
// must steer selection exactly as a driver lacking those capabilities would, and every path it opens
// must count what the unmasked path and the independent truth count. Also: the three count encodings
// of fbo-mrt (uint32, float32, RGBA8 digits) give identical counts, and rtt-copy runs on each context
// that has a drawable.
// Pixels allowed to differ from a truth: centres within 0.01 px of a projected edge (analytic) or whose
// five Embree rays disagree (default scene). From one path to another: none (same triangles, same
// matrices, same rasteriser).
// The case that reads SYNVIS_DISABLE from the environment is skipped in a plain run; the ctest entry
// "capability-mask-env" sets the variable and passes --no-skip.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/rhi/context.hpp"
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

const std::string kLegacyMask = "framebuffer_object,texture_float";

// ---- scenes with a truth ------------------------------------------------------------------------

struct TruthScene {
    Scene scene;
    TruthCounts truth;
};

TruthScene planar(const std::string& name, const PlanarScene& p) {
    PlanarCase c = makePlanarCase(name, p);
    return {std::move(c.scene), std::move(c.truth)};
}

// Planar scenes (odd and non-square sizes among them), then the default scene where Embree is built in.
std::vector<TruthScene> truthScenes() {
    std::vector<TruthScene> scenes;
    scenes.push_back(planar("half behind a wall", {{tiltedCrate("crate", {0, 0, 0}, true), rightHalfWall()},
                                                    frontObserver(128, 96)}));
    scenes.push_back(planar("two targets overlapping",
                            {{tiltedCrate("crate", {0.8, 0.3, 2}, true),
                              rectangle("sign", {-0.5, -0.2, 0}, {2, 1.5}, true, {0, 20, 0}),
                              box("post", {-2.5, 0, 3}, {0.2, 3, 0.2}, false)},
                             frontObserver(128, 96)}));
    scenes.push_back(planar("filling the whole view", {{rectangle("hangar", {0, 0, 0}, {100, 100}, true)},
                                                       frontObserver(97, 61)}));
    scenes.push_back(planar("odd size 97x61", {{tiltedCrate("crate", {0, 0, 0}, true), rightHalfWall()},
                                               frontObserver(97, 61)}));
#if SYNVIS_WITH_EMBREE
    TruthScene half_hidden{defaultSceneAt(5.0f), {}};
    Result<TruthCounts> rays = embreeTruth(half_hidden.scene, half_hidden.scene.observers.front());
    REQUIRE_MESSAGE(rays.ok(), (rays.ok() ? std::string() : rays.error().message));
    half_hidden.truth = *rays;
    scenes.push_back(std::move(half_hidden));
#else
    MESSAGE("default scene not included: its truth is ray-cast, and this build has no SYNVIS_WITH_EMBREE");
#endif
    return scenes;
}

// ---- sessions -----------------------------------------------------------------------------------

struct Path {
    std::string context, backend, disable;
    std::vector<std::string> reductions;
    std::string expect_backend, expect_encoding;

    std::string label() const { return context + "/" + backend + (disable.empty() ? "" : " without " + disable); }
};

// Every scene through `path` in every algorithm and each of its reductions, appended per scene;
// checks the back end and count encoding each result reports.
void evaluatePath(const Path& path, const std::vector<TruthScene>& scenes,
                  std::vector<std::vector<Evaluation>>& out) {
    INFO("path ", path.label());
    SessionOptions options;
    options.context = path.context;
    options.backend = path.backend;
    options.disable = path.disable;
    options.width = 512;
    options.height = 512;
    Result<std::unique_ptr<Session>> session = Session::create(options);
    REQUIRE_MESSAGE(session.ok(), "Session::create failed: ", (session.ok() ? std::string() : session.error().message));
    INFO("selection: ", (*session)->selectionReason());
    CHECK((*session)->backendName() == path.expect_backend);
    for (std::size_t s = 0; s < scenes.size(); ++s) {
        REQUIRE((*session)->setScene(scenes[s].scene).ok());
        for (Algorithm algorithm : allAlgorithms()) {
            for (const std::string& reduction : path.reductions) {
                const synvis::testing::Combination combination{path.context, path.label(), algorithm, reduction};
                INFO(combination.label(), " on ", scenes[s].scene.source);
                QueryOptions query;
                query.reduction = *parseReduction(reduction);
                Result<QueryResult> result =
                    (*session)->evaluate(scenes[s].scene.observers.front(), algorithm, query);
                REQUIRE_MESSAGE(result.ok(), (result.ok() ? std::string() : result.error().message));
                CHECK(result->backend == path.expect_backend);
                CHECK(result->count_encoding == path.expect_encoding);
                out[s].push_back({combination, std::move(*result)});
            }
        }
    }
}

void checkAll(const std::vector<TruthScene>& scenes, const std::vector<std::vector<Evaluation>>& evaluations) {
    for (std::size_t s = 0; s < scenes.size(); ++s) {
        INFO("scene ", scenes[s].scene.source);
        synvis::testing::checkAgainstTruth(evaluations[s], scenes[s].truth);
        synvis::testing::checkIdenticalAcrossCombinations(evaluations[s]);
    }
}

// `synvis run --eye-x 5 --context osmesa --backend fbo-mrt --json --no-batch` with SYNVIS_DISABLE removed from
// its environment: the unmasked reference for the environment form of the mask.
std::vector<TargetResult> unmaskedCliCounts(Algorithm algorithm) {
    const std::string args = std::string("run --eye-x 5 --context osmesa --backend fbo-mrt --algorithm ") +
                             algorithmName(algorithm) + " --json --no-batch";
    const CliRun run = runCli(args, "env -u SYNVIS_DISABLE ");
    INFO("synvis ", args, " printed: ", run.out, "; stderr: ", run.err);
    REQUIRE(run.exit_code == 0);
    const nlohmann::json results = nlohmann::json::parse(run.out, nullptr, false);
    REQUIRE((results.is_array() && results.size() == 1));
    CHECK(results[0]["backend"] == "fbo-mrt");
    CHECK(results[0]["count_encoding"] == "uint32");
    std::vector<TargetResult> targets;
    for (const nlohmann::json& t : results[0]["targets"]) targets.push_back(targetFromJson(t));
    return targets;
}

}  // namespace

TEST_SUITE("capability-mask") {

TEST_CASE("disable framebuffer_object,texture_float: auto picks rtt-copy with RGBA8 digits, same counts") {
    SKIP_WITHOUT_GL();
    const std::vector<TruthScene> scenes = truthScenes();
    std::vector<std::vector<Evaluation>> evaluations(scenes.size());
    evaluatePath({"osmesa", "auto", "", {"pingpong:1", "cpu"}, "fbo-mrt", "uint32"}, scenes, evaluations);
    evaluatePath({"osmesa", "auto", kLegacyMask, {"copy-reduce:1", "copy-reduce:16", "cpu"}, "rtt-copy",
                  "rgba8-digits"},
                 scenes, evaluations);
    checkAll(scenes, evaluations);

    // What the mask removed is on record in the caps, and auto says why it passed fbo-mrt by.
    SessionOptions options;
    options.context = "osmesa";
    options.disable = kLegacyMask;
    Result<std::unique_ptr<Session>> session = Session::create(options);
    REQUIRE_MESSAGE(session.ok(), (session.ok() ? std::string() : session.error().message));
    const Caps& caps = synvis::SessionAccess::caps(**session);
    CHECK(caps.gl_major >= 4);  // the unmodified context: only the mask makes it look old
    CHECK_FALSE(caps.framebuffer_object);
    CHECK_FALSE(caps.texture_float);
    CHECK(std::count(caps.disabled.begin(), caps.disabled.end(), "framebuffer_object") == 1);
    CHECK(std::count(caps.disabled.begin(), caps.disabled.end(), "texture_float") == 1);
    INFO("selection: ", (*session)->selectionReason());
    CHECK((*session)->selectionReason().find("fbo-mrt skipped") != std::string::npos);
}

TEST_CASE("fbo-mrt: uint32, float32 (no texture_integer) and RGBA8 digits (neither) give identical counts") {
    SKIP_WITHOUT_GL();
    const std::vector<TruthScene> scenes = truthScenes();
    std::vector<std::vector<Evaluation>> evaluations(scenes.size());
    const std::vector<std::string> reductions = {"pingpong:1", "pingpong:8", "cpu"};
    evaluatePath({"egl", "fbo-mrt", "", reductions, "fbo-mrt", "uint32"}, scenes, evaluations);
    evaluatePath({"egl", "fbo-mrt", "texture_integer", reductions, "fbo-mrt", "float32"}, scenes, evaluations);
    evaluatePath({"egl", "fbo-mrt", "texture_integer,texture_float", reductions, "fbo-mrt", "rgba8-digits"},
                 scenes, evaluations);
    checkAll(scenes, evaluations);
}

TEST_CASE("an unknown capability name is BadInput naming it") {
    SKIP_WITHOUT_GL();
    SessionOptions options;
    options.context = "osmesa";
    options.disable = "texture_float,warp_drive";
    Result<std::unique_ptr<Session>> session = Session::create(options);
    REQUIRE_FALSE(session.ok());
    INFO("refused with: ", session.error().message);
    CHECK(session.error().kind == ErrorKind::BadInput);
    CHECK(session.error().message.find("'warp_drive'") != std::string::npos);
    CHECK(session.error().message.find("framebuffer_object") != std::string::npos);  // the names it knows
}

TEST_CASE("rtt-copy asked for by name runs on each context with a drawable") {
    SKIP_WITHOUT_GL();
    const std::vector<TruthScene> scenes = truthScenes();
    const std::vector<std::string> contexts = drawableContextsUnderTest();  // glx last

    // Each context is checked as soon as it is done, together with the first context's results.
    std::vector<std::vector<Evaluation>> first(scenes.size());
    for (const std::string& context : contexts) {
        // Probed and closed again (one context at a time: the session makes its own).
        if (!contextCanBeMade(context)) continue;
        MESSAGE("rtt-copy on ", context);
        std::vector<std::vector<Evaluation>> evaluations = first;
        evaluatePath({context, "rtt-copy", "", {"copy-reduce:1", "cpu"}, "rtt-copy", "rgba8-digits"}, scenes,
                     evaluations);
        checkAll(scenes, evaluations);
        if (first.front().empty()) first = std::move(evaluations);
    }
}

// Run by the ctest entry "capability-mask-env" only, with SYNVIS_DISABLE=framebuffer_object,texture_float.
TEST_CASE("SYNVIS_DISABLE in the environment masks as SessionOptions::disable does" * doctest::skip()) {
    SKIP_WITHOUT_GL();
    const char* env = std::getenv("SYNVIS_DISABLE");
    REQUIRE_MESSAGE((env != nullptr && std::string(env) == kLegacyMask),
                    "needs SYNVIS_DISABLE=", kLegacyMask, " (ctest -R capability-mask-env sets it)");
    const std::vector<TruthScene> scenes = truthScenes();
    std::vector<std::vector<Evaluation>> evaluations(scenes.size());
    // No mask in the options: the environment alone removes FBOs and float textures.
    evaluatePath({"osmesa", "auto", "", {"copy-reduce:1", "cpu"}, "rtt-copy", "rgba8-digits"}, scenes,
                 evaluations);
    checkAll(scenes, evaluations);

    SessionOptions options;
    options.context = "osmesa";
    Result<std::unique_ptr<Session>> session = Session::create(options);
    REQUIRE_MESSAGE(session.ok(), (session.ok() ? std::string() : session.error().message));
    const Caps& caps = synvis::SessionAccess::caps(**session);
    CHECK(std::count(caps.disabled.begin(), caps.disabled.end(), "framebuffer_object") == 1);
    CHECK(std::count(caps.disabled.begin(), caps.disabled.end(), "texture_float") == 1);
    session.value().reset();

    // The unmasked fbo-mrt reference cannot be made in this process (the environment applies to every
    // session): a CLI child without SYNVIS_DISABLE gives it, on the default scene.
#if SYNVIS_WITH_EMBREE
    for (Algorithm algorithm : allAlgorithms()) {
        INFO(std::string(algorithmName(algorithm)), " on the default scene at eye_x 5");
        const Evaluation* mine = nullptr;
        for (const Evaluation& e : evaluations.back())
            if (e.combination.algorithm == algorithm && e.combination.reduction == "copy-reduce:1") mine = &e;
        REQUIRE(mine != nullptr);
        const std::vector<TargetResult> reference = unmaskedCliCounts(algorithm);
        REQUIRE(reference.size() == mine->result.targets.size());
        for (std::size_t k = 0; k < reference.size(); ++k) {
            const TargetResult& a = mine->result.targets[k];
            INFO("target ", a.name, ": rtt-copy ", a.total, "/", a.visible, "/", a.hazy, ", unmasked fbo-mrt ",
                 reference[k].total, "/", reference[k].visible, "/", reference[k].hazy, " (total/visible/hazy)");
            CHECK(a.name == reference[k].name);
            CHECK(a.total == reference[k].total);
            CHECK(a.visible == reference[k].visible);
            CHECK(a.hazy == reference[k].hazy);
        }
    }
#endif
}

}  // TEST_SUITE("capability-mask")
