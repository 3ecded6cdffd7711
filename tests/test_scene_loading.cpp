// Scene files, mesh primitives, OBJ and image I/O, and the built-in default scene. No GL needed.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <synvis/default_scene.hpp>
#include "core/scene/image_io.hpp"
#include "core/scene/mesh_primitives.hpp"
#include "core/scene/obj_loader.hpp"
#include <synvis/observer.hpp>
#include <synvis/scene_file.hpp>

namespace fs = std::filesystem;
using nlohmann::json;
using namespace synvis;

namespace {

// A fresh folder per test, removed afterwards; random so that parallel test runs do not collide.
struct TempDir {
    fs::path path;
    TempDir() {
        std::random_device random;
        path = fs::temp_directory_path() /
               ("synvis-scene-test-" + std::to_string(random()) + "-" + std::to_string(random()));
        fs::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    std::string write(const std::string& name, const std::string& text) const {
        const fs::path file = path / name;
        fs::create_directories(file.parent_path());
        std::ofstream(file, std::ios::binary) << text;
        return file.string();
    }
};

fs::path modelsDir() { return fs::path(SYNVIS_SOURCE_DIR "/data/models"); }

bool near3(glm::vec3 a, glm::vec3 b, float eps = 1e-5f) { return glm::length(a - b) <= eps; }

glm::vec3 transformPoint(const glm::mat4& m, glm::vec3 p) { return glm::vec3(m * glm::vec4(p, 1.0f)); }

// A valid scene using only primitives, after docs/design.md's example; bad-input tests break one thing.
json baseScene() {
    return json::parse(R"({
      "synvis_scene": 1,
      "meshes":    { "wall": {"box": [4, 2, 0.2]}, "ground": {"quad": [200, 200]},
                     "ball": {"sphere": {"radius": 1, "segments": 32}} },
      "materials": { "olive": {"color": [0.35, 0.40, 0.20]},
                     "glass": {"color": [0.8, 0.9, 1.0], "alpha": 0.3} },
      "objects": [
        {"name": "ground", "mesh": "ground", "material": "olive",
         "transform": {"translate": [0, -1, 0], "rotate_deg": [-90, 0, 0], "scale": [1, 1, 1]}},
        {"name": "pane", "mesh": "wall", "material": "glass",
         "transform": {"translate": [0, 0, -5]}},
        {"name": "tank", "mesh": "ball", "material": "olive", "target": true,
         "transform": {"translate": [0, 0, 0], "scale": 10}}
      ],
      "lights": [ {"type": "ambient", "color": [0.3, 0.3, 0.3]},
                  {"type": "directional", "direction": [-1, -2, -1], "color": [0.7, 0.7, 0.7],
                   "shadows": false} ],
      "fog": {"color": [0.6, 0.7, 0.8], "density": 0.0},
      "background": [0.4, 0.6, 0.8],
      "observers": [ {"name": "eye", "eye": [0, 0, -100], "look_at": [0, 0, 0], "up": [0, 1, 0],
                      "fov_y_deg": 60, "width": 512, "height": 512, "near": 0.1, "far": 5000} ]
    })");
}

// Writes `text` as a scene file and checks that loading fails as BadInput naming the file, the JSON
// path and (a word of) what was expected.
void expectBadScene(const std::string& text, const std::string& json_path, const std::string& expected_word) {
    TempDir dir;
    const std::string file = dir.write("broken_scene.json", text);
    const Result<Scene> scene = loadSceneFile(file);
    REQUIRE_FALSE(scene.ok());
    const std::string& message = scene.error().message;
    INFO("message: " << message);
    CHECK(scene.error().kind == ErrorKind::BadInput);
    CHECK(message.find("broken_scene.json") != std::string::npos);
    CHECK(message.find(json_path) != std::string::npos);
    CHECK(message.find(expected_word) != std::string::npos);
}

void expectBadScene(const std::function<void(json&)>& breakIt, const std::string& json_path,
                    const std::string& expected_word) {
    json scene = baseScene();
    breakIt(scene);
    expectBadScene(scene.dump(2), json_path, expected_word);
}

// The base scene with the value at `pointer` (a JSON pointer, "/objects/0/name") replaced.
void expectBadValue(const std::string& pointer, const json& value, const std::string& json_path,
                    const std::string& expected_word) {
    expectBadScene([&](json& j) { j[json::json_pointer(pointer)] = value; }, json_path, expected_word);
}

// The base scene without the key at `pointer`.
void expectBadWithout(const std::string& pointer, const std::string& json_path,
                      const std::string& expected_word) {
    const json::json_pointer key(pointer);
    expectBadScene([&](json& j) { j[key.parent_pointer()].erase(key.back()); }, json_path, expected_word);
}

// Outward winding: each triangle's geometric normal agrees with its vertex normals.
void checkOutwardWinding(const MeshData& mesh) {
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const glm::vec3 a = mesh.positions[mesh.indices[t]], b = mesh.positions[mesh.indices[t + 1]],
                        c = mesh.positions[mesh.indices[t + 2]];
        const glm::vec3 n = mesh.normals[mesh.indices[t]] + mesh.normals[mesh.indices[t + 1]] +
                            mesh.normals[mesh.indices[t + 2]];
        CHECK(glm::dot(glm::cross(b - a, c - a), n) > 0.0f);
    }
}

