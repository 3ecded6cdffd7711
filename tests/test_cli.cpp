// The `synvis` command line, run as a user would (exit codes, messages, --json), and the result
// renderings it prints (toJson, printTable, finaliseCounts) on hand-made results.
#include <doctest/doctest.h>

#include "core/query/pixel_compare.hpp"


#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <synvis/results.hpp>
#include <synvis/version.hpp>
#include "examples/synvis/cli_table.hpp"
#include "tests/support/gl_test_fixtures.hpp"

namespace {

namespace fs = std::filesystem;
using synvis::testing::CliRun;
using synvis::testing::readFile;
using synvis::testing::runCli;  // the built CLI with `args` (already shell-quoted where needed)
using synvis::testing::scratchDir;
using synvis::testing::shellQuoted;

fs::path writeFile(const std::string& name, const std::string& text) {
    const fs::path path = scratchDir() / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
}


// Whether `synvis info` finds a working context on which `backend` can run.
bool backendRunsSomewhere(const std::string& backend) {
    const CliRun info = runCli("info --json");
    if (info.exit_code != 0) return false;
    const nlohmann::json report = nlohmann::json::parse(info.out, nullptr, false);
    if (report.is_discarded() || !report.contains("contexts")) return false;
    for (const nlohmann::json& context : report["contexts"]) {
        if (context.value("works", false) != true) continue;
        for (const nlohmann::json& verdict : context["backends"])
            if (verdict["name"] == backend && verdict["can_run"] == true) return true;
    }
    return false;
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

struct ContextBackend {
    std::string context, backend;
};

// Every (context, back end) that `synvis info --json` says works here.
std::vector<ContextBackend> workingPairs() {
    const CliRun info = runCli("info --json");
    INFO("synvis info --json: exit ", info.exit_code, "; stderr: ", info.err);
    REQUIRE(info.exit_code == 0);
    const nlohmann::json report = nlohmann::json::parse(info.out, nullptr, false);
    REQUIRE(report.is_object());
    REQUIRE(report["contexts"].is_array());
    std::vector<ContextBackend> pairs;
    for (const nlohmann::json& context : report["contexts"]) {
        if (context.value("works", false) != true) continue;
        for (const nlohmann::json& verdict : context["backends"])
            if (verdict["can_run"] == true) pairs.push_back({context["name"], verdict["name"]});
    }
    return pairs;
}

// Every line on stderr is a "synvis: " message.
void checkMessageLines(const CliRun& run) {
    std::istringstream lines(run.err);
    std::string line;
    while (std::getline(lines, line)) CHECK_MESSAGE(line.rfind("synvis: ", 0) == 0, "stderr line: " << line);
}

// Bad input: exit 2, nothing on stdout, and a message naming each of `parts` (file, JSON path, ...).
void checkBadInput(const CliRun& run, const std::vector<std::string>& parts) {
    INFO("stderr: " << run.err);
    CHECK(run.exit_code == 2);
    CHECK(run.out.empty());
    CHECK_FALSE(run.err.empty());
    checkMessageLines(run);
    for (const std::string& part : parts)
        CHECK_MESSAGE(contains(run.err, part), "message should name " << part);
}

// A small valid scene; the bad-input cases each break one thing in it.
std::string validScene(const std::string& meshes_extra = "", const std::string& ball_translate = "[0, 0, 0]",
                       const std::string& near_far = "\"near\": 0.1, \"far\": 100") {
    return R"({
  "synvis_scene": 1,
  "meshes": {"wall": {"box": [4, 2, 0.2]}, "ball": {"sphere": {"radius": 1, "segments": 16}})" +
           meshes_extra + R"(},
  "materials": {"grey": {"color": [0.5, 0.5, 0.5]}, "red": {"color": [0.8, 0.1, 0.1]}},
  "objects": [
    {"name": "wall", "mesh": "wall", "material": "grey",
     "transform": {"translate": [2, 0, -2], "rotate_deg": [0, 0, 0], "scale": 1}},
    {"name": "ball", "mesh": "ball", "material": "red", "target": true,
     "transform": {"translate": )" +
           ball_translate + R"(, "rotate_deg": [0, 0, 0], "scale": 1}}
  ],
  "lights": [{"type": "ambient", "color": [0.4, 0.4, 0.4]},
             {"type": "directional", "direction": [-1, -2, 1], "color": [0.6, 0.6, 0.6], "shadows": false}],
  "fog": {"color": [0.6, 0.7, 0.8], "density": 0.0},
  "background": [0.4, 0.6, 0.8],
  "observers": [{"name": "eye", "eye": [0, 0, -10], "look_at": [0, 0, 0], "up": [0, 1, 0],
                 "fov_y_deg": 60, "width": 64, "height": 64, )" +
           near_far + R"(}]
})";
}

// The result object of docs/design.md's --json schema, checked key by key.
void checkResultSchema(const nlohmann::json& result) {
    REQUIRE(result.is_object());
    const std::vector<std::string> keys = {"observer", "algorithm", "backend",  "context", "reduction",
                                           "backend_reason", "count_encoding", "width", "height",
                                           "samples_per_pixel", "sample_pattern", "targets", "timing_ms"};
    CHECK(result.size() == keys.size());
    for (const std::string& key : keys) REQUIRE_MESSAGE(result.contains(key), "missing key " << key);
    for (const char* key : {"observer", "algorithm", "backend", "context", "reduction", "backend_reason", "count_encoding"})
        CHECK_MESSAGE(result[key].is_string(), key);
    CHECK(result["width"].is_number_integer());
    CHECK(result["height"].is_number_integer());
    // Always there, 1 unless --samples asked for more.
    CHECK(result["samples_per_pixel"].is_number_integer());
    CHECK(result["samples_per_pixel"].get<int>() >= 1);
    REQUIRE(result["targets"].is_array());
    for (const nlohmann::json& target : result["targets"]) {
        INFO("target: " << target.dump());
        REQUIRE(target.is_object());
        // docs/design.md's nine keys and depth_resolution_m, then only the detection keys synvis/detection.hpp
        // adds and depth_ambiguous_reason with that status.
        REQUIRE(target.contains("depth_resolution_m"));
        CHECK((target["depth_resolution_m"].is_null() || target["depth_resolution_m"].get<double>() > 0.0));
        std::size_t optional_keys = 0;
        for (const char* key : {"apparent_contrast", "contrast_absent_reason", "p_detect", "p_recognize", "p_identify",
                                "level", "detection_inputs", "depth_ambiguous_reason"})
            optional_keys += target.contains(key) ? 1 : 0;
        CHECK(target.contains("depth_ambiguous_reason") == (target["status"] == "depth_ambiguous"));
        CHECK(target.size() == 10 + optional_keys);
        CHECK(target["name"].is_string());
        for (const char* key : {"total", "visible", "hazy", "hidden"})
            CHECK_MESSAGE(target[key].is_number_unsigned(), key);
        for (const char* key : {"visible_fraction", "hazy_fraction", "mean_color_difference"})
            CHECK_MESSAGE(target[key].is_number(), key);
        REQUIRE(target["status"].is_string());
        const auto total = target["total"].get<std::uint64_t>();
        const auto visible = target["visible"].get<std::uint64_t>();
        const auto hazy = target["hazy"].get<std::uint64_t>();
        CHECK(visible + hazy + target["hidden"].get<std::uint64_t>() == total);
        if (total == 0) {
            CHECK(target["status"] == "not_in_view");
            CHECK(target["visible_fraction"].get<double>() == 0.0);
        } else {
            CHECK(target["status"] == "ok");
            CHECK(target["visible_fraction"].get<double>() ==
                  doctest::Approx(double(visible) / double(total)));
            CHECK(target["hazy_fraction"].get<double>() == doctest::Approx(double(hazy) / double(total)));
        }
    }
    REQUIRE(result["timing_ms"].is_object());
    CHECK(result["timing_ms"].size() == 4);
    for (const char* key : {"render", "compare", "reduce", "total"})
        CHECK_MESSAGE(result["timing_ms"][key].is_number(), key);
}

const nlohmann::json* findTarget(const nlohmann::json& result, const std::string& name) {
    for (const nlohmann::json& target : result["targets"])
        if (target["name"] == name) return &target;
    return nullptr;
}

synvis::QueryResult handMadeResult() {
    synvis::QueryResult result;
    result.observer = "eye";
    result.algorithm = "false-color";
    result.backend = "fbo-mrt";
    result.context = "egl";
    result.reduction = "pingpong:1";
    result.width = 512;
    result.height = 512;
    synvis::TargetResult tank;
    tank.name = "tank";
    tank.total = 1234;
    tank.visible = 900;
    tank.hazy = 100;
    tank.mean_color_difference = 0.12;
    synvis::finaliseCounts(tank);
    synvis::TargetResult far_away;
    far_away.name = "far-away-truck";
    synvis::finaliseCounts(far_away);
    result.targets = {tank, far_away};
    result.timing_ms = {1.25, 0.5, 0.75, 2.5};
    return result;
}

std::vector<std::string> linesOf(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) lines.push_back(line);
    return lines;
}

// The lines of `text` that start with `prefix`.
std::size_t linesStartingWith(const std::string& text, const std::string& prefix) {
    std::size_t n = 0;
    for (const std::string& line : linesOf(text)) n += line.rfind(prefix, 0) == 0;
    return n;
}

// A --json document with the timings taken out: what two runs of the same query must agree on.
nlohmann::json withoutTimings(nlohmann::json results) {
    for (nlohmann::json& result : results) result.erase("timing_ms");
    return results;
}

}  // namespace

