// Fixtures the end-to-end tests share: the front observer and planar shapes their scenes are made
// of, planar scenes with their analytic truth, the default scene at an eye position, the contexts
// with a drawable, the GL tier's skip guard (gl_skips.hpp), and the `synvis` CLI run in a child
// process with its --json read back.
// Header-only: the build compiles tests/*.cpp and tests/truth/*.cpp only.
#pragma once
#include <doctest/doctest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/rhi/context.hpp"
#include <synvis/default_scene.hpp>
#include <synvis/results.hpp>
#include <synvis/scene.hpp>
#include <synvis/session.hpp>
#include "tests/support/gl_skips.hpp"
#include "tests/support/observers.hpp"
#include "tests/truth/analytic_truth.hpp"

namespace synvis::testing {

// ---- scenes -------------------------------------------------------------------------------------

// "front": at (0, 0, 10) looking at the origin, 60 degrees, 0.1..5000.
inline Observer frontObserver(int width, int height) {
    return observerLookingAt({0.0f, 0.0f, 10.0f}, {0.0f, 0.0f, 0.0f}, 60.0f, width, height, 0.1f, 5000.0f, "front");
}

// A box tilted so that three faces show.
inline truth::PlanarShape tiltedCrate(const char* name, glm::dvec3 centre, bool target) {
    return truth::box(name, centre, {1.2, 0.9, 0.8}, target, {25, 35, 5});
}

// A wall nearer the eye that hides the right-hand half of a target at the origin: its left edge lies
// on the line from the eye through the origin.
inline truth::PlanarShape rightHalfWall() { return truth::rectangle("wall", {2.5, 0, 5}, {2.5, 4}, false); }

struct PlanarCase {
    std::string name;
    truth::PlanarScene planar;
    Scene scene;               // toSynvisScene(planar), what the library sees
    truth::TruthCounts truth;  // analyticTruth(planar)
};

// `planar` with its scene (source "<`kind`: `name`>") and its analytic truth.
inline PlanarCase makePlanarCase(std::string name, truth::PlanarScene planar, const std::string& kind = "planar") {
    PlanarCase c{std::move(name), std::move(planar), {}, {}};
    c.scene = truth::toSynvisScene(c.planar);
    c.scene.source = "<" + kind + ": " + c.name + ">";
    c.truth = truth::analyticTruth(c.planar);
    return c;
}

// Pointers to the cases' scenes, in order, for evaluateEveryCombination and the like.
inline std::vector<const Scene*> scenePointers(const std::vector<PlanarCase>& cases) {
    std::vector<const Scene*> pointers;
    for (const PlanarCase& c : cases) pointers.push_back(&c.scene);
    return pointers;
}

// defaultScene(eye_x), its source "<default scene, eye_x N>".
inline Scene defaultSceneAt(float eye_x) {
    Scene scene = defaultScene(eye_x);
    scene.source = "<default scene, eye_x " + std::to_string(int(eye_x)) + ">";
    return scene;
}

inline std::vector<Scene> defaultScenesAt(const std::vector<float>& eye_positions) {
    std::vector<Scene> scenes;
    for (float eye_x : eye_positions) scenes.push_back(defaultSceneAt(eye_x));
    return scenes;
}

// ---- contexts -----------------------------------------------------------------------------------

inline bool hasContextProvider(const std::string& name) {
    for (const ContextProviderInfo& row : contextProviders())
        if (name == row.name) return true;
    return false;
}

// The providers whose contexts have a drawable (what rtt-copy draws into), glx last: an X protocol
// error ends the process, and must not take the others' results with it. osmesa must work on any
// machine with Mesa; the others are tested where they exist and say so where they do not.
inline std::vector<std::string> drawableContextsUnderTest() {
    std::vector<std::string> names;
#if SYNVIS_WITH_OSMESA
    names.push_back("osmesa");
#else
    MESSAGE("osmesa not tested: the library was built without SYNVIS_WITH_OSMESA");
#endif
    if (hasContextProvider("egl-pbuffer"))
        names.push_back("egl-pbuffer");
    else
        MESSAGE("egl-pbuffer not tested: this build has no 'egl-pbuffer' context provider");
    const bool display = std::getenv("DISPLAY") != nullptr;
    for (const std::string& windowed : std::vector<std::string>{"glfw", "glx"}) {
        if (!hasContextProvider(windowed))
            MESSAGE(windowed, " not tested: this build has no '", windowed, "' context provider");
        else if (!display)
            MESSAGE(windowed, " not tested: DISPLAY is not set (run under xvfb-run to cover it)");
        else
            names.push_back(windowed);
    }
    return names;
}

// Whether `context` can be made here at all, apart from any back end (the probe is closed again): a
// context that cannot be made is reported by name (a failure for osmesa, which must work anywhere).
inline bool contextCanBeMade(const std::string& context, int width = ContextOptions{}.width,
                             int height = ContextOptions{}.height) {
    ContextOptions options;
    options.width = width;
    options.height = height;
    Result<std::unique_ptr<Context>> made = createContext(context, options);
    if (made) return true;
    const Error& e = made.error();
    if (context == "osmesa")
        FAIL_CHECK("osmesa must work on any machine with Mesa, but createContext failed: ", e.message);
    else if (e.kind == ErrorKind::Unavailable)
        MESSAGE(context, " not tested, unavailable here: ", e.message);
    else
        FAIL_CHECK(context, ": createContext failed with an error other than Unavailable: ", e.message);
    return false;
}

// The MESA_GL_VERSION_OVERRIDE a legacy suite needs: without it the suite would test nothing it
// means to, so it stops with `how_to_run`.
inline void requireMesaGlVersionOverride(const std::string& version, const std::string& how_to_run) {
    const char* actual = std::getenv("MESA_GL_VERSION_OVERRIDE");
    REQUIRE_MESSAGE((actual != nullptr && version == actual), how_to_run);
}

// ---- the CLI in a child process -----------------------------------------------------------------

// A folder of this process's scratch files, removed at exit.
inline const std::filesystem::path& scratchDir() {
    struct Dir {
        std::filesystem::path path;
        Dir() {
            path = std::filesystem::temp_directory_path() / ("synvis-tests-" + std::to_string(::getpid()));
            std::filesystem::create_directories(path);
        }
        ~Dir() {
            std::error_code ignored;
            std::filesystem::remove_all(path, ignored);
        }
    };
    static const Dir dir;
    return dir.path;
}

inline std::string shellQuoted(const std::string& text) {
    std::string quoted = "'";
    for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

inline std::string readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

struct CliRun {
    int exit_code = -1;  // 128 + the signal where the child was killed
    std::string out, err;
};

// Runs `program` with `args` (already shell-quoted where needed), after `env_prefix` (e.g.
// "env -u SYNVIS_DISABLE "), stdout and stderr kept apart.
inline CliRun runProgram(const std::string& program, const std::string& args, const std::string& env_prefix = "") {
    static int call = 0;
    const std::filesystem::path err_path = scratchDir() / ("stderr-" + std::to_string(++call) + ".txt");
    const std::string command =
        env_prefix + shellQuoted(program) + " " + args + " 2>" + shellQuoted(err_path.string());
    CliRun run;
    FILE* pipe = ::popen(command.c_str(), "r");
    REQUIRE_MESSAGE(pipe != nullptr, "cannot run " << command);
    char buffer[4096];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) run.out.append(buffer, n);
    const int status = ::pclose(pipe);
    run.exit_code =
        WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    run.err = readFile(err_path);
    return run;
}

// The built CLI, as runProgram runs it.
inline CliRun runCli(const std::string& args, const std::string& env_prefix = "") {
    return runProgram(SYNVIS_CLI_PATH, args, env_prefix);
}

// The `--json` output of a CLI run that must succeed (exit 0, its stderr in the message where not).
inline nlohmann::json runCliJson(const std::string& args) {
    const CliRun run = runCli(args);
    INFO("synvis ", args, ": stderr: ", run.err);
    REQUIRE(run.exit_code == 0);
    return nlohmann::json::parse(run.out);
}

// One entry of a `--json` result's "targets" (nlohmann::json or ordered_json).
template <class Json>
TargetResult targetFromJson(const Json& t) {
    TargetResult target;
    target.name = t["name"].template get<std::string>();
    target.total = t["total"].template get<std::uint64_t>();
    target.visible = t["visible"].template get<std::uint64_t>();
    target.hazy = t["hazy"].template get<std::uint64_t>();
    target.hidden = t["hidden"].template get<std::uint64_t>();
    const auto status = synvis::parseTargetStatus(t["status"].template get<std::string>());
    REQUIRE_MESSAGE(status.has_value(), "unknown status ", t["status"]);
    target.status = *status;
    return target;
}

}  // namespace synvis::testing