void checkIndexedMesh(const MeshData& mesh) {
    REQUIRE(mesh.normals.size() == mesh.positions.size());
    CHECK((mesh.uvs.empty() || mesh.uvs.size() == mesh.positions.size()));
    REQUIRE(mesh.indices.size() % 3 == 0);
    // Counted, not checked one by one: the bunny has 200,000 indices.
    const auto bad_indices = std::count_if(mesh.indices.begin(), mesh.indices.end(),
                                           [&](std::uint32_t i) { return i >= mesh.positions.size(); });
    CHECK(bad_indices == 0);
    const auto bad_normals = std::count_if(mesh.normals.begin(), mesh.normals.end(), [](glm::vec3 n) {
        return !(std::fabs(glm::length(n) - 1.0f) < 1e-4f);
    });
    CHECK(bad_normals == 0);
}

std::string minimalObservers() { return R"("observers": [{"eye": [0, 0, -10], "look_at": [0, 0, 0]}])"; }

}  // namespace

TEST_SUITE_BEGIN("scene");

// --- primitives -------------------------------------------------------------------------------

TEST_CASE("makeBox: centred, full extents, flat face normals, outward winding") {
    const MeshData box = makeBox({4.0f, 2.0f, 0.2f});
    checkIndexedMesh(box);
    CHECK(box.positions.size() == 24);
    CHECK(box.triangleCount() == 12);
    REQUIRE(box.uvs.size() == 24);
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const glm::vec3& p : box.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    CHECK(lo == glm::vec3(-2.0f, -1.0f, -0.1f));
    CHECK(hi == glm::vec3(2.0f, 1.0f, 0.1f));
    for (std::size_t v = 0; v < box.positions.size(); ++v) {
        const glm::vec3 n = box.normals[v];
        // Axis-aligned unit normal, and the vertex lies on that face's plane.
        CHECK(std::fabs(n.x) + std::fabs(n.y) + std::fabs(n.z) == 1.0f);
        CHECK(glm::dot(box.positions[v], n) == doctest::Approx(glm::dot(hi, glm::abs(n))));
        CHECK(box.uvs[v].x >= 0.0f);
        CHECK(box.uvs[v].y <= 1.0f);
    }
    checkOutwardWinding(box);
}

TEST_CASE("makeQuad: XY plane, centred, normal +Z, uvs 0..1") {
    const MeshData quad = makeQuad(3.0f, 2.0f);
    checkIndexedMesh(quad);
    CHECK(quad.positions.size() == 4);
    CHECK(quad.triangleCount() == 2);
    for (std::size_t v = 0; v < 4; ++v) {
        CHECK(quad.positions[v].z == 0.0f);
        CHECK(std::fabs(quad.positions[v].x) == 1.5f);
        CHECK(std::fabs(quad.positions[v].y) == 1.0f);
        CHECK(quad.normals[v] == glm::vec3(0, 0, 1));
        // uv (0, 0) at the lower left corner, (1, 1) at the upper right.
        CHECK(quad.uvs[v].x == (quad.positions[v].x > 0 ? 1.0f : 0.0f));
        CHECK(quad.uvs[v].y == (quad.positions[v].y > 0 ? 1.0f : 0.0f));
    }
    checkOutwardWinding(quad);
}

TEST_CASE("makeSphere: vertex and triangle counts, radius, smooth outward normals") {
    for (int segments : {4, 7, 32}) {
        CAPTURE(segments);
        const float radius = 2.5f;
        const MeshData sphere = makeSphere(radius, segments);
        const int rings = segments / 2;
        checkIndexedMesh(sphere);
        CHECK(sphere.positions.size() == std::size_t((rings + 1) * (segments + 1)));
        CHECK(sphere.triangleCount() == std::size_t(2 * segments * (rings - 1)));
        REQUIRE(sphere.uvs.size() == sphere.positions.size());
        for (std::size_t v = 0; v < sphere.positions.size(); ++v) {
            CHECK(glm::length(sphere.positions[v]) == doctest::Approx(radius).epsilon(1e-5));
            CHECK(near3(sphere.normals[v], sphere.positions[v] / radius));
        }
        checkOutwardWinding(sphere);
    }
    CHECK(makeSphere(1.0f, 1).positions.size() == makeSphere(1.0f, 4).positions.size());  // clamped to 4
}

TEST_CASE("appendTranslated merges meshes into one") {
    MeshData merged;
    appendTranslated(merged, makeBox(glm::vec3(1.0f)), {0, 0, 0});
    appendTranslated(merged, makeBox(glm::vec3(1.0f)), {10, 0, 0});
    checkIndexedMesh(merged);
    CHECK(merged.positions.size() == 48);
    CHECK(merged.triangleCount() == 24);
    CHECK(merged.uvs.size() == 48);
    CHECK(merged.positions[24 + 0].x >= 9.5f);
    CHECK(merged.indices[36] == 24);
}

// --- transforms -------------------------------------------------------------------------------

TEST_CASE("modelMatrix: translate * rotate (X, then Y, then Z) * scale, exact at multiples of 90") {
    // X first: (0, 1, 0) -> Rx(90) -> (0, 0, 1) -> Ry(90) -> (1, 0, 0). Y first would give (0, 0, 1).
    CHECK(transformPoint(modelMatrix({0, 0, 0}, {90, 90, 0}, glm::vec3(1)), {0, 1, 0}) == glm::vec3(1, 0, 0));
    // Then Z: (1, 0, 0) -> Rz(90) -> (0, 1, 0).
    CHECK(transformPoint(modelMatrix({0, 0, 0}, {90, 90, 90}, glm::vec3(1)), {0, 1, 0}) ==
          glm::vec3(0, 1, 0));
    // Scale first, then rotate, then translate.
    CHECK(transformPoint(modelMatrix({10, 0, 0}, {0, 0, 90}, glm::vec3(2)), {1, 0, 0}) ==
          glm::vec3(10, 2, 0));
    CHECK(transformPoint(modelMatrix({0, 0, 0}, {0, 0, 0}, {1, 2, 3}), {1, 1, 1}) == glm::vec3(1, 2, 3));
    // -90 about X lays the +Z quad flat with its normal up, exactly.
    const glm::mat4 ground = modelMatrix({0, -9, 0}, {-90, 0, 0}, glm::vec3(1));
    CHECK(transformPoint(ground, {150, 150, 0}) == glm::vec3(150, -9, -150));
    CHECK(glm::vec3(ground * glm::vec4(0, 0, 1, 0)) == glm::vec3(0, 1, 0));
    // Other angles follow sin and cos.
    const glm::vec3 turned = transformPoint(modelMatrix({0, 0, 0}, {0, 0, 30}, glm::vec3(1)), {1, 0, 0});
    CHECK(near3(turned, {std::cos(glm::radians(30.0f)), std::sin(glm::radians(30.0f)), 0}));
}