TEST_SUITE_BEGIN("cli");

// ---- no GL: the renderings, on hand-made results ----

TEST_CASE("finaliseCounts fills hidden, the fractions and the status") {
    synvis::TargetResult target;
    target.total = 1000;
    target.visible = 600;
    target.hazy = 150;
    synvis::finaliseCounts(target);
    CHECK(target.hidden == 250);
    CHECK(target.visible_fraction == doctest::Approx(0.6));
    CHECK(target.hazy_fraction == doctest::Approx(0.15));
    CHECK(target.status == synvis::TargetStatus::Ok);

    synvis::TargetResult all_visible;
    all_visible.total = all_visible.visible = 77;
    synvis::finaliseCounts(all_visible);
    CHECK(all_visible.hidden == 0);
    CHECK(all_visible.visible_fraction == 1.0);

    synvis::TargetResult out_of_view;
    out_of_view.visible_fraction = 0.5;  // stale values must not survive
    synvis::finaliseCounts(out_of_view);
    CHECK(out_of_view.hidden == 0);
    CHECK(out_of_view.visible_fraction == 0.0);
    CHECK(out_of_view.hazy_fraction == 0.0);
    CHECK(out_of_view.status == synvis::TargetStatus::NotInView);

    // 8192 x 8192 and beyond: counts stay exact integers.
    synvis::TargetResult huge;
    huge.total = (std::uint64_t(1) << 40) + 3;
    huge.visible = (std::uint64_t(1) << 39) + 1;
    synvis::finaliseCounts(huge);
    CHECK(huge.hidden == (std::uint64_t(1) << 39) + 2);
}

