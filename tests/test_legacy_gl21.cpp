// GL 2.1 with GLSL 1.10 and neither framebuffer objects nor float textures: what Mesa pretends to be
// under the ctest entry "legacy-gl21" (MESA_GL_VERSION_OVERRIDE=2.1, MESA_GLSL_VERSION_OVERRIDE=110,
// MESA_EXTENSION_OVERRIDE="-GL_ARB_framebuffer_object -GL_ARB_texture_float"). There `auto` must pick
// rtt-copy on every context with a drawable, and every algorithm and reduction must count what the
// independent truths count and what fbo-mrt counts on an unmodified context (the CLI in a child
// process without the overrides, on the very same scene file).
// Pixels allowed to differ from a truth: centres within 0.01 px of a projected edge (analytic) or whose
// five Embree rays disagree (default scene). From one back end or reduction to another: none.
// The suite is skipped in a plain `synvis_tests` run; its ctest entry runs it with --no-skip.
#include <doctest/doctest.h>


#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/rhi/context.hpp"
#include <synvis/default_scene.hpp>
#include <synvis/scene_file.hpp>
#include <synvis/session.hpp>
#include "tests/support/every_combination.hpp"
#include "tests/support/gl_test_fixtures.hpp"
#include "tests/truth/analytic_truth.hpp"
#include "tests/truth/pinhole_camera.hpp"
#include "core/query/session_access.hpp"
#include "tests/truth/embree_truth.hpp"  // defined only where SYNVIS_WITH_EMBREE builds it

using namespace synvis;
using namespace synvis::truth;
using namespace synvis::testing;

namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

// ---- the environment this suite needs ----------------------------------------------------------

// On an unmodified context the suite would test nothing it means to: say how to run it instead.
void requireGl21Overrides() {
    requireMesaGlVersionOverride("2.1",
                                 "legacy-gl21 runs under MESA_GL_VERSION_OVERRIDE=2.1 MESA_GLSL_VERSION_OVERRIDE=110 "
                                 "MESA_EXTENSION_OVERRIDE=\"-GL_ARB_framebuffer_object -GL_ARB_texture_float\" "
                                 "(ctest -R '^legacy-gl21$' sets them)");
}

void checkPretendsGl21(const Session& session) {
    const Caps& caps = synvis::SessionAccess::caps(session);
    INFO("context: ", session.contextDescription(), "; caps: ", caps.versionLine());
    CHECK(caps.gl_major == 2);
    CHECK(caps.gl_minor == 1);
    CHECK(caps.shaders);
    CHECK_FALSE(caps.glsl_330);
    CHECK_FALSE(caps.framebuffer_object);
    CHECK_FALSE(caps.texture_float);
}

// ---- running scenes in process ------------------------------------------------------------------

const char* const kReductions[] = {"copy-reduce:1", "copy-reduce:16", "copy-reduce:64", "cpu", "occlusion"};

// Every scene in every algorithm and reduction on one auto-chosen session, results appended per scene;
// checks the path each result reports.
void evaluateOnAutoSession(const std::string& context, const std::vector<const Scene*>& scenes,
                           std::vector<std::vector<Evaluation>>& out) {
    const auto [width, height] = largestView(scenes);
    if (!contextCanBeMade(context, width, height)) return;
    std::unique_ptr<Session> session = requireSession(context, "auto", width, height);
    checkPretendsGl21(*session);
    REQUIRE_MESSAGE(session->backendName() == "rtt-copy", context, ": auto chose ", session->backendName(),
                    " because ", session->selectionReason());
    MESSAGE("rtt-copy on ", session->contextDescription());
    for (std::size_t s = 0; s < scenes.size(); ++s) {
        const Status uploaded = session->setScene(*scenes[s]);
        if (!uploaded) {
            FAIL_CHECK(context, ": setScene(", scenes[s]->source, ") failed: ", uploaded.error().message);
            continue;
        }
        for (Algorithm algorithm : allAlgorithms()) {
            for (const char* reduction : kReductions) {
                const synvis::testing::Combination combination{context, "auto", algorithm, reduction};
                INFO(combination.label(), " on ", scenes[s]->source);
                QueryOptions query;
                query.reduction = *parseReduction(reduction);
                Result<QueryResult> result = session->evaluate(scenes[s]->observers.front(), algorithm, query);
                if (!result) {
                    FAIL_CHECK("evaluate failed: ", result.error().message);
                    continue;
                }
                // The path taken, as the result reports it: the drawable's RGBA8 held the counts (or
                // GL_SAMPLES_PASSED did, with no count in any pixel).
                CHECK(result->backend == "rtt-copy");
                CHECK(result->count_encoding == (std::string(reduction) == "occlusion" ? "samples-passed" : "rgba8-digits"));
                CHECK(result->reduction == reduction);
                CHECK(result->context == context);
                out[s].push_back({combination, std::move(*result)});
            }
        }
    }
}

