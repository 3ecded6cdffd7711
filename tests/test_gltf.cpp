// glTF 2.0 in the scene file: "imports" (a glTF scene's node tree as objects) and the "gltf" mesh
// kind, against truths computed here from the numbers tests/data/make_test_assets.py wrote into
// tests/data/gltf/ (restated by hand below, transforms composed with glm); hostile files refused
// with BadInput naming the file and what is wrong. The gl suite counts targets from a glTF scene
// against the same scene written with the scene file's own boxes, quads and OBJ files.
#include <doctest/doctest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <sys/resource.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include <synvis/scene_file.hpp>
#include <synvis/session.hpp>

#include "core/scene/gltf_reader.hpp"
#include "core/scene/gltf_uri.hpp"
#include "core/scene/input_limits.hpp"
#include "tests/support/every_combination.hpp"
#include "tests/support/gl_skips.hpp"
#include "tests/support/gl_test_fixtures.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace synvis;

namespace {

const fs::path kGltfDir = fs::path(SYNVIS_SOURCE_DIR) / "tests" / "data" / "gltf";
constexpr double kPi = 3.14159265358979323846;

struct TempDir {
    fs::path path;
    TempDir() {
        std::random_device random;
        path = fs::temp_directory_path() / ("synvis-gltf-test-" + std::to_string(random()) + "-" + std::to_string(random()));
        fs::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    std::string write(const std::string& name, const std::string& bytes) const {
        const fs::path file = path / name;
        fs::create_directories(file.parent_path());
        std::ofstream(file, std::ios::binary) << bytes;
        return file.string();
    }
};

std::string readBytes(const fs::path& path) {
    std::ifstream file(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << file.rdbuf();
    return bytes.str();
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

const char* kObserver = R"([{"eye": [0, 0, -10], "look_at": [0, 0, 0], "width": 96, "height": 96, "fov_y_deg": 40}])";

// A scene of one import (and whatever `extra` adds at the top level), read from `dir`.
Result<Scene> importScene(const json& import, const std::string& dir, const std::string& extra = "",
                          const SceneLimits& limits = {}) {
    const std::string text = R"({"synvis_scene": 1, "imports": [)" + import.dump() + "]" + extra +
                             R"(, "observers": )" + kObserver + "}";
    return parseSceneJson(text, dir, "import.json", limits);
}

const Object* findObject(const Scene& scene, const std::string& name) {
    for (const Object& o : scene.objects)
        if (o.name == name) return &o;
    return nullptr;
}

using Triangle = std::array<glm::dvec3, 3>;

std::vector<Triangle> worldTriangles(const Scene& scene, const Object& object) {
    const MeshData& mesh = scene.meshes[std::size_t(object.mesh)];
    std::vector<Triangle> out;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        Triangle tri;
        for (int k = 0; k < 3; ++k)
            tri[std::size_t(k)] = glm::dvec3(object.model * glm::dvec4(glm::dvec3(mesh.positions[mesh.indices[t + std::size_t(k)]]), 1.0));
        out.push_back(tri);
    }
    return out;
}

std::vector<Triangle> transformed(const std::vector<Triangle>& local, const glm::dmat4& m) {
    std::vector<Triangle> out;
    for (const Triangle& t : local) {
        Triangle w;
        for (int k = 0; k < 3; ++k) w[std::size_t(k)] = glm::dvec3(m * glm::dvec4(t[std::size_t(k)], 1.0));
        out.push_back(w);
    }
    return out;
}

bool near(const glm::dvec3& a, const glm::dvec3& b, double eps) { return glm::length(a - b) <= eps; }

// Every expected triangle has an actual one with the same corners in the same cyclic order (the
// same winding), and no actual triangle is left over.
void checkSameTriangles(const std::vector<Triangle>& actual, const std::vector<Triangle>& expected, double eps = 1e-9) {
    REQUIRE(actual.size() == expected.size());
    std::vector<bool> used(actual.size(), false);
    for (const Triangle& e : expected) {
        bool found = false;
        for (std::size_t a = 0; a < actual.size() && !found; ++a) {
            if (used[a]) continue;
            for (int shift = 0; shift < 3 && !found; ++shift) {
                bool same = true;
                for (int k = 0; k < 3; ++k)
                    same = same && near(actual[a][std::size_t((k + shift) % 3)], e[std::size_t(k)], eps);
                if (same) used[a] = found = true;
            }
        }
        INFO("expected triangle (", e[0].x, ", ", e[0].y, ", ", e[0].z, ") (", e[1].x, ", ", e[1].y, ", ", e[1].z, ") (",
             e[2].x, ", ", e[2].y, ", ", e[2].z, ")");
        CHECK(found);
    }
}

// The unit cube as tests/data/make_test_assets.py writes it: per face (normal, u, v), corners
// (-1,-1) (1,-1) (1,1) (-1,1) in (u, v), two triangles (0, 1, 2) and (0, 2, 3).
std::vector<Triangle> cubeTriangles() {
    const int faces[6][3][3] = {{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                                {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                                {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}}};
    std::vector<Triangle> out;
    for (const auto& f : faces) {
        const glm::dvec3 n(f[0][0], f[0][1], f[0][2]), u(f[1][0], f[1][1], f[1][2]), v(f[2][0], f[2][1], f[2][2]);
        const glm::dvec3 c[4] = {0.5 * (n - u - v), 0.5 * (n + u - v), 0.5 * (n + u + v), 0.5 * (n - u + v)};
        out.push_back({c[0], c[1], c[2]});
        out.push_back({c[0], c[2], c[3]});
    }
    return out;
}

// The "strips" mesh: a strip over s0..s3 and a fan over f0..f4, in glTF's triangle orders.
std::vector<Triangle> stripTriangles() {
    const glm::dvec3 s[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    const glm::dvec3 f[5] = {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1.5, 1}, {-1, 1, 1}};
    return {{s[0], s[1], s[2]}, {s[1], s[3], s[2]}, {f[1], f[2], f[0]}, {f[2], f[3], f[0]}, {f[3], f[4], f[0]}};
}

glm::dmat4 T(double x, double y, double z) { return glm::translate(glm::dmat4(1.0), glm::dvec3(x, y, z)); }
glm::dmat4 R(double degrees, glm::dvec3 axis) { return glm::rotate(glm::dmat4(1.0), degrees * kPi / 180.0, glm::normalize(axis)); }
glm::dmat4 S(double x, double y, double z) { return glm::scale(glm::dmat4(1.0), glm::dvec3(x, y, z)); }

// nested.gltf's mesh nodes by their object names, each node chain composed by hand (parent * child,
// T * R * S; "patrol" is the matrix T(0, 3, 0) * Rx(90) * S(1, 1, 1.5)), without the import's transform.
std::map<std::string, glm::dmat4> nestedWorlds() {
    const glm::dmat4 street = T(10, 0, -5) * R(30, {0, 1, 0}) * S(2, 2, 2);
    const glm::dmat4 patrol = street * T(0, 3, 0) * R(90, {1, 0, 0}) * S(1, 1, 1.5);
    return {{"runner", street * T(1, 0.5, 0) * S(1, 2, 0.5)},
            {"street/patrol/post", patrol * T(-1, 0, 0) * R(45, {0, 0, 1})},
            {"street/patrol/node4", patrol * T(1, 0, 0) * R(40, {1, 1, 1}) * S(0.5, 0.5, 0.5)},
            {"street/post", street * T(0, 0, 2)},
            {"lamp", T(-2, 1, 0) * R(-20, {1, 0, 0})}};
}

void expectRefused(const Result<Scene>& scene, const std::vector<std::string>& parts) {
    REQUIRE_FALSE(scene.ok());
    CHECK(scene.error().kind == ErrorKind::BadInput);
    for (const std::string& part : parts) {
        INFO("message: ", scene.error().message);
        CHECK(contains(scene.error().message, part));
    }
}

// A copy of nested.gltf (JSON edited by `edit`) and of nested.bin (bytes edited by `edit_bin`) in a
// scratch folder, imported by a scene file there; the load must be refused within 2 s.
struct Tampered {
    TempDir dir;
    json gltf = json::parse(readBytes(kGltfDir / "nested.gltf"));
    std::string bin = readBytes(kGltfDir / "nested.bin");

    // The byte offset in nested.bin of an accessor's first element.
    std::size_t offsetOf(const json& accessor_index) const {
        const json& accessor = gltf["accessors"][accessor_index.get<std::size_t>()];
        const json& view = gltf["bufferViews"][accessor["bufferView"].get<std::size_t>()];
        return view.value("byteOffset", std::size_t(0)) + accessor.value("byteOffset", std::size_t(0));
    }

    Result<Scene> load(const SceneLimits& limits = {}) {
        dir.write("nested.bin", bin);
        dir.write("sub/t.gltf", gltf.dump());
        const std::string scene = dir.write("sub/scene.json", R"({"synvis_scene": 1, "imports": [{"gltf": "t.gltf"}],
            "observers": [{"eye": [0, 0, -10], "look_at": [0, 0, 0]}]})");
        fs::copy_file(dir.path / "nested.bin", dir.path / "sub" / "nested.bin");
        const auto started = std::chrono::steady_clock::now();
        Result<Scene> loaded = loadSceneFile(scene, limits);
        CHECK(std::chrono::steady_clock::now() - started < std::chrono::seconds(2));
        return loaded;
    }
};

long peakResidentMiB() {
    rusage usage{};
    ::getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss / 1024;  // KiB on Linux
}

}  // namespace

TEST_SUITE_BEGIN("gltf");

TEST_CASE("an imported node tree's world-space triangles are the node chains composed by hand") {
    const json import = {{"gltf", "nested.gltf"},
                         {"transform", {{"translate", {1, 2, 3}}, {"rotate_deg", {0, 90, 0}}}}};
    const Result<Scene> scene = importScene(import, kGltfDir.string());
    REQUIRE_MESSAGE(scene.ok(), scene.error().message);
    // Depth first in file order; repeated names ("post") and a nameless node become paths.
    std::vector<std::string> names;
    for (const Object& o : scene->objects) names.push_back(o.name);
    CHECK(names == std::vector<std::string>{"runner", "street/patrol/post", "street/patrol/node4", "street/post", "lamp"});
    const glm::dmat4 placed = T(1, 2, 3) * R(90, {0, 1, 0});
    for (const auto& [name, world] : nestedWorlds()) {
        const auto& name_named = name;  // clang 14: INFO's lambda cannot capture a structured binding
        INFO(name_named);
        const Object* object = findObject(*scene, name);
        REQUIRE(object != nullptr);
        CHECK_FALSE(object->target);
        const std::vector<Triangle> local = name == "street/post" ? stripTriangles() : cubeTriangles();
        checkSameTriangles(worldTriangles(*scene, *object), transformed(local, placed * world));
    }
    // The cube's normals are the file's (its face normals); the strips' are computed, +z.
    const MeshData& cube = scene->meshes[std::size_t(findObject(*scene, "runner")->mesh)];
    REQUIRE(cube.normals.size() == 24);
    for (std::size_t v = 0; v < 24; ++v) {
        const glm::vec3 p = cube.positions[v], n = cube.normals[v];
        CHECK(glm::length(n) == doctest::Approx(1.0));
        CHECK(glm::dot(p, n) == doctest::Approx(0.5));  // a face normal points out of its face
    }
    const MeshData& strips = scene->meshes[std::size_t(findObject(*scene, "street/post")->mesh)];
    REQUIRE(strips.normals.size() == strips.positions.size());
    for (const glm::vec3& n : strips.normals) CHECK(glm::length(n - glm::vec3(0, 0, 1)) < 1e-6f);
    CHECK(strips.uvs.empty());
    // The glTF's material: baseColorFactor.
    const Material& red = scene->materials[std::size_t(findObject(*scene, "runner")->material)];
    CHECK(red.color.r == doctest::Approx(0.8));
    CHECK(red.color.g == doctest::Approx(0.2));
    CHECK(red.alpha == 1.0f);
    CHECK(red.texture == -1);
}

TEST_CASE("a .glb and a data: URI buffer give exactly what their .gltf twin gives") {
    const Result<Scene> text = importScene({{"gltf", "nested.gltf"}}, kGltfDir.string());
    REQUIRE_MESSAGE(text.ok(), text.error().message);
    for (const char* twin : {"nested.glb", "nested-embedded.gltf"}) {
        INFO(twin);
        const Result<Scene> other = importScene({{"gltf", twin}}, kGltfDir.string());
        REQUIRE_MESSAGE(other.ok(), other.error().message);
        REQUIRE(other->objects.size() == text->objects.size());
        for (std::size_t i = 0; i < text->objects.size(); ++i) {
            const Object &a = text->objects[i], &b = other->objects[i];
            CHECK(a.name == b.name);
            CHECK(a.model == b.model);
            const MeshData &ma = text->meshes[std::size_t(a.mesh)], &mb = other->meshes[std::size_t(b.mesh)];
            CHECK(ma.positions == mb.positions);
            CHECK(ma.normals == mb.normals);
            CHECK(ma.indices == mb.indices);
        }
    }
    // The materials file: its image from a file beside it, or from the .glb's BIN chunk.
    const Result<Scene> a = importScene({{"gltf", "materials.gltf"}}, kGltfDir.string());
    const Result<Scene> b = importScene({{"gltf", "materials.glb"}}, kGltfDir.string());
    REQUIRE_MESSAGE(a.ok(), a.error().message);
    REQUIRE_MESSAGE(b.ok(), b.error().message);
    REQUIRE(a->images.size() == 1);
    REQUIRE(b->images.size() == 1);
    CHECK(a->images[0].rgba == b->images[0].rgba);
}

TEST_CASE("glTF materials: BLEND is translucent, MASK a cut-out, a texture's v flipped, two materials two objects") {
    const Result<Scene> scene =
        importScene({{"gltf", "materials.gltf"}, {"targets", {"signpost", "peek_*"}}}, kGltfDir.string());
    REQUIRE_MESSAGE(scene.ok(), scene.error().message);
    const Object* window = findObject(*scene, "window");
    REQUIRE(window != nullptr);
    const Material& glass = scene->materials[std::size_t(window->material)];
    CHECK(glass.alpha == doctest::Approx(0.4));
    CHECK(glass.color.b == doctest::Approx(1.0));
    CHECK(glass.alpha_cutoff == 0.0f);

    const Object* net = findObject(*scene, "net");
    REQUIRE(net != nullptr);
    const Material& mask = scene->materials[std::size_t(net->material)];
    CHECK(mask.alpha == 1.0f);
    CHECK(mask.alpha_cutoff == doctest::Approx(0.5));
    REQUIRE(mask.texture >= 0);
    const Image& image = scene->images[std::size_t(mask.texture)];
    CHECK(image.width == 8);
    CHECK(image.rgba[3] == 0);                  // row 0, the top: cut away
    CHECK(image.rgba[7 * 8 * 4 + 3] == 255);    // row 7, the bottom: kept
    // glTF's uv (0, 0) is the image's top left; synvis's v = 0 is the bottom row: the quad's top
    // corners, at y = +1, get v = 1 (the image's first row).
    const MeshData& quad = scene->meshes[std::size_t(net->mesh)];
    REQUIRE(quad.uvs.size() == quad.positions.size());
    for (std::size_t v = 0; v < quad.positions.size(); ++v) {
        CHECK(quad.uvs[v].y == doctest::Approx(quad.positions[v].y > 0 ? 1.0 : 0.0));
        CHECK(quad.uvs[v].x == doctest::Approx(quad.positions[v].x > 0 ? 1.0 : 0.0));
    }

    // A mesh of two materials: one object per material, "#0" and "#1"; the node's name marks both.
    const Object* olive = findObject(*scene, "signpost#0");
    const Object* red = findObject(*scene, "signpost#1");
    REQUIRE(olive != nullptr);
    REQUIRE(red != nullptr);
    CHECK(olive->target);
    CHECK(red->target);
    CHECK(scene->materials[std::size_t(red->material)].color.r == doctest::Approx(0.8));
    CHECK(findObject(*scene, "peek_top")->target);
    CHECK(findObject(*scene, "peek_bottom")->target);
    CHECK_FALSE(findObject(*scene, "window")->target);
}

TEST_CASE("import targets are names, paths or patterns; one that matches nothing, or a name taken, is bad input") {
    const Result<Scene> scene =
        importScene({{"gltf", "nested.glb"}, {"targets", {"runner", "patrol/*", "l?mp"}}}, kGltfDir.string());
    REQUIRE_MESSAGE(scene.ok(), scene.error().message);
    std::map<std::string, bool> targets;
    for (const Object& o : scene->objects) targets[o.name] = o.target;
    CHECK(targets == std::map<std::string, bool>{{"runner", true},
                                                 {"street/patrol/post", true},
                                                 {"street/patrol/node4", true},
                                                 {"street/post", false},
                                                 {"lamp", true}});
    CHECK(globMatch("street/*/post", "street/patrol/post"));
    CHECK(globMatch("*", ""));
    CHECK_FALSE(globMatch("post", "street/post"));
    CHECK(pathMatches("post", "street/post"));
    CHECK_FALSE(pathMatches("ost", "street/post"));

    expectRefused(importScene({{"gltf", "nested.glb"}, {"targets", {"runner", "patrol/nobody*"}}}, kGltfDir.string()),
                  {"import.json: imports[0].targets[1]", "\"patrol/nobody*\" matches no object", "nested.glb",
                   "street/patrol/node4"});
    // An object of the scene file already called "lamp".
    expectRefused(importScene({{"gltf", "nested.glb"}}, kGltfDir.string(),
                              R"(, "meshes": {"b": {"box": [1, 1, 1]}}, "materials": {"m": {}},
                                 "objects": [{"name": "lamp", "mesh": "b", "material": "m"}])"),
                  {"import.json: imports[0].gltf", "\"lamp\"", "objects[0]"});
    // The same file imported twice: its names collide with the first import's.
    const std::string twice = R"({"synvis_scene": 1, "imports": [{"gltf": "nested.glb"}, {"gltf": "nested.gltf"}],
        "observers": [{"eye": [0, 0, -10], "look_at": [0, 0, 0]}]})";
    expectRefused(parseSceneJson(twice, kGltfDir.string(), "twice.json"), {"twice.json: imports[1].gltf", "\"runner\"", "imports[0]"});
    expectRefused(importScene({{"gltf", "nested.glb"}, {"scale", 2}}, kGltfDir.string()), {"imports[0].scale", "unknown key"});
    expectRefused(importScene({{"gltf", "nested.glb"}, {"targets", {""}}}, kGltfDir.string()), {"imports[0].targets[0]"});
    expectRefused(importScene({{"transform", json::object()}}, kGltfDir.string()), {"imports[0].gltf", "missing"});
}

