// `synvis run --lod-error PX`: a bad bound is exit 2 before any work, 0 gives the counts of no flag,
// and --explain names the level and triangles drawn per object.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/gl_skips.hpp"
#include "tests/support/gl_test_fixtures.hpp"

using namespace synvis;
using synvis::testing::CliRun;
using synvis::testing::runCli;
using synvis::testing::shellQuoted;

namespace {

const std::string kBunny = SYNVIS_SOURCE_DIR "/data/models/stanford-bunny.obj";

// The bunny 4 m tall, half behind a wall, 60 m out: 40 pixels tall at 256 x 256.
std::string bunnyScene() {
    const nlohmann::json scene = {
        {"synvis_scene", 1},
        {"meshes", {{"bunny", {{"obj", kBunny}}}, {"wall", {{"box", {3, 6, 0.2}}}}}},
        {"materials", {{"fur", {{"color", {0.6, 0.5, 0.4}}}}, {"stone", {{"color", {0.5, 0.5, 0.5}}}}}},
        {"objects",
         {{{"name", "bunny"}, {"mesh", "bunny"}, {"material", "fur"}, {"target", true},
           {"transform", {{"translate", {0, -0.3, 0}}, {"scale", 26}}}},
          {{"name", "wall"}, {"mesh", "wall"}, {"material", "stone"}, {"transform", {{"translate", {-1.8, 1, -2}}}}}}},
        {"observers",
         {{{"name", "scope"}, {"eye", {0, 1.5, -60}}, {"look_at", {0, 1.5, 0}}, {"up", {0, 1, 0}}, {"fov_y_deg", 8},
           {"width", 256}, {"height", 256}, {"near", 1}, {"far", 500}}}}};
    const std::filesystem::path path = testing::scratchDir() / "lod-bunny.json";
    std::ofstream(path) << scene.dump(2);
    return path.string();
}

}  // namespace

TEST_SUITE("lod-gl") {

TEST_CASE("synvis run --lod-error: bad bounds are refused, 0 is full detail, --explain shows the levels") {
    SKIP_WITHOUT_CONTEXT("egl");
    if (!std::filesystem::exists(kBunny)) {
        MESSAGE("not tested: ", kBunny, " is missing");
        return;
    }
    const std::string scene = shellQuoted(bunnyScene());
    for (const char* bad : {"-1", "nan", "abc", "2000"}) {
        const CliRun run = runCli("run " + scene + " --context egl --lod-error " + bad);
        INFO("--lod-error ", std::string(bad), ": ", run.err);
        CHECK(run.exit_code == 2);
        CHECK(run.err.find("--lod-error") != std::string::npos);
    }
    const CliRun plain = runCli("run " + scene + " --context egl --algorithm false-color --json");
    const CliRun zero = runCli("run " + scene + " --context egl --algorithm false-color --json --lod-error 0");
    const CliRun coarse =
        runCli("run " + scene + " --context egl --algorithm false-color --json --lod-error 2 --explain");
    INFO(plain.err, zero.err, coarse.err);
    REQUIRE(plain.exit_code == 0);
    REQUIRE(zero.exit_code == 0);
    REQUIRE(coarse.exit_code == 0);
    const nlohmann::json a = nlohmann::json::parse(plain.out), b = nlohmann::json::parse(zero.out),
                         c = nlohmann::json::parse(coarse.out);
    const nlohmann::json& exact = a[0]["targets"][0];
    CHECK(exact["total"].get<int>() > 300);
    CHECK(exact["visible"].get<int>() > 0);
    CHECK(exact["hidden"].get<int>() > 0);
    for (const char* key : {"total", "visible", "hidden"}) CHECK(b[0]["targets"][0][key] == exact[key]);
    // 2 px: a coarser level, the counts within a few percent of full detail's.
    CHECK(coarse.err.find("levels of detail") != std::string::npos);
    CHECK(coarse.err.find("bunny: level 0 of") == std::string::npos);
    CHECK(coarse.err.find("of 69451 triangles)") != std::string::npos);
    const double full = exact["visible_fraction"].get<double>(), lod = c[0]["targets"][0]["visible_fraction"].get<double>();
    CHECK(std::abs(full - lod) < 0.03);
}

}  // TEST_SUITE