// ---- the same scene through the CLI on an unmodified context ------------------------------------

// The CLI with this process's Mesa overrides and capability mask removed: a GL 4.5 context.
CliRun runCliOnUnmodifiedGl(const std::string& args) {
    return runCli(args, "env -u MESA_GL_VERSION_OVERRIDE -u MESA_GLSL_VERSION_OVERRIDE -u MESA_EXTENSION_OVERRIDE "
                        "-u SYNVIS_DISABLE ");
}

// `synvis run ARGS --backend fbo-mrt --algorithm all --json` as one Evaluation per algorithm, after
// checking that the child really ran fbo-mrt with integer counts.
std::vector<Evaluation> fboMrtReference(const std::string& args) {
    const CliRun run =
        runCliOnUnmodifiedGl("run " + args + " --context osmesa --backend fbo-mrt --algorithm all --json --no-batch");
    INFO("synvis run ", args, ": exit ", run.exit_code, "; stderr: ", run.err);
    REQUIRE(run.exit_code == 0);
    const json results = json::parse(run.out, nullptr, false);
    REQUIRE(results.is_array());
    CHECK(results.size() == allAlgorithms().size());
    std::vector<Evaluation> out;
    for (const json& r : results) {
        CHECK(r["backend"] == "fbo-mrt");
        CHECK(r["count_encoding"] == "uint32");
        Evaluation e;
        e.combination = {"cli child on GL 4.5 osmesa", "fbo-mrt",
                         *parseAlgorithm(r["algorithm"].get<std::string>()), r["reduction"].get<std::string>()};
        e.result.backend = r["backend"].get<std::string>();
        e.result.width = r["width"].get<int>();
        e.result.height = r["height"].get<int>();
        for (const json& t : r["targets"]) e.result.targets.push_back(targetFromJson(t));
        out.push_back(std::move(e));
    }
    return out;
}

// ---- planar scenes, written as scene files so that both processes draw the very same matrices ----

json vec3(glm::dvec3 v) { return json::array({v.x, v.y, v.z}); }

// The scene file of `planar`: toSynvisScene's materials and lights, the shapes as box and quad meshes
// with the scene file's transform (translate * Rz * Ry * Rx, as the truth's shapes are placed).
std::string sceneFileText(const PlanarScene& planar) {
    const Scene drawn = toSynvisScene(planar);
    json file;
    file["synvis_scene"] = 1;
    json meshes = json::object(), materials = json::object(), objects = json::array(), lights = json::array();
    for (const Material& m : drawn.materials) materials[m.name] = {{"color", vec3(m.color)}};
    for (std::size_t i = 0; i < planar.shapes.size(); ++i) {
        const PlanarShape& shape = planar.shapes[i];
        const glm::dvec3 full = shape.half_extents * 2.0;
        meshes[shape.name] = shape.kind == PlanarShape::Kind::Box
                                 ? json{{"box", vec3(full)}}
                                 : json{{"quad", json::array({full.x, full.y})}};
        objects.push_back({{"name", shape.name},
                           {"mesh", shape.name},
                           {"material", drawn.materials[std::size_t(drawn.objects[i].material)].name},
                           {"target", shape.target},
                           {"transform",
                            {{"translate", vec3(shape.centre)},
                             {"rotate_deg", vec3(shape.rotation_deg)},
                             {"scale", 1}}}});
    }
    for (const Light& l : drawn.lights) {
        if (l.type == Light::Type::Ambient)
            lights.push_back({{"type", "ambient"}, {"color", vec3(l.color)}});
        else
            lights.push_back({{"type", "directional"}, {"direction", vec3(l.direction)}, {"color", vec3(l.color)},
                              {"shadows", false}});
    }
    const Observer& o = planar.observer;
    file["meshes"] = meshes;
    file["materials"] = materials;
    file["objects"] = objects;
    file["lights"] = lights;
    file["background"] = vec3(drawn.background);
    file["observers"] = json::array({{{"name", o.name}, {"eye", vec3(o.eye)}, {"look_at", vec3(o.look_at)},
                                      {"up", vec3(o.up)}, {"fov_y_deg", o.fov_y_deg}, {"width", o.width},
                                      {"height", o.height}, {"near", o.near_plane}, {"far", o.far_plane}}});
    return file.dump(2);
}