TEST_CASE("a \"gltf\" mesh: one glTF mesh by name or index, its strips and fans made triangles") {
    auto meshScene = [&](const std::string& mesh_spec) {
        return parseSceneJson(R"({"synvis_scene": 1, "meshes": {"m": )" + mesh_spec + R"(}, "materials": {"grey": {}},
            "objects": [{"name": "thing", "mesh": "m", "material": "grey", "target": true}],
            "observers": [{"eye": [0, 0, -10], "look_at": [0, 0, 0]}]})",
                              kGltfDir.string(), "mesh.json");
    };
    const Result<Scene> by_name = meshScene(R"({"gltf": "nested.glb", "mesh": "strips"})");
    REQUIRE_MESSAGE(by_name.ok(), by_name.error().message);
    REQUIRE(by_name->objects.size() == 1);
    // In the mesh's own coordinates: no node transform.
    checkSameTriangles(worldTriangles(*by_name, by_name->objects[0]), stripTriangles());
    const Result<Scene> by_index = meshScene(R"({"gltf": "nested.gltf", "mesh": 1})");
    REQUIRE_MESSAGE(by_index.ok(), by_index.error().message);
    CHECK(by_index->meshes[0].positions == by_name->meshes[0].positions);
    CHECK(by_index->meshes[0].indices == by_name->meshes[0].indices);
    const Result<Scene> cube = meshScene(R"({"gltf": "materials.gltf", "mesh": "box"})");
    REQUIRE_MESSAGE(cube.ok(), cube.error().message);
    checkSameTriangles(worldTriangles(*cube, cube->objects[0]), cubeTriangles());

    expectRefused(meshScene(R"({"gltf": "nested.glb"})"), {"mesh.json: meshes.m:", "expected \"mesh\"", "2 meshes"});
    expectRefused(meshScene(R"({"gltf": "nested.glb", "mesh": "tree"})"),
                  {"mesh.json: meshes.m.mesh", "\"cube\", \"strips\"", "got \"tree\""});
    expectRefused(meshScene(R"({"gltf": "nested.glb", "mesh": 2})"), {"meshes.m.mesh", "(0 to 1)"});
    expectRefused(meshScene(R"({"gltf": "nested.glb", "mesh": -1})"), {"meshes.m.mesh"});
    expectRefused(meshScene(R"({"obj": "x.obj", "mesh": "cube"})"), {"meshes.m.mesh", "goes with \"gltf\""});
    expectRefused(meshScene(R"({"gltf": "absent.glb"})"), {"meshes.m.gltf", "expected a loadable glTF file", "not found"});
    expectRefused(meshScene(R"({"gltf": "nested.glb", "box": [1, 1, 1]})"), {"meshes.m:", "exactly one of"});
}