TEST_CASE("toJson writes docs/design.md's schema") {
    const synvis::QueryResult result = handMadeResult();
    const nlohmann::json j = nlohmann::json::parse(synvis::toJson(result));
    checkResultSchema(j);
    CHECK(j["observer"] == "eye");
    CHECK(j["algorithm"] == "false-color");
    CHECK(j["backend"] == "fbo-mrt");
    CHECK(j["context"] == "egl");
    CHECK(j["reduction"] == "pingpong:1");
    CHECK(j["width"] == 512);
    CHECK(j["height"] == 512);
    CHECK(j["samples_per_pixel"] == 1);
    REQUIRE(j["targets"].size() == 2);
    const nlohmann::json& tank = j["targets"][0];
    CHECK(tank["name"] == "tank");
    CHECK(tank["total"] == 1234);
    CHECK(tank["visible"] == 900);
    CHECK(tank["hazy"] == 100);
    CHECK(tank["hidden"] == 234);
    CHECK(tank["visible_fraction"].get<double>() == doctest::Approx(900.0 / 1234.0));
    CHECK(tank["hazy_fraction"].get<double>() == doctest::Approx(100.0 / 1234.0));
    CHECK(tank["mean_color_difference"].get<double>() == doctest::Approx(0.12));
    CHECK(tank["status"] == "ok");
    CHECK(j["targets"][1]["status"] == "not_in_view");
    CHECK(j["timing_ms"]["render"].get<double>() == 1.25);
    CHECK(j["timing_ms"]["compare"].get<double>() == 0.5);
    CHECK(j["timing_ms"]["reduce"].get<double>() == 0.75);
    CHECK(j["timing_ms"]["total"].get<double>() == 2.5);
}