// --- a full, valid scene ------------------------------------------------------------------------

TEST_CASE("a full scene file loads with every field") {
    TempDir dir;
    // An OBJ quad without normals (computed) but with uvs, and a 2x2 texture, beside the scene.
    dir.write("models/square.obj",
              "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
              "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n");
    const std::uint8_t texels[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 128};
    REQUIRE(writePngRgba8TopDown((dir.path / "models" / "tex.png").string(), 2, 2, texels).ok());

    json j = baseScene();
    j["meshes"]["square"] = {{"obj", "models/square.obj"}};
    j["materials"]["camo"] = {{"texture", "models/tex.png"}};
    j["materials"]["camo2"] = {{"texture", "models/../models/tex.png"}, {"color", {0.5, 0.5, 0.5}}};
    j["objects"].push_back(
        {{"name", "sign"},
         {"mesh", "square"},
         {"material", "camo"},
         {"target", true},
         {"transform", {{"translate", {1, 2, 3}}, {"rotate_deg", {0, 90, 0}}, {"scale", {2, 3, 4}}}}});
    // Only what objects use is built: the second textured material gets an object of its own.
    j["objects"].push_back({{"name", "sign2"}, {"mesh", "square"}, {"material", "camo2"}});
    j["observers"].push_back({{"name", "side"},
                              {"eye", {50, 10, 0}},
                              {"look_at", {0, 0, 0}},
                              {"up", {0, 1, 0}},
                              {"fov_y_deg", 45},
                              {"width", 640},
                              {"height", 480},
                              {"near", 1},
                              {"far", 1000}});
    const std::string file = dir.write("full.json", j.dump(2));

    const Result<Scene> loaded = loadSceneFile(file);
    REQUIRE_MESSAGE(loaded.ok(), (loaded.ok() ? std::string() : loaded.error().message));
    const Scene& scene = *loaded;
    CHECK(scene.source == file);

    REQUIRE(scene.meshes.size() == 4);
    for (const MeshData& mesh : scene.meshes) checkIndexedMesh(mesh);
    auto mesh_named = [&](const std::string& name) -> const MeshData& {
        for (const MeshData& m : scene.meshes)
            if (m.name == name) return m;
        FAIL("no mesh " << name);
        return scene.meshes.front();
    };
    CHECK(mesh_named("wall").triangleCount() == 12);
    CHECK(mesh_named("ground").triangleCount() == 2);
    CHECK(mesh_named("ball").positions.size() == 17 * 33);
    const MeshData& square = mesh_named("square");
    CHECK(square.triangleCount() == 2);
    CHECK(square.uvs.size() == square.positions.size());
    for (const glm::vec3& n : square.normals) CHECK(near3(n, {0, 0, 1}));

    // One image, shared by both materials that name it (the second through "..").
    REQUIRE(scene.images.size() == 1);
    CHECK(scene.images[0].width == 2);
    CHECK(scene.images[0].height == 2);
    CHECK(scene.images[0].rgba == std::vector<std::uint8_t>(texels, texels + 16));

    REQUIRE(scene.materials.size() == 4);
    for (const Material& m : scene.materials) {
        if (m.name == "glass") {
            CHECK(m.alpha == doctest::Approx(0.3));
            CHECK(m.texture == -1);
        }
        if (m.name == "camo") {
            CHECK(m.texture == 0);
            CHECK(m.color == glm::vec3(1.0f));  // a texture alone is not darkened
        }
        if (m.name == "camo2") {
            CHECK(m.texture == 0);
            CHECK(m.color == glm::vec3(0.5f));
        }
    }

    REQUIRE(scene.objects.size() == 5);
    CHECK(scene.objects[0].name == "ground");
    CHECK(scene.materials[std::size_t(scene.objects[0].material)].name == "olive");
    CHECK(scene.meshes[std::size_t(scene.objects[0].mesh)].name == "ground");
    CHECK(transformPoint(scene.objects[0].model, {100, 100, 0}) == glm::vec3(100, -1, -100));
    CHECK(transformPoint(scene.objects[2].model, {1, 0, 0}) == glm::vec3(10, 0, 0));  // uniform scale 10
    // scale [2, 3, 4], then 90 about Y ((x, y, z) -> (z, y, -x)), then translate.
    CHECK(transformPoint(scene.objects[3].model, {1, 1, 1}) == glm::vec3(1 + 4, 2 + 3, 3 - 2));
    CHECK(scene.targetIndices() == std::vector<int>{2, 3});

    REQUIRE(scene.lights.size() == 2);
    CHECK(scene.lights[0].type == Light::Type::Ambient);
    CHECK(scene.lights[0].color == glm::vec3(0.3f));
    CHECK(scene.lights[1].type == Light::Type::Directional);
    CHECK(near3(scene.lights[1].direction, glm::normalize(glm::vec3(-1, -2, -1))));
    CHECK_FALSE(scene.lights[1].shadows);
    CHECK(scene.fog.density == 0.0f);
    CHECK(scene.background == glm::vec3(0.4f, 0.6f, 0.8f));

    REQUIRE(scene.observers.size() == 2);
    const Observer* side = scene.findObserver("side");
    REQUIRE(side != nullptr);
    CHECK(side->eye == glm::dvec3(50, 10, 0));
    CHECK(side->fov_y_deg == 45.0f);
    CHECK(side->width == 640);
    CHECK(side->height == 480);
    CHECK(side->near_plane == 1.0f);
    CHECK(side->far_plane == 1000.0f);
    CHECK(scene.observers[0].name == "eye");
}