TEST_CASE("glTF URIs stay inside the glTF file's folder") {
    for (const auto& [uri, why] : std::vector<std::pair<std::string, std::string>>{
             {"../nested.bin", "outside the glTF file's folder"},
             {"%2e%2e/nested.bin", "outside the glTF file's folder"},
             {"a/../../nested.bin", "outside the glTF file's folder"},
             {"/etc/passwd", "absolute path"},
             {"%2Fetc/passwd", "absolute path"},
             {"file:///etc/passwd", "scheme"},
             {"C:/x.bin", "scheme"},
             {"..\\nested.bin", "backslash"},
             {"x%zz.bin", "percent escape"}}) {
        const auto& uri_named = uri;  // clang 14: INFO's lambda cannot capture a structured binding
        INFO(uri_named);
        Tampered t;
        t.gltf["buffers"][0]["uri"] = uri;
        expectRefused(t.load(), {"imports[0].gltf", "t.gltf: buffers[0].uri", why});
    }
    CHECK(gltfRelativePath("textures/a%20b.png").ok());
    CHECK(*gltfRelativePath("textures/a%20b.png") == "textures/a b.png");
    // An image's URI likewise (materials.gltf's mask.png, one folder down).
    TempDir dir;
    json materials = json::parse(readBytes(kGltfDir / "materials.gltf"));
    materials["images"][0]["uri"] = "../mask.png";
    dir.write("mask.png", readBytes(kGltfDir / "mask.png"));
    dir.write("sub/materials.bin", readBytes(kGltfDir / "materials.bin"));
    dir.write("sub/m.gltf", materials.dump());
    expectRefused(importScene({{"gltf", "sub/m.gltf"}}, dir.path.string()), {"m.gltf: images[0].uri", "outside"});
}