TEST_CASE("toJson keeps counts past 2^53 exact") {
    synvis::QueryResult result = handMadeResult();
    result.targets[0].total = (std::uint64_t(1) << 60) + 1;
    result.targets[0].visible = (std::uint64_t(1) << 60);
    result.targets[0].hazy = 0;
    synvis::finaliseCounts(result.targets[0]);
    const std::string text = synvis::toJson(result);
    CHECK(contains(text, "1152921504606846977"));
    const nlohmann::json j = nlohmann::json::parse(text);
    CHECK(j["targets"][0]["total"].get<std::uint64_t>() == (std::uint64_t(1) << 60) + 1);
    CHECK(j["targets"][0]["hidden"].get<std::uint64_t>() == 1);
}

TEST_CASE("toJsonArray is an array of the same objects, empty included") {
    const synvis::QueryResult first = handMadeResult();
    synvis::QueryResult second = handMadeResult();
    second.algorithm = "color";
    const nlohmann::json array = nlohmann::json::parse(synvis::toJsonArray({first, second}));
    REQUIRE(array.is_array());
    REQUIRE(array.size() == 2);
    CHECK(array[0] == nlohmann::json::parse(synvis::toJson(first)));
    CHECK(array[1]["algorithm"] == "color");
    const nlohmann::json empty = nlohmann::json::parse(synvis::toJsonArray({}));
    CHECK(empty.is_array());
    CHECK(empty.empty());
}

TEST_CASE("printTable: header, aligned columns, timing") {
    std::ostringstream out;
    synvis::cli::printTable(out, handMadeResult());
    const std::vector<std::string> lines = linesOf(out.str());
    INFO("table:\n" << out.str());
    REQUIRE(lines.size() == 5);
    CHECK(lines[0] == "observer eye \u2014 false-color on fbo-mrt/egl, 512x512, reduction pingpong:1");
    for (const char* column : {"target", "total", "visible", "hazy", "hidden", "visible %", "status"})
        CHECK_MESSAGE(contains(lines[1], column), column);
    CHECK(contains(lines[2], "tank"));
    CHECK(contains(lines[2], "72.93"));
    CHECK(contains(lines[2], "ok"));
    CHECK(contains(lines[3], "far-away-truck"));
    CHECK(contains(lines[3], "not_in_view"));
    CHECK(contains(lines[4], "timing"));
    CHECK(contains(lines[4], "2.500"));

    // Numbers end where their header ends.
    const std::size_t total_end = lines[1].find("total") + std::string("total").size();
    CHECK(lines[2].substr(total_end - 4, 4) == "1234");
    const std::size_t hidden_end = lines[1].find("hidden") + std::string("hidden").size();
    CHECK(lines[2].substr(hidden_end - 3, 3) == "234");
    CHECK(lines[2].find("ok") == lines[1].find("status"));
}

TEST_CASE("printTable with no targets says so") {
    synvis::QueryResult result = handMadeResult();
    result.targets.clear();
    std::ostringstream out;
    synvis::cli::printTable(out, result);
    CHECK(contains(out.str(), "(no targets)"));
}


// ---- the command line, before any context is made ----

TEST_CASE("synvis --version and --help") {
    const CliRun version = runCli("--version");
    CHECK(version.exit_code == 0);
    // The version <synvis/version.hpp> was generated with, from project() in CMakeLists.txt.
    CHECK(version.out == std::string("synvis ") + SYNVIS_VERSION_STRING + "\n");
    const CliRun help = runCli("run --help");
    CHECK(help.exit_code == 0);
    for (const char* option : {"--algorithm", "--backend", "--context", "--reduction", "--size", "--observer",
                               "--json", "--dump-images", "--disable", "--eye-x"})
        CHECK_MESSAGE(contains(help.out, option), option);
}

TEST_CASE("synvis without or with an unknown subcommand is bad input") {
    const CliRun none = runCli("");
    CHECK(none.exit_code == 2);
    checkMessageLines(none);
    const CliRun unknown = runCli("frobnicate");
    checkBadInput(unknown, {"frobnicate", "run, batch, info, bench or calibrate"});
}