struct PlanarFileCase {
    std::string name;
    PlanarScene planar;
    fs::path file;
    Scene scene;  // loaded back from `file`, as the CLI loads it
    TruthCounts truth;
};

PlanarFileCase makeCase(const std::string& name, PlanarScene planar) {
    PlanarFileCase c{name, std::move(planar), {}, {}, {}};
    std::string file_name = name;
    for (char& ch : file_name)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '-';
    c.file = scratchDir() / (file_name + ".json");
    std::ofstream(c.file) << sceneFileText(c.planar);
    Result<Scene> loaded = loadSceneFile(c.file.string());
    REQUIRE_MESSAGE(loaded.ok(), (loaded.ok() ? std::string() : loaded.error().message));
    c.scene = std::move(*loaded);
    c.truth = analyticTruth(c.planar);
    return c;
}

std::vector<PlanarFileCase> planarCases() {
    const Observer small = frontObserver(128, 96);
    std::vector<PlanarFileCase> cases;
    cases.push_back(makeCase("in the open", {{tiltedCrate("crate", {0, 0, 0}, true),
                                              box("post", {-3.5, 0, 0}, {0.3, 2, 0.3}, false)},
                                             small}));
    cases.push_back(
        makeCase("half behind a wall", {{tiltedCrate("crate", {0, 0, 0}, true), rightHalfWall()}, small}));
    cases.push_back(
        makeCase("filling the whole view", {{rectangle("hangar", {0, 0, 0}, {100, 100}, true)}, small}));
    cases.push_back(makeCase("two targets overlapping",
                             {{tiltedCrate("crate", {0.8, 0.3, 2}, true),
                               rectangle("sign", {-0.5, -0.2, 0}, {2, 1.5}, true, {0, 20, 0}),
                               box("post", {-2.5, 0, 3}, {0.2, 3, 0.2}, false)},
                              small}));
    {
        // One target pixel: the copy-reduce steps must carry a single 1 to the end.
        const PinholeCamera camera(small);
        const double depth = 2000.0;
        const double half = 0.15 * depth * 2.0 * std::tan(glm::radians(30.0)) / small.height;
        cases.push_back(makeCase("one pixel far away",
                                 {{box("speck", camera.rayThrough(70.5, 40.5).at(depth), glm::dvec3(half), true)},
                                  small}));
    }
    // Odd and non-square: the quarter-area steps meet odd widths and heights, and a stop size (64)
    // larger than one side.
    cases.push_back(makeCase("odd size 97x61", {{tiltedCrate("crate", {0, 0, 0}, true), rightHalfWall()},
                                                frontObserver(97, 61)}));
    cases.push_back(makeCase("tall odd size 75x131", {{tiltedCrate("crate", {0, 0, 0}, true), rightHalfWall()},
                                                      frontObserver(75, 131)}));
    cases.push_back(makeCase("wide 640x360", {{tiltedCrate("crate", {0, 0, 0}, true), rightHalfWall(),
                                               rectangle("sign", {-2.5, 1.5, -1}, {1, 0.6}, true, {10, -30, 0})},
                                              frontObserver(640, 360)}));
    return cases;
}

// ---- the checks, context by context -------------------------------------------------------------

struct Expected {
    std::string scene_name;
    std::vector<Evaluation> fbo_mrt;  // the CLI child's, on GL 4.5
    std::optional<TruthCounts> truth;
};

// Each context's rtt-copy results checked as soon as that context is done, against the truth and
// against fbo-mrt on GL 4.5 (the comparison's first entry, so every difference is named against it).
void checkContexts(const std::vector<std::string>& contexts, const std::vector<const Scene*>& scenes,
                   const std::vector<Expected>& expected) {
    for (const std::string& context : contexts) {
        std::vector<std::vector<Evaluation>> evaluations(scenes.size());
        evaluateOnAutoSession(context, scenes, evaluations);
        for (std::size_t s = 0; s < scenes.size(); ++s) {
            if (evaluations[s].empty()) continue;  // the failure to run is reported already
            INFO("scene: ", expected[s].scene_name);
            std::vector<Evaluation> all = expected[s].fbo_mrt;
            all.insert(all.end(), evaluations[s].begin(), evaluations[s].end());
            if (expected[s].truth) synvis::testing::checkAgainstTruth(all, *expected[s].truth);
            synvis::testing::checkIdenticalAcrossCombinations(all);
        }
    }
}