TEST_CASE("optional keys take their documented defaults") {
    const Result<Scene> loaded =
        parseSceneJson(R"({"synvis_scene": 1, )" + minimalObservers() + "}", "", "minimal.json");
    REQUIRE_MESSAGE(loaded.ok(), (loaded.ok() ? std::string() : loaded.error().message));
    const Scene& scene = *loaded;
    CHECK(scene.source == "minimal.json");
    CHECK(scene.objects.empty());
    CHECK(scene.targetIndices().empty());  // zero targets is allowed: empty results
    REQUIRE(scene.lights.size() == 2);
    CHECK(scene.lights[0].type == Light::Type::Ambient);
    CHECK(scene.lights[1].type == Light::Type::Directional);
    CHECK(scene.fog.density == 0.0f);
    CHECK(scene.background == Scene().background);
    REQUIRE(scene.observers.size() == 1);
    const Observer& o = scene.observers[0];
    CHECK(o.name == "eye");
    CHECK(o.up == glm::dvec3(0, 1, 0));
    CHECK(o.fov_y_deg == 60.0f);
    CHECK(o.width == 512);
    CHECK(o.height == 512);
    CHECK(o.near_plane == doctest::Approx(0.1));
    CHECK(o.far_plane == 5000.0f);

    // "lights": [] means no lights; an object's transform, target and a material's colour default.
    const Result<Scene> unlit = parseSceneJson(
        R"({"synvis_scene": 1, "lights": [], "meshes": {"b": {"box": [1, 1, 1]}}, "materials": {"m": {}},
            "objects": [{"name": "o", "mesh": "b", "material": "m"}], )" +
            minimalObservers() + "}",
        "", "unlit.json");
    REQUIRE_MESSAGE(unlit.ok(), (unlit.ok() ? std::string() : unlit.error().message));
    CHECK(unlit->lights.empty());
    CHECK(unlit->objects[0].model == glm::dmat4(1.0));
    CHECK_FALSE(unlit->objects[0].target);
    CHECK(unlit->materials[0].color == glm::vec3(0.8f));
    CHECK(unlit->materials[0].alpha == 1.0f);
}

// --- models from data/models ---------------------------------------------------------------

TEST_CASE("shared models: spot with its texture, the Stanford bunny") {
    const fs::path models = modelsDir();
    if (!fs::is_directory(models)) {
        MESSAGE("skipped: " << models.string() << " is absent");
        return;
    }
    const Result<MeshData> spot = loadObjMesh((models / "spot.obj").string());
    REQUIRE_MESSAGE(spot.ok(), (spot.ok() ? std::string() : spot.error().message));
    checkIndexedMesh(*spot);
    CHECK(spot->triangleCount() == 5856);
    CHECK(spot->uvs.size() == spot->positions.size());

    const Result<MeshData> bunny = loadObjMesh((models / "stanford-bunny.obj").string());
    REQUIRE_MESSAGE(bunny.ok(), (bunny.ok() ? std::string() : bunny.error().message));
    checkIndexedMesh(*bunny);
    CHECK(bunny->triangleCount() == 69451);
    CHECK(bunny->uvs.empty());

    const Result<Image> texture = loadImageRgba8((models / "spot_texture.png").string());
    REQUIRE_MESSAGE(texture.ok(), (texture.ok() ? std::string() : texture.error().message));
    CHECK(texture->width > 0);
    CHECK(texture->rgba.size() == std::size_t(texture->width) * std::size_t(texture->height) * 4);

    // Through a scene file: the texture by a path relative to the scene, the OBJ by an absolute one.
    TempDir dir;
    json j = baseScene();
    j["meshes"]["spot"] = {{"obj", fs::absolute(models / "spot.obj").string()}};
    j["materials"]["camo"] = {{"texture", fs::relative(models / "spot_texture.png", dir.path).string()}};
    j["objects"].push_back({{"name", "cow"}, {"mesh", "spot"}, {"material", "camo"}, {"target", true}});
    const Result<Scene> scene = loadSceneFile(dir.write("spot_scene.json", j.dump()));
    REQUIRE_MESSAGE(scene.ok(), (scene.ok() ? std::string() : scene.error().message));
    CHECK(scene->images.size() == 1);
    CHECK(scene->targetIndices().size() == 2);
}

// --- OBJ and images on their own ----------------------------------------------------------------