TEST_CASE("a valid scene file is not bad input") {
    // Scene and options are checked before any context is made. With no context to be had (glx and
    // no X display) a valid scene is exit 3, where a bad one would be exit 2.
    const fs::path scene = writeFile("valid-check.json", validScene());
    const CliRun run = runCli("run --context glx --algorithm false-color " + shellQuoted(scene.string()), "env -u DISPLAY ");
    INFO("stderr: " << run.err);
    CHECK(run.exit_code == 3);
    CHECK(run.out.empty());
    checkMessageLines(run);
    CHECK(contains(run.err, "glx"));
}

TEST_CASE("bad scene files are exit 2 with file, JSON path and what was expected") {
    SUBCASE("malformed JSON") {
        const std::string text = validScene();
        const fs::path scene = writeFile("malformed.json", text.substr(0, text.size() / 2));
        checkBadInput(runCli("run " + shellQuoted(scene.string())), {scene.string()});
    }
    SUBCASE("a missing mesh file") {
        const fs::path scene =
            writeFile("missing-mesh.json", validScene(R"(, "figure": {"obj": "models/nosuch.obj"})"));
        checkBadInput(runCli("run " + shellQuoted(scene.string())),
                      {scene.string(), "meshes.figure", "nosuch.obj", "expected"});
    }
    SUBCASE("an infinite number in a transform") {
        const fs::path scene = writeFile("infinite.json", validScene("", "[0, 1e999, 0]"));
        checkBadInput(runCli("run " + shellQuoted(scene.string())),
                      {scene.string(), "objects[1].transform.translate", "expected"});
    }
    SUBCASE("near >= far") {
        const fs::path scene =
            writeFile("near-far.json", validScene("", "[0, 0, 0]", "\"near\": 10, \"far\": 5"));
        checkBadInput(runCli("run " + shellQuoted(scene.string())),
                      {scene.string(), "observers[0]", "far", "expected"});
    }
    SUBCASE("a scene file that does not exist") {
        const std::string missing = (scratchDir() / "no-such-scene.json").string();
        checkBadInput(runCli("run " + shellQuoted(missing)), {missing});
    }
}

TEST_CASE("bad options are exit 2 with the option and what was expected") {
    SUBCASE("--size 0x512") { checkBadInput(runCli("run --size 0x512"), {"--size", "0x512", "WxH"}); }
    SUBCASE("--size malformed") { checkBadInput(runCli("run --size 512"), {"--size", "512", "WxH"}); }
    SUBCASE("--size negative") { checkBadInput(runCli("run --size=-4x4"), {"--size", "-4x4", "negative"}); }
    SUBCASE("--algorithm unknown") {
        checkBadInput(runCli("run --algorithm telepathy"),
                      {"--algorithm", "telepathy", "false-color", "run --help"});
    }
    SUBCASE("--backend unknown") {
        checkBadInput(runCli("run --backend vulkan"), {"--backend", "vulkan", "cpu-readback", "run --help"});
    }
    SUBCASE("--context unknown") {
        checkBadInput(runCli("run --context wayland"), {"--context", "wayland", "egl", "run --help"});
    }
    SUBCASE("--reduction unknown") {
        checkBadInput(runCli("run --reduction magic"), {"--reduction", "magic", "pingpong"});
    }
    SUBCASE("--disable unknown capability") {
        checkBadInput(runCli("run --disable warp_drive"), {"--disable", "warp_drive", "framebuffer_object"});
    }
    SUBCASE("--observer nosuch") {
        checkBadInput(runCli("run --observer nosuch"), {"--observer", "nosuch", "eye"});
    }
    SUBCASE("--eye-x with a scene file") {
        const fs::path scene = writeFile("eye-x.json", validScene());
        checkBadInput(runCli("run --eye-x 3 " + shellQuoted(scene.string())), {"--eye-x", scene.string()});
    }
}

TEST_CASE("synvis info lists every provider and back end, working or not") {
    const CliRun info = runCli("info");
    INFO("stdout: " << info.out << "\nstderr: " << info.err);
    CHECK((info.exit_code == 0 || info.exit_code == 3));
    for (const char* provider : {"egl-device", "egl", "osmesa", "glfw", "egl-pbuffer", "glx"})
        CHECK_MESSAGE(contains(info.out, std::string("context ") + provider + " \u2014 "), provider);
    CHECK(contains(info.out, "fbo-mrt"));
}