TEST_CASE("byte ranges are checked against the real data before anything is read") {
    SUBCASE("byteLength larger than the file") {
        Tampered t;
        t.gltf["buffers"][0]["byteLength"] = 100000;
        expectRefused(t.load(), {"t.gltf: buffers[0].byteLength", "100000 bytes, more than the " +
                                                                      std::to_string(t.bin.size()) + " bytes of"});
    }
    SUBCASE("an accessor's count past its buffer view") {
        Tampered t;
        const std::size_t index = t.gltf["meshes"][1]["primitives"][0]["attributes"]["POSITION"].get<std::size_t>();
        t.gltf["accessors"][index]["count"] = 1000000;
        expectRefused(t.load(), {"t.gltf: accessors[" + std::to_string(index) + "]", "1000000 elements",
                                 "past the end of bufferViews"});
    }
    SUBCASE("a count as large as JSON holds") {
        Tampered t;
        const std::size_t index = t.gltf["meshes"][0]["primitives"][0]["indices"].get<std::size_t>();
        t.gltf["accessors"][index]["count"] = 9007199254740992ull;
        expectRefused(t.load(), {"accessors[" + std::to_string(index) + "]", "past the end of bufferViews"});
    }
    SUBCASE("a buffer view past its buffer") {
        Tampered t;
        t.gltf["bufferViews"][0]["byteOffset"] = 740;  // 48 bytes from 740: past the 764 of nested.bin
        expectRefused(t.load(), {"t.gltf: bufferViews[0]", "reach past the end of buffers[0]"});
    }
    SUBCASE("a stride shorter than an element") {
        Tampered t;
        t.gltf["bufferViews"][0]["byteStride"] = 8;
        expectRefused(t.load(), {"bufferViews[0].byteStride", "less than the 12"});
    }
    SUBCASE("an index past the primitive's vertices") {
        Tampered t;
        const json& fan = t.gltf["meshes"][1]["primitives"][1];
        t.bin[t.offsetOf(fan["indices"]) + 2] = char(200);
        expectRefused(t.load(), {"t.gltf: meshes[1].primitives[1].indices", "index 200", "past the primitive's 5 vertices"});
    }
    SUBCASE("a position that is not a number") {
        Tampered t;
        const float nan = std::nanf("");
        std::memcpy(&t.bin[t.offsetOf(t.gltf["meshes"][1]["primitives"][0]["attributes"]["POSITION"]) + 4], &nan, 4);
        expectRefused(t.load(), {"meshes[1].primitives[0].attributes.POSITION", "position 0 is not finite"});
    }
    SUBCASE("component types and accessor types") {
        Tampered t;
        const std::size_t position = t.gltf["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<std::size_t>();
        t.gltf["accessors"][position]["componentType"] = 5123;
        expectRefused(t.load(), {"meshes[0].primitives[0].attributes.POSITION", "expected a VEC3 of 5126 (FLOAT)",
                                 "UNSIGNED_SHORT"});
        Tampered u;
        u.gltf["accessors"][position]["componentType"] = 5124;
        expectRefused(u.load(), {"accessors[" + std::to_string(position) + "].componentType", "got 5124"});
        Tampered v;
        v.gltf["accessors"][position]["type"] = "MAT4";
        expectRefused(v.load(), {"accessors[" + std::to_string(position) + "].type", "no matrices"});
        Tampered w;
        w.gltf["accessors"][position]["sparse"] = json::object();
        expectRefused(w.load(), {"sparse accessors are not supported"});
    }
    SUBCASE("a GLB buffer larger than its BIN chunk") {
        TempDir dir;
        std::string glb = readBytes(kGltfDir / "nested.glb");
        const std::uint32_t json_length = std::uint32_t(std::uint8_t(glb[12])) | (std::uint32_t(std::uint8_t(glb[13])) << 8);
        json document = json::parse(glb.substr(20, json_length));
        document["buffers"][0]["byteLength"] = 5000;
        std::string text = document.dump();
        text.resize((text.size() + 3) / 4 * 4, ' ');
        const std::string bin = glb.substr(20 + json_length);
        std::string rebuilt = "glTF" + std::string("\x02\0\0\0", 4) + std::string(4, '\0');
        auto put32 = [](std::string& s, std::size_t at, std::uint32_t v) {
            for (int k = 0; k < 4; ++k) s[at + std::size_t(k)] = char((v >> (8 * k)) & 0xFF);
        };
        std::string chunk_header(8, '\0');
        put32(chunk_header, 0, std::uint32_t(text.size()));
        chunk_header.replace(4, 4, "JSON");
        rebuilt += chunk_header + text + bin;
        put32(rebuilt, 8, std::uint32_t(rebuilt.size()));
        dir.write("big.glb", rebuilt);
        expectRefused(importScene({{"gltf", "big.glb"}}, dir.path.string()),
                      {"big.glb: buffers[0].byteLength", "5000 bytes, more than the GLB's BIN chunk"});
    }
}

TEST_CASE("modes other than triangles, strips and fans, and extensions the file requires, are refused") {
    for (const auto& [mode, name] : std::vector<std::pair<int, std::string>>{{0, "points"}, {1, "lines"}, {2, "line loop"}, {3, "line strip"}}) {
        Tampered t;
        t.gltf["meshes"][1]["primitives"][0]["mode"] = mode;
        expectRefused(t.load(), {"t.gltf: meshes[1].primitives[0].mode", "got " + std::to_string(mode) + " (" + name + ")"});
    }
    Tampered seven;
    seven.gltf["meshes"][1]["primitives"][0]["mode"] = 7;
    expectRefused(seven.load(), {"meshes[1].primitives[0].mode", "got 7"});
    Tampered draco;
    draco.gltf["extensionsUsed"] = {"KHR_draco_mesh_compression"};
    draco.gltf["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    expectRefused(draco.load(), {"t.gltf: extensionsRequired[0]", "\"KHR_draco_mesh_compression\""});
    // Used but not required: read without it.
    Tampered used;
    used.gltf["extensionsUsed"] = {"KHR_materials_emissive_strength"};
    const Result<Scene> fine = used.load();
    CHECK_MESSAGE(fine.ok(), fine.error().message);
    Tampered old;
    old.gltf["asset"]["version"] = "1.0";
    expectRefused(old.load(), {"t.gltf: asset.version", "glTF 2.0"});
    Tampered three;
    three.gltf["meshes"][1]["primitives"][0]["mode"] = 4;  // the strip's 4 vertices: not a multiple of 3
    expectRefused(three.load(), {"meshes[1].primitives[0]", "4 vertices for triangles"});
}