TEST_CASE("loadObjMesh: file normals, polygons triangulated, errors name the file") {
    TempDir dir;
    const std::string with_normals = dir.write("n.obj",
                                               "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 2 0\n"
                                               "vn 0 0 2\nf 1//1 2//1 3//1 4//1 5//1\n");
    const Result<MeshData> pentagon = loadObjMesh(with_normals);
    REQUIRE_MESSAGE(pentagon.ok(), (pentagon.ok() ? std::string() : pentagon.error().message));
    checkIndexedMesh(*pentagon);
    CHECK(pentagon->triangleCount() == 3);
    CHECK(pentagon->uvs.empty());
    for (const glm::vec3& n : pentagon->normals) CHECK(n == glm::vec3(0, 0, 1));  // normalised

    auto expectObjError = [&](const std::string& file, const std::string& word) {
        const Result<MeshData> mesh = loadObjMesh(file);
        REQUIRE_FALSE(mesh.ok());
        INFO("message: " << mesh.error().message);
        CHECK(mesh.error().kind == ErrorKind::BadInput);
        CHECK(mesh.error().message.find(fs::path(file).filename().string()) != std::string::npos);
        CHECK(mesh.error().message.find(word) != std::string::npos);
    };
    expectObjError((dir.path / "absent.obj").string(), "not found");
    expectObjError(dir.write("points.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\n"), "no triangles");
    expectObjError(dir.write("empty.obj", ""), "no triangles");
    expectObjError(dir.write("index.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 9\n"), "vertex");
}

TEST_CASE("PNG round trip: bottom-up rows come out upright") {
    TempDir dir;
    // 2 wide, 3 high, bottom-up: row 0 (the bottom) red, row 2 (the top) blue.
    const std::uint8_t rows[3][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}};
    std::vector<std::uint8_t> bottom_up(2 * 3 * 4);
    for (std::size_t i = 0; i < bottom_up.size(); ++i) bottom_up[i] = rows[i / 8][i % 4];
    const std::string file = (dir.path / "upright.png").string();
    REQUIRE(writePngRgba8(file, 2, 3, bottom_up.data()).ok());
    const Result<Image> image = loadImageRgba8(file);
    REQUIRE_MESSAGE(image.ok(), (image.ok() ? std::string() : image.error().message));
    CHECK(image->width == 2);
    CHECK(image->height == 3);
    CHECK(image->path == file);
    REQUIRE(image->rgba.size() == 24);
    CHECK(image->rgba[2] == 255);   // the file's first (top) row is blue
    CHECK(image->rgba[16] == 255);  // its last (bottom) row red
    CHECK(image->rgba[0] == 0);

    const Result<Image> missing = loadImageRgba8((dir.path / "nope.png").string());
    REQUIRE_FALSE(missing.ok());
    CHECK(missing.error().kind == ErrorKind::BadInput);
    CHECK(missing.error().message.find("nope.png") != std::string::npos);

    const Result<Image> garbage = loadImageRgba8(dir.write("garbage.png", "not an image at all"));
    REQUIRE_FALSE(garbage.ok());
    CHECK(garbage.error().message.find("garbage.png") != std::string::npos);

    const Status unwritable =
        writePngRgba8((dir.path / "no" / "such" / "dir.png").string(), 2, 3, bottom_up.data());
    REQUIRE_FALSE(unwritable.ok());
    CHECK(unwritable.error().message.find("dir.png") != std::string::npos);
    CHECK_FALSE(writePngRgba8((dir.path / "zero.png").string(), 0, 3, bottom_up.data()).ok());
}

// --- the built-in default scene -----------------------------------------------------------------

namespace {

struct Triangle {
    glm::dvec3 a, b, c;
};

std::vector<Triangle> worldTriangles(const Scene& scene, const Object& object) {
    const MeshData& mesh = scene.meshes[std::size_t(object.mesh)];
    const glm::dmat4 model(object.model);
    std::vector<Triangle> out;
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        auto world = [&](std::size_t k) {
            return glm::dvec3(model * glm::dvec4(glm::dvec3(mesh.positions[mesh.indices[t + k]]), 1.0));
        };
        out.push_back({world(0), world(1), world(2)});
    }
    return out;
}

bool rayHits(const glm::dvec3& origin, const glm::dvec3& dir, const std::vector<Triangle>& triangles,
             double& nearest) {
    bool hit = false;
    for (const Triangle& t : triangles) {  // Moller-Trumbore
        const glm::dvec3 e1 = t.b - t.a, e2 = t.c - t.a, p = glm::cross(dir, e2);
        const double det = glm::dot(e1, p);
        if (std::fabs(det) < 1e-300) continue;
        const glm::dvec3 s = origin - t.a;
        const double u = glm::dot(s, p) / det;
        const glm::dvec3 q = glm::cross(s, e1);
        const double v = glm::dot(dir, q) / det, distance = glm::dot(e2, q) / det;
        if (u < 0 || v < 0 || u + v > 1 || distance <= 0) continue;
        if (!hit || distance < nearest) nearest = distance;
        hit = true;
    }
    return hit;
}

// Pixels of the figure alone, and how many of them the obstacle hides, by one ray per pixel centre.
std::pair<int, int> figureCoverage(const Scene& scene) {
    const Observer& eye = scene.observers[0];
    std::vector<Triangle> figure, obstacle;
    for (const Object& o : scene.objects) {
        if (o.name == "figure") figure = worldTriangles(scene, o);
        if (o.name == "obstacle") obstacle = worldTriangles(scene, o);
    }
    const glm::dvec3 origin(eye.eye);
    const glm::dvec3 forward = glm::normalize(glm::dvec3(eye.look_at) - origin);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(eye.up)));
    const glm::dvec3 up = glm::cross(right, forward);
    const double tan_half = std::tan(glm::radians(double(eye.fov_y_deg)) / 2.0);
    const double aspect = double(eye.width) / double(eye.height);
    int total = 0, hidden = 0;
    // The figure stays within the middle 160 x 160 pixels at the eye positions tested.
    for (int y = eye.height / 2 - 80; y < eye.height / 2 + 80; ++y)
        for (int x = eye.width / 2 - 80; x < eye.width / 2 + 80; ++x) {
            const double nx = 2.0 * (x + 0.5) / eye.width - 1.0, ny = 2.0 * (y + 0.5) / eye.height - 1.0;
            const glm::dvec3 dir = forward + right * (nx * tan_half * aspect) + up * (ny * tan_half);
            double figure_distance = 0, obstacle_distance = 0;
            if (!rayHits(origin, dir, figure, figure_distance)) continue;
            ++total;
            if (rayHits(origin, dir, obstacle, obstacle_distance) && obstacle_distance < figure_distance)
                ++hidden;
        }
    return {total, hidden};
}