// Scenes with what they must count, made once per process: the CLI references cost a child process each.
struct ScenesToCheck {
    std::vector<PlanarFileCase> planar;  // the planar ones keep their scene here...
    std::vector<Scene> meshes;       // ...the others here
    std::vector<Expected> expected;  // one per scene, in the order above

    std::vector<const Scene*> scenes() const {
        std::vector<const Scene*> out;
        for (const PlanarFileCase& c : planar) out.push_back(&c.scene);
        for (const Scene& scene : meshes) out.push_back(&scene);
        return out;
    }
};

const ScenesToCheck& planarScenes() {
    static const ScenesToCheck set = [] {
        ScenesToCheck made;
        made.planar = planarCases();
        for (const PlanarFileCase& c : made.planar) {
            const std::string name = c.name + " (" + std::to_string(c.planar.observer.width) + "x" +
                                     std::to_string(c.planar.observer.height) + ")";
            INFO("scene: ", name);
            // The scenes' intent, on the truth itself, so that a scene drifting from it cannot pass vacuously.
            const std::uint64_t pixels = std::uint64_t(c.planar.observer.width) * c.planar.observer.height;
            if (c.name == "filling the whole view") CHECK(c.truth.targets.front().total == pixels);
            if (c.name == "one pixel far away") CHECK(c.truth.targets.front().total == 1);
            made.expected.push_back({name, fboMrtReference(shellQuoted(c.file.string())), c.truth});
            std::string counts;
            for (const TargetResult& t : made.expected.back().fbo_mrt.front().result.targets) {
                const TargetTruth* truth = c.truth.find(t.name);
                REQUIRE(truth != nullptr);
                counts += "; " + t.name + ": truth total " + std::to_string(truth->total) + " (+-" +
                          std::to_string(truth->total_ambiguous) + ") visible " + std::to_string(truth->visible) +
                          " (+-" + std::to_string(truth->visible_ambiguous) + "), fbo-mrt on GL 4.5 " +
                          std::to_string(t.total) + "/" + std::to_string(t.visible);
            }
            MESSAGE(name, counts);
        }
        return made;
    }();
    return set;
}

const ScenesToCheck& defaultScenes() {
    static const ScenesToCheck set = [] {
        ScenesToCheck made;
        for (int eye_x : {0, 5, 20}) {
            const std::string name = "default scene, eye_x " + std::to_string(eye_x);
            INFO(name);
            made.meshes.push_back(defaultSceneAt(float(eye_x)));
            made.expected.push_back({name, fboMrtReference("--eye-x " + std::to_string(eye_x)), std::nullopt});
            const TargetResult& fbo_mrt = made.expected.back().fbo_mrt.front().result.targets.front();
#if SYNVIS_WITH_EMBREE
            Result<TruthCounts> rays = embreeTruth(made.meshes.back(), made.meshes.back().observers.front());
            REQUIRE_MESSAGE(rays.ok(), (rays.ok() ? std::string() : rays.error().message));
            const TargetTruth* figure = rays->find("figure");
            REQUIRE(figure != nullptr);
            MESSAGE(name, ": Embree figure total ", figure->total, " (+-", figure->total_ambiguous, ") visible ",
                    figure->visible, " (+-", figure->visible_ambiguous, "); fbo-mrt on GL 4.5 total ",
                    fbo_mrt.total, " visible ", fbo_mrt.visible);
            made.expected.back().truth = *rays;
#else
            MESSAGE(name, ": not checked against ray-cast truth (built without SYNVIS_WITH_EMBREE); fbo-mrt on "
                    "GL 4.5 total ", fbo_mrt.total, " visible ", fbo_mrt.visible);
#endif
        }
        return made;
    }();
    return set;
}

void checkScenes(const std::vector<std::string>& contexts, const ScenesToCheck& set) {
    checkContexts(contexts, set.scenes(), set.expected);
}

std::vector<std::string> allBut(const std::string& left_out, std::vector<std::string> names) {
    names.erase(std::remove(names.begin(), names.end(), left_out), names.end());
    return names;
}

}  // namespace