TEST_CASE("node trees that are not trees, and transforms said twice, are refused") {
    Tampered cycle;
    cycle.gltf["nodes"][1]["children"] = {0};  // runner is street's child: street under runner closes a loop
    expectRefused(cycle.load(), {"t.gltf: nodes[1].children[0]", "nodes[0] is reached twice"});
    Tampered two_parents;
    two_parents.gltf["nodes"][6]["children"] = {1};
    expectRefused(two_parents.load(), {"nodes[1] is reached twice"});
    Tampered both;
    both.gltf["nodes"][2]["translation"] = {0, 1, 0};
    expectRefused(both.load(), {"t.gltf: nodes[2]", "not both"});
    Tampered zero_quaternion;
    zero_quaternion.gltf["nodes"][3]["rotation"] = {0, 0, 0, 0};
    expectRefused(zero_quaternion.load(), {"nodes[3].rotation"});
    Tampered flat;
    flat.gltf["nodes"][1]["scale"] = {1, 0, 1};
    expectRefused(flat.load(), {"nodes[1]", "singular"});
    Tampered no_scene;
    no_scene.gltf.erase("scene");
    no_scene.gltf.erase("scenes");
    expectRefused(no_scene.load(), {"t.gltf: scenes", "expected a scene to import"});
    Tampered bad_child;
    bad_child.gltf["nodes"][0]["children"] = {1, 99};
    expectRefused(bad_child.load(), {"nodes[0].children[1]", "an index into \"nodes\" (0 to 7)"});
}