TEST_CASE("synvis run --output to a path that cannot be written is exit 2, before any context is made") {
    const std::string unwritable = (scratchDir() / "no-such-folder" / "results.json").string();
    // With no context to be had here, a check made after the context would be exit 3.
    const CliRun no_gl = runCli("run --context glx --output " + shellQuoted(unwritable), "env -u DISPLAY ");
    checkBadInput(no_gl, {"--output", unwritable});
    // Where a context could be made, none is: the line saying which one was chosen never comes.
    const CliRun run = runCli("run --output " + shellQuoted(unwritable));
    checkBadInput(run, {"--output", unwritable});
    CHECK(!contains(run.err, " on "));
    CHECK(!fs::exists(unwritable));
}

TEST_SUITE_END();

TEST_SUITE_BEGIN("cli-gl");

TEST_CASE("synvis run on the default scene prints a table") {
    SKIP_WITHOUT_GL();
    const CliRun run = runCli("run");
    INFO("stderr: " << run.err);
    REQUIRE(run.exit_code == 0);
    checkMessageLines(run);
    // One short line says what was chosen (`synvis: fbo-mrt on egl \u2014 llvmpipe, GL 4.5`); the why is for -v.
    CHECK(contains(run.err, " on egl \u2014 "));
    CHECK(!contains(run.err, "back end choices"));
    CHECK(contains(run.out, "figure"));
    CHECK(contains(run.out, "observer eye"));
    CHECK(contains(run.out, "visible %"));
    CHECK(contains(run.out, "timing"));
}

TEST_CASE("synvis run --json prints only the schema's array") {
    SKIP_WITHOUT_GL();
    const CliRun run = runCli("run --json");
    INFO("stderr: " << run.err);
    REQUIRE(run.exit_code == 0);
    nlohmann::json results;
    REQUIRE_NOTHROW(results = nlohmann::json::parse(run.out));  // nothing else on stdout
    REQUIRE(results.is_array());
    CHECK(results.size() == synvis::allAlgorithms().size());  // --algorithm all: every algorithm, one observer
    std::vector<std::string> algorithms;
    for (const nlohmann::json& result : results) {
        checkResultSchema(result);
        algorithms.push_back(result["algorithm"]);
        CHECK(result["observer"] == "eye");
        CHECK(result["width"] == 512);
        CHECK(result["height"] == 512);
        const nlohmann::json* figure = findTarget(result, "figure");
        REQUIRE(figure != nullptr);
        CHECK((*figure)["total"].get<std::uint64_t>() > 0);
        if (result["algorithm"] == "false-color") CHECK((*figure)["hazy"] == 0);
    }
    CHECK(algorithms == std::vector<std::string>{"color", "false-color", "hazy"});
}

TEST_CASE("synvis run passes the chosen reduction, observer and size through") {
    SKIP_WITHOUT_GL();
    const CliRun run =
        runCli("run --json --algorithm false-color --reduction cpu --observer eye --size 96x64");
    INFO("stderr: " << run.err);
    REQUIRE(run.exit_code == 0);
    const nlohmann::json results = nlohmann::json::parse(run.out);
    REQUIRE(results.size() == 1);
    checkResultSchema(results[0]);
    CHECK(results[0]["algorithm"] == "false-color");
    CHECK(results[0]["reduction"] == "cpu");
    CHECK(results[0]["width"] == 96);
    CHECK(results[0]["height"] == 64);

    const CliRun pingpong = runCli("run --json --algorithm false-color --reduction pingpong:4");
    INFO("stderr: " << pingpong.err);
    REQUIRE(pingpong.exit_code == 0);
    CHECK(nlohmann::json::parse(pingpong.out)[0]["reduction"] == "pingpong:4");
}

