// `synvis run --limit NAME=VALUE`: a scene over a limit says which field raises it and how, and the
// option moves the limit for one run. No context is made: the scene is refused before any GL work.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "examples/synvis/scene_limit_option.hpp"
#include "tests/support/gl_test_fixtures.hpp"

namespace {

using namespace synvis;
using synvis::testing::CliRun;
using synvis::testing::runCli;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// One used sphere of 16 segments: 17 x 9 = 153 vertices, 256 triangles.
std::string oneBallScene() {
    return R"({"synvis_scene": 1, "meshes": {"ball": {"sphere": {"segments": 16}}},
        "materials": {"grey": {}}, "objects": [{"name": "b", "mesh": "ball", "material": "grey", "target": true}],
        "observers": [{"eye": [0, 0, -10], "look_at": [0, 0, 0], "width": 64, "height": 64}]})";
}

}  // namespace

TEST_SUITE("cli") {
    TEST_CASE("applySceneLimit sets the field it names and refuses anything else") {
        SceneLimits limits;
        CHECK(cli::applySceneLimit("max_triangles=12", limits).empty());
        CHECK(limits.max_triangles == 12);
        CHECK(cli::applySceneLimit("max_texture_side=4096", limits).empty());
        CHECK(limits.max_texture_side == 4096);
        CHECK(cli::sceneLimitNames().size() == 7);
        for (const char* bad : {"max_triangles", "max_triangles=", "max_triangles=-1", "max_triangles=0",
                                "max_triangles=12x", "max_texture_side=99999999999", "max_pixels=3"}) {
            INFO(bad);
            CHECK_FALSE(cli::applySceneLimit(bad, limits).empty());
        }
        CHECK(has(cli::applySceneLimit("max_pixels=3", limits), "max_vertices"));  // the valid names are listed
        CHECK(limits.max_triangles == 12);  // a refused assignment changes nothing
    }

    TEST_CASE("a scene over a limit exits 2 naming the field and the --limit option") {
        const std::filesystem::path scene = synvis::testing::scratchDir() / "one-ball-limits.json";
        std::ofstream(scene) << oneBallScene();
        const std::string path = synvis::testing::shellQuoted(scene.string());

        const CliRun over = runCli("run " + path + " --limit max_vertices=152 --algorithm false-color");
        INFO("stderr: " << over.err);
        CHECK(over.exit_code == 2);
        CHECK(over.out.empty());
        CHECK(has(over.err, "meshes.ball"));
        CHECK(has(over.err, "153 vertices"));
        CHECK(has(over.err, "SceneLimits::max_vertices"));
        CHECK(has(over.err, "--limit NAME=VALUE"));

        const CliRun unknown = runCli("run " + path + " --limit max_pixels=3");
        CHECK(unknown.exit_code == 2);
        CHECK(has(unknown.err, "max_pixels"));
    }
}