TEST_CASE("malformed GLB headers and chunks are refused before their contents are read") {
    const std::string glb = readBytes(kGltfDir / "nested.glb");
    auto put32 = [](std::string s, std::size_t at, std::uint32_t v) {
        for (int k = 0; k < 4; ++k) s[at + std::size_t(k)] = char((v >> (8 * k)) & 0xFF);
        return s;
    };
    const std::uint32_t json_length = std::uint32_t(std::uint8_t(glb[12])) | (std::uint32_t(std::uint8_t(glb[13])) << 8);
    const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
        {glb.substr(0, 7), {"7 bytes, fewer than the 12 of a GLB header"}},
        {"GLTF" + glb.substr(4), {"does not start with the GLB magic"}},
        {put32(glb, 4, 1), {"version 1", "expected 2"}},
        {put32(glb, 8, 0x7FFFFFFF), {"the GLB header says the file has 2147483647 bytes, it has " + std::to_string(glb.size())}},
        {put32(glb, 12, 0x10000000), {"the GLB's JSON chunk claims 268435456 bytes, past the end of the file"}},
        {put32(glb, 16, 0x12345678), {"first chunk is not its JSON chunk"}},
        {put32(glb, 20 + json_length, 0x7FFFFF00), {"the GLB's BIN chunk claims", "past the end of the file"}},
    };
    for (const auto& [bytes, parts] : cases) {
        const auto& parts_named = parts;  // clang 14: INFO's lambda cannot capture a structured binding
        INFO(parts_named.front());
        TempDir dir;
        dir.write("bad.glb", bytes);
        std::vector<std::string> wanted = {"import.json: imports[0].gltf", "bad.glb"};
        wanted.insert(wanted.end(), parts.begin(), parts.end());
        expectRefused(importScene({{"gltf", "bad.glb"}}, dir.path.string()), wanted);
    }
}

TEST_CASE("a glTF that is not JSON, nests too deep or is no glTF 2.0 object is refused") {
    TempDir dir;
    dir.write("broken.gltf", R"({"asset": {"version": "2.0"}, "nodes": [)");
    expectRefused(importScene({{"gltf", "broken.gltf"}}, dir.path.string()),
                  {"import.json: imports[0].gltf", "broken.gltf: (document): expected valid JSON"});
    dir.write("deep.gltf", std::string(100000, '[') + std::string(100000, ']'));
    expectRefused(importScene({{"gltf", "deep.gltf"}}, dir.path.string()), {"deep.gltf: (document)", "100000 deep"});
    dir.write("array.gltf", "[1, 2]");
    expectRefused(importScene({{"gltf", "array.gltf"}}, dir.path.string()), {"array.gltf: (document): expected a glTF JSON object"});
    dir.write("nodes.gltf", R"({"asset": {"version": "2.0"}, "nodes": {"a": 1}})");
    expectRefused(importScene({{"gltf", "nodes.gltf"}}, dir.path.string()), {"nodes.gltf: nodes: expected an array"});
}

TEST_CASE("data: URIs: bounded before they are decoded, and their bytes checked") {
    Tampered short_data;
    short_data.gltf["buffers"][0]["uri"] = "data:application/octet-stream;base64,AAAA";
    expectRefused(short_data.load(), {"buffers[0].byteLength", "more than the 3 bytes its data: URI holds"});
    Tampered not_base64;
    not_base64.gltf["buffers"][0]["uri"] = "data:application/octet-stream,plain";
    expectRefused(not_base64.load(), {"buffers[0].uri", "not base64"});
    Tampered bad_character;
    json embedded = json::parse(readBytes(kGltfDir / "nested-embedded.gltf"));
    std::string uri = embedded["buffers"][0]["uri"];
    uri[uri.size() - 10] = '*';
    bad_character.gltf["buffers"][0] = embedded["buffers"][0];
    bad_character.gltf["buffers"][0]["uri"] = uri;
    expectRefused(bad_character.load(), {"buffers[0].uri", "not base64"});

    // Past kMaxDataUriBytes decoded (the scene's file limit raised so that the .gltf itself may
    // hold it): refused from the URI's length in one pass, before the JSON parser copies it.
    TempDir dir;
    const std::uint64_t characters = (kMaxDataUriBytes + (1u << 20)) / 3 * 4;
    const std::string prefix = "data:application/octet-stream;base64,";
    std::string text = R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 4, "uri": ")" + prefix;
    text.append(std::size_t(characters), 'A');
    text += R"("}]})";
    dir.write("huge.gltf", text);
    text.clear();
    text.shrink_to_fit();
    SceneLimits limits;
    limits.max_file_bytes = 256u << 20;
    const auto started = std::chrono::steady_clock::now();
    expectRefused(importScene({{"gltf", "huge.gltf"}}, dir.path.string(), "", limits),
                  {"huge.gltf: a data: URI of " + std::to_string(characters + prefix.size()) + " characters",
                   "over the limit of " + std::to_string(kMaxDataUriBytes)});
    CHECK(std::chrono::steady_clock::now() - started < std::chrono::seconds(2));
    CHECK(peakResidentMiB() < 400);
    // With the default limits the .gltf is refused by its size first.
    expectRefused(importScene({{"gltf", "huge.gltf"}}, dir.path.string()), {"SceneLimits::max_file_bytes"});
}

