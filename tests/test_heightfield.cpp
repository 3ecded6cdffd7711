// Heightfield terrain in the scene file ({"heightfield": {"png", "size", "height"}}): its vertices
// against the formula of core/scene/heightfield.hpp restated here, 16-bit against 8-bit, the
// refusals; on a GL context, its counts against the same surface written here as an OBJ file (from
// the formula, by this file's own code) on every back end and algorithm, and a target behind its
// crest hidden.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <synvis/scene_file.hpp>
#include <synvis/session.hpp>

#include "tests/support/every_combination.hpp"
#include "tests/support/gl_skips.hpp"
#include "tests/support/gl_test_fixtures.hpp"

namespace fs = std::filesystem;
using namespace synvis;

namespace {

const fs::path kHeightfieldDir = fs::path(SYNVIS_SOURCE_DIR) / "tests" / "data" / "heightfield";

struct TempDir {
    fs::path path;
    TempDir() {
        std::random_device random;
        path = fs::temp_directory_path() /
               ("synvis-heightfield-test-" + std::to_string(random()) + "-" + std::to_string(random()));
        fs::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    std::string write(const std::string& name, const std::string& bytes) const {
        std::ofstream(path / name, std::ios::binary) << bytes;
        return (path / name).string();
    }
};

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// --- a greyscale PNG written here (stored deflate blocks), independent of the image library ----

std::uint32_t crc32(const std::string& bytes) {
    std::uint32_t crc = 0xFFFFFFFFu;
    for (const char c : bytes) {
        crc ^= std::uint8_t(c);
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

std::string bigEndian32(std::uint32_t v) {
    return {char(v >> 24), char((v >> 16) & 0xFF), char((v >> 8) & 0xFF), char(v & 0xFF)};
}

std::string pngChunk(const std::string& type, const std::string& data) {
    return bigEndian32(std::uint32_t(data.size())) + type + data + bigEndian32(crc32(type + data));
}

std::string greyPng(const std::vector<std::uint16_t>& samples, int width, int height, int bits) {
    std::string raw;
    for (int j = 0; j < height; ++j) {
        raw.push_back('\0');  // filter: none
        for (int i = 0; i < width; ++i) {
            const std::uint16_t v = samples[std::size_t(j * width + i)];
            if (bits == 16) raw.push_back(char(v >> 8));
            raw.push_back(char(v & 0xFF));
        }
    }
    std::string zlib = "\x78\x01";
    std::uint32_t a = 1, b = 0;
    for (const char c : raw) {
        a = (a + std::uint8_t(c)) % 65521u;
        b = (b + a) % 65521u;
    }
    for (std::size_t at = 0; at < raw.size() || at == 0; at += 65535) {
        const std::size_t n = std::min<std::size_t>(65535, raw.size() - at);
        const bool last = at + n >= raw.size();
        zlib.push_back(char(last ? 1 : 0));
        zlib += {char(n & 0xFF), char(n >> 8), char(~n & 0xFF), char((~n >> 8) & 0xFF)};
        zlib.append(raw, at, n);
        if (last) break;
    }
    zlib += bigEndian32((b << 16) | a);
    const std::string header = bigEndian32(std::uint32_t(width)) + bigEndian32(std::uint32_t(height)) +
                               std::string{char(bits), 0, 0, 0, 0};
    return std::string("\x89PNG\r\n\x1a\n", 8) + pngChunk("IHDR", header) + pngChunk("IDAT", zlib) + pngChunk("IEND", "");
}

// --- the formula, restated -------------------------------------------------------------------

struct Grid {
    std::vector<std::uint16_t> samples;
    int width = 0, height = 0;
    double max_value = 255;
    double sx = 1, sz = 1, lo = 0, hi = 1;
    std::uint16_t at(int i, int j) const { return samples[std::size_t(j * width + i)]; }
    double x(int i) const { return -sx / 2 + i * sx / (width - 1); }
    double z(int j) const { return -sz / 2 + j * sz / (height - 1); }
    double y(int i, int j) const { return lo + (hi - lo) * at(i, j) / max_value; }
    glm::dvec3 p(int i, int j) const { return {x(i), y(i, j), z(j)}; }
    glm::dvec3 normal(int i, int j) const {
        const int i0 = std::max(i - 1, 0), i1 = std::min(i + 1, width - 1);
        const int j0 = std::max(j - 1, 0), j1 = std::min(j + 1, height - 1);
        return glm::normalize(glm::dvec3(-(y(i1, j) - y(i0, j)) / (x(i1) - x(i0)), 1.0,
                                         -(y(i, j1) - y(i, j0)) / (z(j1) - z(j0))));
    }
};

// tests/data/make_test_assets.py's ridge(i, j), 17 x 9.
Grid ridgeGrid() {
    Grid g;
    g.width = 17;
    g.height = 9;
    for (int j = 0; j < 9; ++j)
        for (int i = 0; i < 17; ++i) {
            const double crest = std::max(0.0, 1.0 - std::abs(j - 4) / 3.0);
            const double value = 40 + 150 * crest * (0.5 + 0.5 * i / 16.0) + 20 * ((i * 7 + j * 3) % 5) / 4.0;
            g.samples.push_back(std::uint16_t(std::floor(value + 0.5)));
        }
    return g;
}

using Triangle = std::array<glm::dvec3, 3>;

// Two per cell, split along (i+1, j)-(i, j+1): (i,j) (i,j+1) (i+1,j) and (i+1,j) (i,j+1) (i+1,j+1).
std::vector<Triangle> gridTriangles(const Grid& g) {
    std::vector<Triangle> out;
    for (int j = 0; j + 1 < g.height; ++j)
        for (int i = 0; i + 1 < g.width; ++i) {
            out.push_back({g.p(i, j), g.p(i, j + 1), g.p(i + 1, j)});
            out.push_back({g.p(i + 1, j), g.p(i, j + 1), g.p(i + 1, j + 1)});
        }
    return out;
}

std::vector<Triangle> meshTriangles(const MeshData& mesh) {
    std::vector<Triangle> out;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
        out.push_back({glm::dvec3(mesh.positions[mesh.indices[t]]), glm::dvec3(mesh.positions[mesh.indices[t + 1]]),
                       glm::dvec3(mesh.positions[mesh.indices[t + 2]])});
    return out;
}

void checkSameTriangles(const std::vector<Triangle>& actual, const std::vector<Triangle>& expected, double eps) {
    REQUIRE(actual.size() == expected.size());
    std::vector<bool> used(actual.size(), false);
    int missing = 0;
    for (const Triangle& e : expected) {
        bool found = false;
        for (std::size_t a = 0; a < actual.size() && !found; ++a) {
            if (used[a]) continue;
            for (int shift = 0; shift < 3 && !found; ++shift) {
                bool same = true;
                for (int k = 0; k < 3; ++k)
                    same = same && glm::length(actual[a][std::size_t((k + shift) % 3)] - e[std::size_t(k)]) <= eps;
                if (same) used[a] = found = true;
            }
        }
        if (!found) ++missing;
    }
    CHECK(missing == 0);
}

Result<Scene> heightfieldScene(const std::string& heightfield, const std::string& dir = kHeightfieldDir.string(),
                               const SceneLimits& limits = {}, bool used = true) {
    return parseSceneJson(R"({"synvis_scene": 1, "meshes": {"dem": {"heightfield": )" + heightfield +
                              R"(}, "box": {"box": [1, 1, 1]}}, "materials": {"soil": {}},
        "objects": [{"name": "ground", "mesh": ")" + std::string(used ? "dem" : "box") + R"(", "material": "soil"}],
        "observers": [{"eye": [0, 5, -20], "look_at": [0, 0, 0]}]})",
                          dir, "dem.json", limits);
}

void expectRefused(const Result<Scene>& scene, const std::vector<std::string>& parts) {
    REQUIRE_FALSE(scene.ok());
    CHECK(scene.error().kind == ErrorKind::BadInput);
    for (const std::string& part : parts) {
        INFO("message: ", scene.error().message);
        CHECK(contains(scene.error().message, part));
    }
}

}  // namespace

TEST_SUITE_BEGIN("heightfield");

TEST_CASE("a heightfield's triangles stand where the formula puts them, row 0 (the PNG's top) at z = -sz/2") {
    const Result<Scene> scene = heightfieldScene(R"({"png": "ridge8.png", "size": [16, 8], "height": [-1, 3]})");
    REQUIRE_MESSAGE(scene.ok(), scene.error().message);
    const MeshData& mesh = scene->meshes[0];
    Grid g = ridgeGrid();
    g.sx = 16;
    g.sz = 8;
    g.lo = -1;
    g.hi = 3;
    CHECK(mesh.positions.size() == 17 * 9);
    CHECK(mesh.triangleCount() == 2 * 16 * 8);
    checkSameTriangles(meshTriangles(mesh), gridTriangles(g), 1e-5);
    for (const Triangle& t : meshTriangles(mesh)) CHECK(glm::cross(t[1] - t[0], t[2] - t[0]).y > 0.0);  // facing +y
    // Normals by central differences (one-sided at the edges); uvs drape an image upright.
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i) {
            const auto v = std::size_t(std::find_if(mesh.positions.begin(), mesh.positions.end(),
                                                    [&](const glm::vec3& p) { return glm::length(glm::dvec3(p) - g.p(i, j)) < 1e-5; }) -
                                       mesh.positions.begin());
            REQUIRE(v < mesh.positions.size());
            CHECK(glm::length(glm::dvec3(mesh.normals[v]) - g.normal(i, j)) < 1e-5);
            CHECK(mesh.uvs[v].x == doctest::Approx(i / 16.0));
            CHECK(mesh.uvs[v].y == doctest::Approx(1.0 - j / 8.0));
        }
}