TEST_CASE("synvis run --backend NAME runs that back end") {
    SKIP_WITHOUT_GL();
    for (const std::string backend : {"fbo-mrt", "cpu-readback"}) {
        CAPTURE(backend);
        if (!backendRunsSomewhere(backend)) {
            synvis::testing::recordSkip("'synvis info' finds no context that " + backend + " can run on");
            continue;
        }
        const CliRun run = runCli("run --json --backend " + backend);
        INFO("stderr: " << run.err);
        REQUIRE(run.exit_code == 0);
        CHECK(contains(run.err, "synvis: " + backend + " on "));
        const nlohmann::json results = nlohmann::json::parse(run.out);
        REQUIRE(results.size() == synvis::allAlgorithms().size());
        for (const nlohmann::json& result : results) {
            checkResultSchema(result);
            CHECK(result["backend"] == backend);
        }
    }
}

TEST_CASE("synvis run on a scene file, and --dump-images") {
    SKIP_WITHOUT_GL();
    const fs::path scene = writeFile("valid.json", validScene());
    const fs::path dump = scratchDir() / "dump" / "nested";
    const CliRun run =
        runCli("run --json " + shellQuoted(scene.string()) + " --dump-images " + shellQuoted(dump.string()));
    INFO("stderr: " << run.err);
    REQUIRE(run.exit_code == 0);
    const nlohmann::json results = nlohmann::json::parse(run.out);
    REQUIRE(results.size() == synvis::allAlgorithms().size());
    for (const nlohmann::json& result : results) {
        checkResultSchema(result);
        CHECK(result["width"] == 64);
        const nlohmann::json* ball = findTarget(result, "ball");
        REQUIRE(ball != nullptr);
        CHECK((*ball)["total"].get<std::uint64_t>() > 0);
    }
    REQUIRE(fs::is_directory(dump));
    int pngs = 0;
    for (const auto& entry : fs::directory_iterator(dump)) pngs += entry.path().extension() == ".png";
    CHECK_MESSAGE(pngs > 0, "--dump-images wrote no PNG into " << dump);
}

TEST_CASE("--size larger than the context supports is exit 2") {
    SKIP_WITHOUT_GL();
    const CliRun run = runCli("run --size 100000x100000");
    INFO("stderr: " << run.err);
    CHECK(run.exit_code == 2);
    CHECK(run.out.empty());
    checkMessageLines(run);
    CHECK(contains(run.err, "--size 100000x100000"));
    CHECK(contains(run.err, "at most"));
}

TEST_CASE("synvis info says what works here, and --json says the same") {
    SKIP_WITHOUT_GL();
    const CliRun info = runCli("info");
    INFO("stdout: " << info.out << "\nstderr: " << info.err);
    CHECK(info.exit_code == 0);
    CHECK(contains(info.out, "works:"));
    CHECK(contains(info.out, "max texture size"));

    const CliRun json = runCli("info --json");
    REQUIRE((json.exit_code == 0));
    nlohmann::json report;
    REQUIRE_NOTHROW(report = nlohmann::json::parse(json.out));
    REQUIRE(report["contexts"].is_array());
    bool egl_listed = false, one_works = false;
    for (const nlohmann::json& context : report["contexts"]) {
        egl_listed = egl_listed || context["name"] == "egl";
        if (context["works"] == true) {
            one_works = true;
            CHECK(context["caps"]["limits"]["max_texture_size"].get<int>() > 0);
            CHECK(context["backends"].is_array());
        } else {
            CHECK(context["error"].is_string());
        }
    }
    CHECK(egl_listed);
    CHECK(one_works);
}