TEST_CASE("an import counts against the scene's triangle budget before it is built") {
    SceneLimits limits;
    limits.max_triangles = 16;  // nested.gltf: the cube's 12 (built once for its four nodes) and the strips' 5
    expectRefused(importScene({{"gltf", "nested.gltf"}}, kGltfDir.string(), "", limits),
                  {"import.json: imports[0]", "17 triangles", "SceneLimits::max_triangles"});
    limits.max_triangles = 17;
    CHECK(importScene({{"gltf", "nested.gltf"}}, kGltfDir.string(), "", limits).ok());
}

TEST_CASE("synvis run refuses a hostile glTF with exit 2 and the message") {
    Tampered t;
    t.gltf["meshes"][1]["primitives"][0]["mode"] = 1;
    REQUIRE_FALSE(t.load().ok());
    const testing::CliRun run = testing::runCli("run " + testing::shellQuoted((t.dir.path / "sub" / "scene.json").string()) + " --json");
    CHECK(run.exit_code == 2);
    CHECK(contains(run.err, "meshes[1].primitives[0].mode: expected 4 (triangles), 5 (triangle strip) or 6 (triangle fan), got 1 (lines)"));
    CHECK(run.out.empty());
}

TEST_SUITE_END();

// --- counts ---------------------------------------------------------------------------------------

namespace {

std::string objVertex(const glm::dvec3& p) {
    char line[128];
    std::snprintf(line, sizeof line, "%.9g %.9g %.9g", p.x, p.y, p.z);
    return line;
}

// The triangles as an OBJ file (one vertex per corner), with a normal for each given.
std::string objOf(const std::vector<Triangle>& triangles, const std::vector<glm::dvec3>& normals = {}) {
    std::string obj;
    for (const Triangle& t : triangles)
        for (const glm::dvec3& p : t) obj += "v " + objVertex(p) + "\n";
    for (const glm::dvec3& n : normals) obj += "vn " + objVertex(n) + "\n";
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        obj += "f";
        for (std::size_t k = 0; k < 3; ++k) {
            const std::size_t v = 3 * t + k + 1;
            obj += " " + std::to_string(v) + (normals.empty() ? "" : "//" + std::to_string(t + 1));
        }
        obj += "\n";
    }
    return obj;
}

struct Counts {
    std::uint64_t total = 0, visible = 0, hazy = 0;
};

std::map<std::string, Counts> countTargets(Session& session, const Scene& scene, Algorithm algorithm) {
    REQUIRE(session.setScene(scene).ok());
    const Result<QueryResult> result = session.evaluate(scene.observers[0], algorithm);
    REQUIRE_MESSAGE(result.ok(), result.error().message);
    std::map<std::string, Counts> out;
    for (const TargetResult& t : result->targets) out[t.name] = {t.total, t.visible, t.hazy};
    return out;
}

const char* countingContext() {
#if SYNVIS_WITH_OSMESA
    return "osmesa";
#else
    return "egl";
#endif
}

// Counts of every target in `a` and `b` on every back end and algorithm, equal within `tolerance`
// samples (edge pixels where the two scenes' vertices round differently in float).
void checkSameCounts(const Scene& a, const Scene& b, std::uint64_t tolerance,
                     const std::function<void(const std::string&, Algorithm, const std::map<std::string, Counts>&)>& also = {}) {
    for (const std::string& backend : testing::backendsUnderTest()) {
        if (!testing::runsOn(backend, countingContext())) continue;
        std::unique_ptr<Session> session = testing::requireSession(countingContext(), backend, 128, 128);
        for (Algorithm algorithm : allAlgorithms()) {
            const auto ca = countTargets(*session, a, algorithm), cb = countTargets(*session, b, algorithm);
            REQUIRE(ca.size() == cb.size());
            for (const auto& entry : ca) {  // named: clang 14's INFO cannot capture a structured binding
                const std::string& name = entry.first;
                const auto& counts = entry.second;
                INFO(backend, " / ", std::string(algorithmName(algorithm)), " / ", name, ": ", counts.total, " ", counts.visible, " ",
                     counts.hazy, " against ", cb.at(name).total, " ", cb.at(name).visible, " ", cb.at(name).hazy);
                REQUIRE(cb.count(name));
                CHECK(counts.total > 0);
                auto close = [&](std::uint64_t x, std::uint64_t y) { return (x > y ? x - y : y - x) <= tolerance; };
                CHECK(close(counts.total, cb.at(name).total));
                CHECK(close(counts.visible, cb.at(name).visible));
                CHECK(close(counts.hazy, cb.at(name).hazy));
            }
            if (also) also(backend, algorithm, ca);
        }
    }
}