TEST_CASE("a 16-bit heightfield of the same samples (v * 257) is the same surface") {
    const Result<Scene> eight = heightfieldScene(R"({"png": "ridge8.png", "size": [16, 8], "height": [-1, 3]})");
    const Result<Scene> sixteen = heightfieldScene(R"({"png": "ridge16.png", "size": [16, 8], "height": [-1, 3]})");
    REQUIRE_MESSAGE(eight.ok(), eight.error().message);
    REQUIRE_MESSAGE(sixteen.ok(), sixteen.error().message);
    CHECK(eight->meshes[0].indices == sixteen->meshes[0].indices);
    REQUIRE(eight->meshes[0].positions.size() == sixteen->meshes[0].positions.size());
    for (std::size_t v = 0; v < eight->meshes[0].positions.size(); ++v)
        CHECK(glm::length(eight->meshes[0].positions[v] - sixteen->meshes[0].positions[v]) < 1e-5f);
    // A flat heightfield (lo == hi) is allowed.
    CHECK(heightfieldScene(R"({"png": "ridge16.png", "size": [16, 8], "height": [2, 2]})").ok());
}

TEST_CASE("heightfields too small, in colour, or with sizes and heights out of range are bad input") {
    expectRefused(heightfieldScene(R"({"png": "tiny16.png", "size": [1, 1], "height": [0, 1]})"),
                  {"dem.json: meshes.dem.heightfield.png", "tiny16.png", "1x1", "at least 2x2"});
    expectRefused(heightfieldScene(R"({"png": "colour.png", "size": [1, 1], "height": [0, 1]})"),
                  {"meshes.dem.heightfield.png", "expected a greyscale PNG", "3 channels"});
    for (const char* size : {"[0, 8]", "[-1, 8]", "[1e39, 8]", "[\"NaN\", 8]", "[null, 8]"}) {
        INFO(size);
        expectRefused(heightfieldScene(std::string(R"({"png": "ridge8.png", "size": )") + size + R"(, "height": [0, 1]})"),
                      {"dem.json: meshes.dem.heightfield.size[0]", "positive finite number"});
    }
    expectRefused(heightfieldScene(R"({"png": "ridge8.png", "size": [1], "height": [0, 1]})"), {"meshes.dem.heightfield.size"});
    expectRefused(heightfieldScene(R"({"png": "ridge8.png", "size": [1, 1], "height": [3, -1]})"),
                  {"meshes.dem.heightfield.height", "lo <= hi"});
    expectRefused(heightfieldScene(R"({"png": "ridge8.png", "size": [1, 1], "height": [0, 1e39]})"),
                  {"meshes.dem.heightfield.height[1]"});
    expectRefused(heightfieldScene(R"({"png": "ridge8.png", "size": [1, 1]})"), {"meshes.dem.heightfield.height", "missing"});
    expectRefused(heightfieldScene(R"({"png": "ridge8.png", "size": [1, 1], "height": [0, 1], "scale": 2})"),
                  {"meshes.dem.heightfield.scale", "unknown key"});
    expectRefused(heightfieldScene(R"({"png": "absent.png", "size": [1, 1], "height": [0, 1]})"),
                  {"meshes.dem.heightfield.png", "not found"});
    // Not used by any object: not decoded, but its path must be readable.
    CHECK(heightfieldScene(R"({"png": "tiny16.png", "size": [1, 1], "height": [0, 1]})", kHeightfieldDir.string(), {}, false).ok());
    expectRefused(heightfieldScene(R"({"png": "absent.png", "size": [1, 1], "height": [0, 1]})", kHeightfieldDir.string(), {}, false),
                  {"meshes.dem.heightfield.png", "not found"});
    // NaN is no JSON number: the parser refuses it.
    expectRefused(heightfieldScene(R"({"png": "ridge8.png", "size": [NaN, 1], "height": [0, 1]})"), {"expected valid JSON"});
    // Its vertices count against the scene's budget before it is decoded: 17 x 9 = 153.
    SceneLimits limits;
    limits.max_vertices = 152;
    expectRefused(heightfieldScene(R"({"png": "ridge8.png", "size": [1, 1], "height": [0, 1]})", kHeightfieldDir.string(), limits),
                  {"dem.json: meshes.dem", "153 vertices", "SceneLimits::max_vertices"});
    // A PNG whose header claims more than the side limit, and one whose chunk runs past its end.
    TempDir dir;
    std::string wide = greyPng(std::vector<std::uint16_t>(2 * 2, 0), 2, 2, 8);
    wide.replace(16, 4, bigEndian32(9000));
    dir.write("wide.png", wide);
    expectRefused(heightfieldScene(R"({"png": "wide.png", "size": [1, 1], "height": [0, 1]})", dir.path.string()),
                  {"9000x2", "SceneLimits::max_texture_side"});
    std::string cut = greyPng(std::vector<std::uint16_t>(4 * 4, 7), 4, 4, 8);
    dir.write("cut.png", cut.substr(0, 45));
    expectRefused(heightfieldScene(R"({"png": "cut.png", "size": [1, 1], "height": [0, 1]})", dir.path.string()),
                  {"meshes.dem.heightfield.png", "not a readable image"});
}