// The smallest, over all pairs of shading levels in [0.35, 1], of the largest channel difference.
double worstColourSeparation(glm::vec3 a, glm::vec3 b) {
    double worst = 1e9;
    for (double sa = 0.35; sa <= 1.0; sa += 0.01)
        for (double sb = 0.35; sb <= 1.0; sb += 0.01) {
            const glm::dvec3 d = glm::abs(glm::dvec3(a) * sa - glm::dvec3(b) * sb);
            worst = std::min(worst, std::max({d.x, d.y, d.z}));
        }
    return worst;
}

}  // namespace

TEST_CASE("default scene: layout, one target figure, distinct colours") {
    const Scene scene = defaultScene();
    CHECK(scene.source == "<built-in default>");
    REQUIRE(scene.observers.size() == 1);
    const Observer& eye = scene.observers[0];
    CHECK(eye.name == "eye");
    CHECK(eye.eye == glm::dvec3(0, 0, -100));
    CHECK(eye.look_at == glm::dvec3(0));
    CHECK(eye.fov_y_deg == 60.0f);
    CHECK(eye.width == 512);
    CHECK(eye.height == 512);
    CHECK(eye.far_plane == 5000.0f);
    CHECK(defaultScene(5.0f).observers[0].eye == glm::dvec3(5, 0, -100));

    REQUIRE(scene.objects.size() == 4);
    REQUIRE(scene.targetIndices().size() == 1);
    const Object& figure = scene.objects[std::size_t(scene.targetIndices()[0])];
    CHECK(figure.name == "figure");
    const MeshData& body = scene.meshes[std::size_t(figure.mesh)];
    checkIndexedMesh(body);
    CHECK(body.triangleCount() == 6 * 12);  // legs, torso, head, arms: one mesh of six boxes
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const glm::vec3& p : body.positions) {
        lo = glm::min(lo, transformPoint(figure.model, p));
        hi = glm::max(hi, transformPoint(figure.model, p));
    }
    CHECK(lo.y == doctest::Approx(-9.0));  // feet on the ground
    CHECK(hi.y == doctest::Approx(9.0));
    CHECK(hi.x - lo.x == doctest::Approx(5.65));

    for (const Object& o : scene.objects) {
        CHECK(o.mesh >= 0);
        CHECK(o.material >= 0);
        if (o.name == "ground") CHECK(transformPoint(o.model, {150, 150, 0}) == glm::vec3(150, -9, -150));
        if (o.name == "obstacle") CHECK(transformPoint(o.model, {0, 0, 0}) == glm::vec3(8, 0, -40));
        if (o.name == "backdrop") CHECK(glm::vec3(o.model * glm::vec4(0, 0, 1, 0)) == glm::vec3(0, 0, -1));
    }
    REQUIRE(scene.lights.size() == 2);
    CHECK(scene.lights[0].color == glm::vec3(0.35f));
    CHECK_FALSE(scene.lights[1].shadows);

    const glm::vec3 khaki = scene.materials[std::size_t(figure.material)].color;
    for (const Material& m : scene.materials) {
        if (&m == &scene.materials[std::size_t(figure.material)]) continue;
        CAPTURE(m.name);
        CHECK(worstColourSeparation(khaki, m.color) > 10.0 / 255.0);
    }
}

TEST_CASE("default scene: figure visible at eye_x 0, half hidden at 5, hidden at 20") {
    const auto [total0, hidden0] = figureCoverage(defaultScene(0.0f));
    CHECK(total0 > 1000);
    CHECK(hidden0 == 0);
    const auto [total5, hidden5] = figureCoverage(defaultScene(5.0f));
    CHECK(double(hidden5) / total5 == doctest::Approx(0.5).epsilon(0.1));
    const auto [total20, hidden20] = figureCoverage(defaultScene(20.0f));
    CHECK(total20 > 1000);
    CHECK(hidden20 == total20);
}

// --- bad input: every error is BadInput naming file, JSON path and what was expected -------------

TEST_CASE("bad input: malformed JSON, version, document") {
    expectBadScene(R"({"synvis_scene": 1, "observers": [ })", "line 1, column", "expected");
    expectBadScene(R"({"synvis_scene": 1, "observers": [ })", "observers[0]", "JSON");
    expectBadScene("{\"synvis_scene\": 1,\n \"objects\": [1,\n 2,,]}", "line 3", "JSON");
    expectBadScene("", "line 1", "JSON");
    expectBadScene(R"({"synvis_scene": 1} trailing)", "line 1", "JSON");
    expectBadScene("[1, 2]", "(document)", "object");
    expectBadWithout("/synvis_scene", "synvis_scene", "version");
    expectBadValue("/synvis_scene", 2, "synvis_scene", "got 2");
    expectBadValue("/synvis_scene", "1", "synvis_scene", "expected 1");
    expectBadScene(R"({"synvis_scene": 1, "synvis_scene": 1, )" + minimalObservers() + "}", "synvis_scene",
                   "duplicate");
    expectBadScene(R"({"synvis_scene": 1, "meshes": {"a": {"box": [1, 1, 1]}, "a": {"quad": [1, 1]}}, )" +
                       minimalObservers() + "}",
                   "meshes.a", "duplicate");

    const Result<Scene> absent = loadSceneFile("/nonexistent/dir/absent_scene.json");
    REQUIRE_FALSE(absent.ok());
    CHECK(absent.error().kind == ErrorKind::BadInput);
    CHECK(absent.error().message.find("absent_scene.json") != std::string::npos);
}