// `synvis run -v` once crashed with "std::get: wrong index for variant" for rtt-copy: every back end on
// every context that works here, with -v and without.
TEST_CASE("synvis run -v on every back end and context that works here: the choice, then why") {
    SKIP_WITHOUT_GL();
    const std::vector<ContextBackend> pairs = workingPairs();
    REQUIRE_FALSE(pairs.empty());
    for (const ContextBackend& pair : pairs) {
        const std::string chosen = "synvis: " + pair.backend + " on " + pair.context + " \u2014 ";
        const std::string args = "run --context " + pair.context + " --backend " + pair.backend;
        {
            const CliRun run = runCli(args + " -v --size 128x128");
            INFO("synvis ", args, " -v: exit ", run.exit_code, "\nstdout:\n", run.out, "\nstderr:\n", run.err);
            REQUIRE(run.exit_code == 0);
            checkMessageLines(run);
            CHECK(linesStartingWith(run.err, chosen) == 1);
            CHECK(linesStartingWith(run.err, "synvis: context: ") == 1);
            CHECK(linesStartingWith(run.err, "synvis: back end " + pair.backend + ": ") == 1);
            CHECK(linesStartingWith(run.err, "synvis: back end choices: ") == 1);
            // The count table, once per algorithm.
            CHECK(linesStartingWith(run.out, "observer eye \u2014 ") == synvis::allAlgorithms().size());
            CHECK(contains(run.out, "visible %"));
            CHECK(contains(run.out, "figure"));
        }
        {
            const CliRun run = runCli(args + " --algorithm false-color --size 64x64");
            INFO("synvis ", args, ": exit ", run.exit_code, "\nstdout:\n", run.out, "\nstderr:\n", run.err);
            REQUIRE(run.exit_code == 0);
            // Only the one line says what was chosen; the why is for -v.
            CHECK(linesOf(run.err).size() == 1);
            CHECK(linesStartingWith(run.err, chosen) == 1);
            CHECK(!contains(run.err, "back end choices"));
            CHECK(!contains(run.err, "synvis: context: "));
            CHECK(linesStartingWith(run.out, "observer eye \u2014 false-color on " + pair.backend + "/" + pair.context) ==
                  1);
        }
    }
}

// Results have a stdout of their own: whatever else writes to stdout in the process (a driver, at
// context creation) goes to stderr. MESA_EXTENSION_OVERRIDE=-GL_ARB_timer_query is the case that was
// reported; GALLIUM_DUMP_CPU=1 makes llvmpipe print its CPU caps with printf() when it loads, which
// proves that something did write to stdout in the run.
TEST_CASE("synvis run --json prints pure JSON on stdout even where the driver writes to stdout") {
    SKIP_WITHOUT_GL();
    for (const std::string env : {"MESA_EXTENSION_OVERRIDE=-GL_ARB_timer_query", "GALLIUM_DUMP_CPU=1"}) {
        const CliRun run = runCli("run --json --algorithm false-color", "env " + env + " ");
        INFO(env, " synvis run --json: exit ", run.exit_code, "\nstdout:\n", run.out, "\nstderr:\n", run.err);
        REQUIRE(run.exit_code == 0);
        nlohmann::json results;
        REQUIRE_NOTHROW(results = nlohmann::json::parse(run.out));
        REQUIRE(results.is_array());
        REQUIRE(results.size() == 1);
        checkResultSchema(results[0]);
        if (env == "GALLIUM_DUMP_CPU=1") {
            if (contains(run.err, "llvmpipe"))
                CHECK_MESSAGE(contains(run.err, "util_cpu_caps"), "llvmpipe printed nothing: the case proves less");
            else
                MESSAGE("not llvmpipe here: GALLIUM_DUMP_CPU may print nothing, and stdout was only checked for JSON");
        }
    }
}

TEST_CASE("synvis run --output FILE writes the --json document there, the tables still on stdout") {
    SKIP_WITHOUT_GL();
    const fs::path file = scratchDir() / "output" / "results.json";
    fs::create_directories(file.parent_path());
    const std::string query = "run --algorithm all --size 96x64";

    // One run with both: the file holds the very document stdout has.
    const CliRun both = runCli(query + " --json --output " + shellQuoted(file.string()));
    INFO("stderr: ", both.err);
    REQUIRE(both.exit_code == 0);
    REQUIRE(fs::exists(file));
    CHECK(readFile(file) == both.out);
    const nlohmann::json reference = nlohmann::json::parse(both.out);
    REQUIRE(reference.size() == synvis::allAlgorithms().size());
    fs::remove(file);

    // --output alone: tables on stdout, and the same document (but for timings) in the file.
    const CliRun tables = runCli(query + " --output " + shellQuoted(file.string()));
    INFO("stderr: ", tables.err);
    REQUIRE(tables.exit_code == 0);
    CHECK(linesStartingWith(tables.out, "observer eye \u2014 ") == synvis::allAlgorithms().size());
    CHECK(nlohmann::json::parse(tables.out, nullptr, false).is_discarded());
    REQUIRE(fs::exists(file));
    nlohmann::json written;
    REQUIRE_NOTHROW(written = nlohmann::json::parse(readFile(file)));
    for (const nlohmann::json& result : written) checkResultSchema(result);
    CHECK(withoutTimings(written) == withoutTimings(reference));
}

TEST_SUITE_END();