TEST_CASE("synvis run refuses a 1x1 heightfield with exit 2") {
    TempDir dir;
    const std::string scene = dir.write("dem.json", R"({"synvis_scene": 1,
        "meshes": {"dem": {"heightfield": {"png": ")" + (kHeightfieldDir / "tiny16.png").string() +
                                                        R"(", "size": [1, 1], "height": [0, 1]}}},
        "materials": {"soil": {}}, "objects": [{"name": "ground", "mesh": "dem", "material": "soil"}],
        "observers": [{"eye": [0, 5, -20], "look_at": [0, 0, 0]}]})");
    const testing::CliRun run = testing::runCli("run " + testing::shellQuoted(scene) + " --json");
    CHECK(run.exit_code == 2);
    CHECK(contains(run.err, "meshes.dem.heightfield.png: expected a loadable heightfield PNG"));
    CHECK(contains(run.err, "the heightfield image is 1x1; expected at least 2x2 samples"));
}

TEST_SUITE_END();

// --- counts ---------------------------------------------------------------------------------------

namespace {

// A ridge across x at z = 0, 8 m high at its middle and a little higher to the right, flat beyond |z| = 8.
Grid crestGrid(int bits) {
    Grid g;
    g.width = g.height = 33;
    g.max_value = bits == 16 ? 65535 : 255;
    g.sx = g.sz = 40;
    g.lo = 0;
    g.hi = 8;
    for (int j = 0; j < 33; ++j)
        for (int i = 0; i < 33; ++i) {
            const double z = -20 + j * 40.0 / 32;
            const double shape = std::max(0.0, 1.0 - std::abs(z) / 8.0) * (0.8 + 0.2 * i / 32.0);
            g.samples.push_back(std::uint16_t(std::floor(shape * g.max_value + 0.5)));
        }
    return g;
}

std::string objOf(const Grid& g) {
    std::string obj;
    char line[160];
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i) {
            const glm::dvec3 p = g.p(i, j), n = g.normal(i, j);
            std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\nvn %.9g %.9g %.9g\n", p.x, p.y, p.z, n.x, n.y, n.z);
            obj += line;
        }
    auto index = [&](int i, int j) { return std::to_string(j * g.width + i + 1); };
    auto corner = [&](int i, int j) { return index(i, j) + "//" + index(i, j); };
    for (int j = 0; j + 1 < g.height; ++j)
        for (int i = 0; i + 1 < g.width; ++i) {
            obj += "f " + corner(i, j) + " " + corner(i, j + 1) + " " + corner(i + 1, j) + "\n";
            obj += "f " + corner(i + 1, j) + " " + corner(i, j + 1) + " " + corner(i + 1, j + 1) + "\n";
        }
    return obj;
}