TEST_CASE("bad input: wrong types") {
    expectBadValue("/objects/0/name", 5, "objects[0].name", "string");
    expectBadValue("/objects/0/target", "yes", "objects[0].target", "true or false");
    expectBadValue("/meshes/wall/box", "big", "meshes.wall.box", "[sx, sy, sz]");
    expectBadValue("/meshes/wall/box", {1, 2}, "meshes.wall.box", "[sx, sy, sz]");
    expectBadValue("/meshes/ground/quad", {1, -2}, "meshes.ground.quad[1]", "positive");
    expectBadValue("/meshes/ball/sphere/segments", 2, "meshes.ball.sphere.segments", "integer");
    expectBadValue("/meshes/ball/sphere/radius", 0, "meshes.ball.sphere.radius", "positive");
    expectBadValue("/meshes/wall/quad", {1, 1}, "meshes.wall", "exactly one");
    expectBadValue("/meshes/wall", json::object(), "meshes.wall", "exactly one");
    expectBadValue("/meshes", json::array(), "meshes", "object");
    expectBadValue("/objects", json::object(), "objects", "array");
    expectBadValue("/objects/1", "pane", "objects[1]", "object");
    expectBadValue("/lights", json::object(), "lights", "array");
    expectBadValue("/lights/0/type", "point", "lights[0].type", "directional");
    expectBadWithout("/lights/1/direction", "lights[1].direction", "missing");
    expectBadValue("/lights/1/direction", {0, 0, 0}, "lights[1].direction", "non-zero");
    expectBadValue("/lights/1/shadows", 1, "lights[1].shadows", "true or false");
    expectBadValue("/lights/0/color", {-0.1, 0, 0}, "lights[0].color[0]", ">= 0");
    expectBadValue("/materials/olive/color", {1.2, 0, 0}, "materials.olive.color[0]", "[0, 1]");
    expectBadValue("/background", "blue", "background", "[r, g, b]");
    expectBadValue("/fog/density", -1, "fog.density", ">= 0");
    expectBadValue("/observers/0/width", "512", "observers[0].width", "integer");
    expectBadValue("/observers/0/eye", {0, 0}, "observers[0].eye", "[x, y, z]");
    expectBadWithout("/observers/0/look_at", "observers[0].look_at", "missing");
    expectBadValue("/objects/0/transform/translate", {0, "up", 0}, "objects[0].transform.translate[1]",
                   "finite");
}

TEST_CASE("bad input: unknown keys") {
    expectBadValue("/colour", 1, "colour", "unknown key");
    expectBadValue("/objects/0/transfrom", json::object(), "objects[0].transfrom", "unknown key");
    expectBadValue("/objects/0/transform/rotate", {0, 0, 0}, "objects[0].transform.rotate", "rotate_deg");
    expectBadValue("/materials/olive/colour", {0, 0, 0}, "materials.olive.colour", "unknown key");
    expectBadValue("/meshes/wall/cube", 1, "meshes.wall.cube", "unknown key");
    expectBadValue("/meshes/ball/sphere/rings", 8, "meshes.ball.sphere.rings", "unknown key");
    expectBadValue("/lights/0/direction", {0, -1, 0}, "lights[0].direction", "unknown key");
    expectBadValue("/fog/start", 10, "fog.start", "unknown key");
    expectBadValue("/observers/0/fov", 60, "observers[0].fov", "fov_y_deg");
}

TEST_CASE("bad input: names that do not exist, missing or broken files") {
    expectBadValue("/objects/1/mesh", "wal", "objects[1].mesh", "\"meshes\"");
    expectBadWithout("/objects/1/mesh", "objects[1].mesh", "missing");
    expectBadValue("/objects/1/material", "gold", "objects[1].material", "\"materials\"");
    expectBadWithout("/objects/1/name", "objects[1].name", "missing");
    expectBadValue("/meshes/figure", {{"obj", "models/missing.obj"}}, "meshes.figure.obj", "missing.obj");
    expectBadValue("/meshes/figure", {{"obj", "models/missing.obj"}}, "meshes.figure.obj", "OBJ");
    expectBadValue("/materials/olive", {{"texture", "models/missing.png"}}, "materials.olive.texture",
                   "missing.png");
    expectBadValue("/materials/olive", {{"texture", "models/missing.png"}}, "materials.olive.texture", "image");

    // OBJ files beside the scene that exist but are no use.
    TempDir dir;
    dir.write("models/points.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\n");
    dir.write("models/bad_index.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 9\n");
    dir.write("models/not_a.png", "plain text");
    auto expectBadFileScene = [&](const std::string& mesh_file, const std::string& texture_file,
                                  const std::string& json_path, const std::string& word) {
        json j = baseScene();
        // A mesh and a material the objects use: only those are loaded.
        if (!mesh_file.empty()) j["meshes"]["ball"] = {{"obj", mesh_file}};
        if (!texture_file.empty()) j["materials"]["olive"] = {{"texture", texture_file}};
        const std::string file = dir.write("broken_scene.json", j.dump());
        const Result<Scene> scene = loadSceneFile(file);
        REQUIRE_FALSE(scene.ok());
        INFO("message: " << scene.error().message);
        CHECK(scene.error().kind == ErrorKind::BadInput);
        CHECK(scene.error().message.find("broken_scene.json") != std::string::npos);
        CHECK(scene.error().message.find(json_path) != std::string::npos);
        CHECK(scene.error().message.find(word) != std::string::npos);
    };
    expectBadFileScene("models/points.obj", "", "meshes.ball.obj", "no triangles");
    expectBadFileScene("models/bad_index.obj", "", "meshes.ball.obj", "bad_index.obj");
    expectBadFileScene("", "models/not_a.png", "materials.olive.texture", "not_a.png");
}