TEST_SUITE("legacy-gl21" * doctest::skip()) {

TEST_CASE("GL 2.1: auto picks rtt-copy where there is a drawable; fbo-mrt says what it lacks") {
    SKIP_WITHOUT_GL();
    requireGl21Overrides();
    for (const std::string& context : drawableContextsUnderTest()) {
        INFO("context ", context);
        if (!contextCanBeMade(context, 64, 64)) continue;
        {
            std::unique_ptr<Session> session = requireSession(context, "auto", 64, 64);
            checkPretendsGl21(*session);
            CHECK(session->backendName() == "rtt-copy");
            INFO("selection: ", session->selectionReason());
            CHECK(session->selectionReason().find("fbo-mrt skipped") != std::string::npos);
        }
        {
            SessionOptions options;
            options.context = context;
            options.backend = "fbo-mrt";
            Result<std::unique_ptr<Session>> refused = Session::create(options);
            REQUIRE_FALSE(refused.ok());
            const Error& e = refused.error();
            INFO("fbo-mrt refused with: ", e.message);
            CHECK(e.kind == ErrorKind::Unavailable);
            CHECK(e.message.find("GLSL 3.30") != std::string::npos);
            CHECK(e.message.find("framebuffer objects") != std::string::npos);
            CHECK(e.message.find("GL 2.1") != std::string::npos);
        }
    }
}

TEST_CASE("GL 2.1: rtt-copy refuses FBO ping-pong reductions, and a context without a drawable") {
    SKIP_WITHOUT_GL();
    requireGl21Overrides();
    std::unique_ptr<Session> session = requireSession("osmesa", "rtt-copy", 64, 64);
    const Scene scene = toSynvisScene({{rectangle("panel", {0, 0, 0}, {1, 1}, true)}, frontObserver(64, 64)});
    REQUIRE(session->setScene(scene).ok());
    QueryOptions query;
    query.reduction = *parseReduction("pingpong:8");
    Result<QueryResult> refused = session->evaluate(scene.observers.front(), Algorithm::FalseColor, query);
    REQUIRE_FALSE(refused.ok());
    INFO("pingpong:8 refused with: ", refused.error().message);
    CHECK(refused.error().kind == ErrorKind::Unavailable);
    CHECK(refused.error().message.find("copy-reduce") != std::string::npos);
    session.reset();

    // The surfaceless EGL context has no drawable to draw into and copy from.
    SessionOptions options;
    options.context = "egl";
    options.backend = "rtt-copy";
    Result<std::unique_ptr<Session>> no_drawable = Session::create(options);
    REQUIRE_FALSE(no_drawable.ok());
    INFO("rtt-copy on egl refused with: ", no_drawable.error().message);
    CHECK(no_drawable.error().kind == ErrorKind::Unavailable);
    CHECK(no_drawable.error().message.find("drawable") != std::string::npos);
}

TEST_CASE("GL 2.1: planar scenes in rtt-copy count what the analytic truth and fbo-mrt on GL 4.5 count") {
    SKIP_WITHOUT_GL();
    requireGl21Overrides();
    checkScenes(allBut("glx", drawableContextsUnderTest()), planarScenes());
}

TEST_CASE("GL 2.1: the default scene at eye_x 0, 5, 20 counts what Embree and fbo-mrt on GL 4.5 count") {
    SKIP_WITHOUT_GL();
    requireGl21Overrides();
    checkScenes(allBut("glx", drawableContextsUnderTest()), defaultScenes());
}

// Last and on its own: an X protocol error ends the process (Xlib's default handler), which must not
// take the other contexts' results with it.
TEST_CASE("GL 2.1: a GLX pbuffer counts what the truths and fbo-mrt on GL 4.5 count") {
    SKIP_WITHOUT_GL();
    requireGl21Overrides();
    const std::vector<std::string> contexts = drawableContextsUnderTest();
    if (std::find(contexts.begin(), contexts.end(), "glx") == contexts.end())
        SYNVIS_SKIP(std::string("glx is not among the contexts with a drawable here: ") +
                    (hasContextProvider("glx") ? "DISPLAY is not set (run under xvfb-run)"
                                               : "this build has no 'glx' context provider"));
    checkScenes({"glx"}, planarScenes());
    checkScenes({"glx"}, defaultScenes());
}

}  // TEST_SUITE("legacy-gl21")