std::string crestScene(const std::string& ground_mesh) {
    return R"({"synvis_scene": 1,
      "meshes": {"ground": )" + ground_mesh + R"(, "box": {"box": [2, 2, 2]}, "big": {"box": [4, 4, 4]}},
      "materials": {"soil": {"color": [0.45, 0.35, 0.2]}, "paint": {"color": [0.9, 0.1, 0.1]}, "blue": {"color": [0.1, 0.2, 0.9]}},
      "objects": [
        {"name": "ground", "mesh": "ground", "material": "soil", "target": true},
        {"name": "front", "mesh": "box", "material": "paint", "target": true, "transform": {"translate": [0, 1, -12]}},
        {"name": "behind", "mesh": "big", "material": "blue", "target": true, "transform": {"translate": [6, 2, 12]}}],
      "observers": [{"eye": [0, 2, -25], "look_at": [0, 2, 0], "fov_y_deg": 50, "width": 96, "height": 96}]})";
}

const char* countingContext() {
#if SYNVIS_WITH_OSMESA
    return "osmesa";
#else
    return "egl";
#endif
}

}  // namespace

TEST_SUITE_BEGIN("heightfield-gl");

TEST_CASE("a heightfield counts as the same surface written as an OBJ, on every algorithm; behind its crest, hidden") {
    SKIP_WITHOUT_GL();
    TempDir dir;
    std::vector<Scene> scenes;
    for (const int bits : {8, 16}) {
        const Grid g = crestGrid(bits);
        const std::string png = "crest" + std::to_string(bits) + ".png";
        dir.write(png, greyPng(g.samples, g.width, g.height, bits));
        auto scene = parseSceneJson(crestScene(R"({"heightfield": {"png": ")" + png + R"(", "size": [40, 40], "height": [0, 8]}})"),
                                    dir.path.string(), png + ".json");
        REQUIRE_MESSAGE(scene.ok(), scene.error().message);
        scenes.push_back(std::move(*scene));
    }
    dir.write("crest.obj", objOf(crestGrid(8)));
    auto obj = parseSceneJson(crestScene(R"({"obj": "crest.obj"})"), dir.path.string(), "crest-obj.json");
    REQUIRE_MESSAGE(obj.ok(), obj.error().message);

    for (const std::string& backend : testing::backendsUnderTest()) {
        if (!testing::runsOn(backend, countingContext())) continue;
        std::unique_ptr<Session> session = testing::requireSession(countingContext(), backend, 96, 96);
        for (Algorithm algorithm : allAlgorithms()) {
            std::vector<std::map<std::string, TargetResult>> counts;
            for (const Scene* scene : {&scenes[0], &scenes[1], &*obj}) {
                REQUIRE(session->setScene(*scene).ok());
                const Result<QueryResult> result = session->evaluate(scene->observers[0], algorithm);
                REQUIRE_MESSAGE(result.ok(), result.error().message);
                counts.emplace_back();
                for (const TargetResult& t : result->targets) counts.back()[t.name] = t;
            }
            for (const char* name : {"ground", "front", "behind"}) {
                for (std::size_t s = 0; s < 2; ++s) {
                    const TargetResult &a = counts[s].at(name), &b = counts[2].at(name);
                    INFO(backend, " / ", std::string(algorithmName(algorithm)), " / ", name, " (", s ? 16 : 8, "-bit): ", a.total, " ",
                         a.visible, " ", a.hazy, " against the OBJ's ", b.total, " ", b.visible, " ", b.hazy);
                    // The OBJ's vertices went through "%.9g" text and the OBJ parser: equal on llvmpipe,
                    // one sample of slack for an edge pixel centre that rounds the other way elsewhere.
                    auto close = [](std::uint64_t x, std::uint64_t y) { return (x > y ? x - y : y - x) <= 1; };
                    CHECK(close(a.total, b.total));
                    CHECK(close(a.visible, b.visible));
                    CHECK(close(a.hazy, b.hazy));
                }
            }
            INFO(backend, " / ", std::string(algorithmName(algorithm)));
            const TargetResult &front = counts[0].at("front"), &behind = counts[0].at("behind");
            CHECK(front.total > 50);
            CHECK(front.visible + front.hazy > front.total * 9 / 10);
            CHECK(behind.total > 50);
            CHECK(behind.visible + behind.hazy == 0);
            CHECK(counts[0].at("ground").visible > 1000);
        }
    }
}

TEST_SUITE_END();