// materials.gltf written with the scene file's own meshes: boxes, a quad, an OBJ quad with the
// net's uvs (v = 0 at the bottom, so the image's top row lies along the quad's top edge).
std::string materialsAsSceneFile(const std::string& dir) {
    const std::string net_obj = (fs::path(dir) / "net.obj").string();
    std::ofstream(net_obj) << "v -1 1 0\nv 1 1 0\nv 1 -1 0\nv -1 -1 0\n"
                              "vt 0 1\nvt 1 1\nvt 1 0\nvt 0 0\nvn 0 0 1\n"
                              "f 1/1/1 3/3/1 2/2/1\nf 1/1/1 4/4/1 3/3/1\n";
    const std::string mask = (kGltfDir / "mask.png").string();
    return R"({"synvis_scene": 1,
      "meshes": {"quad": {"quad": [2, 2]}, "net": {"obj": ")" + net_obj + R"("}, "box": {"box": [1, 1, 1]}},
      "materials": {"glass": {"color": [0.8, 0.9, 1.0], "alpha": 0.4},
                    "net": {"texture": ")" + mask + R"(", "alpha_cutoff": 0.5},
                    "olive": {"color": [0.3, 0.5, 0.2]}, "red": {"color": [0.8, 0.2, 0.1]}},
      "objects": [
        {"name": "window", "mesh": "quad", "material": "glass", "transform": {"translate": [-2, 0, -3], "scale": [1.5, 1.5, 1]}},
        {"name": "behind_glass", "mesh": "box", "material": "olive", "target": true, "transform": {"translate": [-2, 0, 0]}},
        {"name": "net", "mesh": "net", "material": "net", "transform": {"translate": [2, 0, -3], "scale": [1.5, 1.5, 1]}},
        {"name": "peek_top", "mesh": "box", "material": "olive", "target": true, "transform": {"translate": [2, 0.75, 0]}},
        {"name": "peek_bottom", "mesh": "box", "material": "olive", "target": true, "transform": {"translate": [2, -0.75, 0]}},
        {"name": "signpost#0", "mesh": "box", "material": "olive", "transform": {"translate": [0, 3, 4]}},
        {"name": "signpost#1", "mesh": "box", "material": "red", "transform": {"translate": [0, 4, 4]}}],
      "observers": )" + std::string(kObserver) + "}";
}

}  // namespace

TEST_SUITE_BEGIN("gltf-gl");

TEST_CASE("a glTF node tree counts as the same boxes and strips written as world-space OBJ files") {
    SKIP_WITHOUT_GL();
    TempDir dir;
    const std::string observer = R"([{"eye": [10, 3, -25], "look_at": [10, 3, -5], "fov_y_deg": 60, "width": 128, "height": 128}])";
    const Result<Scene> imported = parseSceneJson(R"({"synvis_scene": 1, "imports": [{"gltf": "nested.gltf", "targets": ["*"]}],
        "observers": )" + observer + "}", kGltfDir.string(), "nested.json");
    REQUIRE_MESSAGE(imported.ok(), imported.error().message);
    std::string meshes, objects;
    for (const auto& [name, world] : nestedWorlds()) {
        const bool strips = name == "street/post";
        const std::vector<Triangle> triangles = transformed(strips ? stripTriangles() : cubeTriangles(), world);
        std::vector<glm::dvec3> normals;
        if (!strips)  // the cube's face normals, through the inverse transpose
            for (const Triangle& t : cubeTriangles()) {
                const glm::dvec3 n = glm::normalize(glm::cross(t[1] - t[0], t[2] - t[0]));
                normals.push_back(glm::normalize(glm::transpose(glm::inverse(glm::dmat3(world))) * n));
            }
        std::string file = name;
        for (char& c : file)
            if (c == '/') c = '_';
        dir.write(file + ".obj", objOf(triangles, normals));
        meshes += std::string(meshes.empty() ? "" : ", ") + "\"" + file + "\": {\"obj\": \"" + file + ".obj\"}";
        // The strips have no material in the glTF: its default, white.
        objects += std::string(objects.empty() ? "" : ", ") + "{\"name\": \"" + name + "\", \"mesh\": \"" + file +
                   "\", \"material\": \"" + (strips ? "white" : "red") + "\", \"target\": true}";
    }
    const Result<Scene> written = parseSceneJson(R"({"synvis_scene": 1, "meshes": {)" + meshes +
                                                     R"(}, "materials": {"red": {"color": [0.8, 0.2, 0.1]}, "white": {"color": [1, 1, 1]}}, "objects": [)" +
                                                     objects + R"(], "observers": )" + observer + "}",
                                                 dir.path.string(), "written.json");
    REQUIRE_MESSAGE(written.ok(), written.error().message);
    // World-space vertices rounded to float once against the same through the model matrix: equal
    // on llvmpipe; one sample of slack for an edge pixel centre that rounds the other way elsewhere.
    checkSameCounts(*imported, *written, 1);
}

TEST_CASE("BLEND glass makes the target behind it hazy; MASK cuts the net away where its texture is clear") {
    SKIP_WITHOUT_GL();
    TempDir dir;
    const Result<Scene> imported =
        importScene({{"gltf", "materials.gltf"}, {"targets", {"behind_glass", "peek_*"}}}, kGltfDir.string());
    REQUIRE_MESSAGE(imported.ok(), imported.error().message);
    const Result<Scene> written = parseSceneJson(materialsAsSceneFile(dir.path.string()), dir.path.string(), "written.json");
    REQUIRE_MESSAGE(written.ok(), written.error().message);
    checkSameCounts(*imported, *written, 0, [](const std::string& backend, Algorithm algorithm, const auto& counts) {
        INFO(backend, " / ", std::string(algorithmName(algorithm)));
        const Counts& glass = counts.at("behind_glass");
        const Counts& top = counts.at("peek_top");
        const Counts& bottom = counts.at("peek_bottom");
        if (algorithm == Algorithm::Hazy) {
            CHECK(glass.hazy > glass.total * 9 / 10);  // seen, through the glass
        }
        // Through the net's clear top half the target is seen; its opaque bottom half hides the other.
        CHECK(top.visible + top.hazy > top.total * 9 / 10);
        CHECK(bottom.visible + bottom.hazy == 0);
    });
}

TEST_SUITE_END();