TEST_CASE("bad input: non-finite numbers anywhere") {
    // JSON has no NaN or Infinity literal; nlohmann reports 1e999 as a number overflow.
    auto with = [](const std::string& json_path_in_text, const std::string& replacement) {
        std::string text = baseScene().dump();
        const std::size_t at = text.find(json_path_in_text);
        REQUIRE(at != std::string::npos);
        return text.replace(at, json_path_in_text.size(), replacement);
    };
    expectBadScene(with("\"scale\":10", "\"scale\":1e999"), "objects[2].transform.scale", "finite");
    expectBadScene(with("\"eye\":[0,0,-100]", "\"eye\":[0,-1e999,-100]"), "observers[0].eye[1]", "finite");
    expectBadScene(with("\"density\":0.0", "\"density\":-1e999"), "fog.density", "finite");
    expectBadScene(with("\"alpha\":0.3", "\"alpha\":1e400"), "materials.glass.alpha", "finite");
    // Finite in double, infinite once stored as float.
    expectBadValue("/objects/1/transform/translate", {1e39, 0, 0}, "objects[1].transform.translate[0]",
                   "finite");
    expectBadValue("/observers/0/far", 1e300, "observers[0].far", "finite");
}

TEST_CASE("bad input: observers out of range") {
    expectBadValue("/observers/0/near", 0, "observers[0].near", "positive");
    expectBadValue("/observers/0/near", -1, "observers[0].near", "positive");
    expectBadScene(
        [](json& j) {
            j["observers"][0]["near"] = 10;
            j["observers"][0]["far"] = 10;
        },
        "observers[0].far", "greater than near");
    expectBadValue("/observers/0/far", 0.05, "observers[0].far", "greater than near");
    expectBadValue("/observers/0/width", 0, "observers[0].width", "[1, 16384]");
    expectBadValue("/observers/0/height", 16385, "observers[0].height", "[1, 16384]");
    expectBadValue("/observers/0/width", 512.5, "observers[0].width", "integer");
    expectBadValue("/observers/0/fov_y_deg", 0, "observers[0].fov_y_deg", "(0, 180)");
    expectBadValue("/observers/0/fov_y_deg", 180, "observers[0].fov_y_deg", "(0, 180)");
    expectBadValue("/observers/0/fov_y_deg", -30, "observers[0].fov_y_deg", "(0, 180)");
    expectBadValue("/observers/0/look_at", {0, 0, -100}, "observers[0].look_at", "different from eye");
    expectBadValue("/observers/0/up", {0, 0, 1}, "observers[0].up", "parallel");
    expectBadValue("/observers/0/up", {0, 0, -3}, "observers[0].up", "parallel");
    expectBadValue("/observers/0/up", {0, 0, 0}, "observers[0].up", "non-zero");
    // The default up (+Y) is checked too, against a view straight down.
    expectBadScene(
        [](json& j) {
            j["observers"][0].erase("up");
            j["observers"][0]["look_at"] = {0, -200, -100};
        },
        "observers[0].up", "parallel");
    expectBadValue("/observers/0/name", "", "observers[0].name", "non-empty");
}

TEST_CASE("bad input: scale, alpha, duplicates, no observers") {
    expectBadValue("/objects/2/transform/scale", "big", "objects[2].transform.scale",
                   "positive finite number or [sx, sy, sz], got \"big\"");
    expectBadValue("/objects/2/transform/scale", 0, "objects[2].transform.scale", "positive");
    expectBadValue("/objects/2/transform/scale", -2, "objects[2].transform.scale", "positive");
    expectBadValue("/objects/2/transform/scale", 1e-50, "objects[2].transform.scale", "positive");
    expectBadValue("/objects/0/transform/scale", {1, 0, 1}, "objects[0].transform.scale[1]", "positive");
    expectBadValue("/objects/0/transform/scale", {1, 1}, "objects[0].transform.scale", "[sx, sy, sz]");
    expectBadValue("/materials/glass/alpha", 1.5, "materials.glass.alpha", "[0, 1]");
    expectBadValue("/materials/glass/alpha", -0.1, "materials.glass.alpha", "[0, 1]");
    expectBadValue("/objects/2/name", "ground", "objects[2].name", "objects[0]");
    expectBadScene([](json& j) { j["observers"].push_back(j["observers"][0]); }, "observers[1].name",
                   "no other observer");
    expectBadValue("/observers", json::array(), "observers", "at least one");
    expectBadWithout("/observers", "observers", "at least one");
}

TEST_CASE("a scene without targets is valid") {
    json j = baseScene();
    j["objects"][2]["target"] = false;
    const Result<Scene> scene = parseSceneJson(j.dump(), "", "no_targets.json");
    REQUIRE_MESSAGE(scene.ok(), (scene.ok() ? std::string() : scene.error().message));
    CHECK(scene->targetIndices().empty());
}

TEST_SUITE_END();
