// Files that are not what they claim: devices, pipes, directories, headers that promise more than a
// scene may hold, nesting a parser would recurse into, material libraries outside the model's folder.
// Each is refused (or ignored) before the work it would cost, with a message naming the limit.
#include <doctest/doctest.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <future>
#include <random>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <synvis/scene_file.hpp>

#include "core/scene/image_io.hpp"
#include "core/scene/input_limits.hpp"
#include "core/scene/obj_loader.hpp"

namespace fs = std::filesystem;
using namespace synvis;

namespace {

struct ScratchDir {
    fs::path path;
    ScratchDir() {
        std::random_device random;
        path = fs::temp_directory_path() / ("synvis-hostile-" + std::to_string(random()) + std::to_string(random()));
        fs::create_directories(path);
    }
    ~ScratchDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    std::string write(const std::string& name, const std::string& bytes) const {
        std::ofstream(path / name, std::ios::binary) << bytes;
        return (path / name).string();
    }
};

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string bigEndian32(std::uint32_t v) {
    return {char(v >> 24), char((v >> 16) & 0xff), char((v >> 8) & 0xff), char(v & 0xff)};
}

// A PNG signature and an IHDR chunk claiming width x height RGBA8, and no image data at all.
std::string pngHeaderClaiming(std::uint32_t width, std::uint32_t height) {
    std::string png = "\x89PNG\r\n\x1a\n";
    png += bigEndian32(13) + "IHDR" + bigEndian32(width) + bigEndian32(height);
    png += std::string{char(8), char(6), char(0), char(0), char(0)};  // 8 bits, RGBA, deflate, no interlace
    png += bigEndian32(0);                                            // CRC (stb does not check it)
    return png;
}

const char* kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

}  // namespace

TEST_SUITE_BEGIN("scene");

TEST_CASE("a texture, OBJ or scene that is a device, a pipe or a directory is refused before it is read") {
    ScratchDir dir;
    const std::string fifo = (dir.path / "pipe").string();
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    for (const std::string& path : {std::string("/dev/zero"), fifo, dir.path.string()}) {
        INFO(path);
        const Result<Image> image = loadImageRgba8(path);
        REQUIRE_FALSE(image.ok());
        CHECK(image.error().kind == ErrorKind::BadInput);
        CHECK(contains(image.error().message, "regular"));
        const Result<MeshData> mesh = loadObjMesh(path);
        REQUIRE_FALSE(mesh.ok());
        CHECK(contains(mesh.error().message, "regular"));
        const Result<Scene> scene = loadSceneFile(path);
        REQUIRE_FALSE(scene.ok());
        CHECK(contains(scene.error().message, "regular"));
    }
}

TEST_CASE("a PNG whose header claims more than the texture limit is refused before decoding") {
    ScratchDir dir;
    const std::string huge = dir.write("huge.png", pngHeaderClaiming(16000, 16000));  // 977 MiB decoded
    const Result<Image> image = loadImageRgba8(huge);
    REQUIRE_FALSE(image.ok());
    CHECK(image.error().kind == ErrorKind::BadInput);
    CHECK(contains(image.error().message, "16000x16000"));
    CHECK(contains(image.error().message, std::to_string(SceneLimits{}.max_texture_side)));

    const Result<Image> wide = loadImageRgba8(dir.write("wide.png", pngHeaderClaiming(65536, 1)));
    REQUIRE_FALSE(wide.ok());
    CHECK(contains(wide.error().message, "65536x1"));

    // Within the limits the same header is an ordinary undecodable file, not a limit.
    const Result<Image> small = loadImageRgba8(dir.write("small.png", pngHeaderClaiming(4, 4)));
    REQUIRE_FALSE(small.ok());
    CHECK(contains(small.error().message, "not a readable image"));
}

TEST_CASE("an OBJ's mtllib opens no file, wherever it points") {
    ScratchDir dir;
    // A FIFO with no writer blocks whoever opens it for reading: if the loader opened the material
    // library, the load would not return. The test then opens the FIFO for writing to free it.
    const std::string fifo = (dir.path / "materials.mtl").string();
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    const std::string obj = dir.write("tri.obj", std::string("mtllib materials.mtl\nmtllib ../../../../dev/zero\n") +
                                                     "usemtl anything\n" + kTriangleObj);
    auto loading = std::async(std::launch::async, [&] { return loadObjMesh(obj); });
    const bool returned = loading.wait_for(std::chrono::seconds(20)) == std::future_status::ready;
    if (!returned) {
        const int unblock = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
        if (unblock >= 0) ::close(unblock);
    }
    REQUIRE_MESSAGE(returned, "loadObjMesh opened the OBJ's material library");
    const Result<MeshData> mesh = loading.get();
    REQUIRE_MESSAGE(mesh.ok(), mesh.error().message);
    CHECK(mesh->triangleCount() == 1);
}

TEST_CASE("OBJ statements synvis does not draw never reach the parser") {
    ScratchDir dir;
    // `vw` with a weight past INT_MAX made the parser convert a float to int out of range (undefined
    // behaviour); curves, surfaces and their parameters are no part of a drawn mesh.
    const std::string obj = dir.write("curvy.obj", std::string("vw 0 3e33 1\nvp 1e300 2\ncstype bspline\ndeg 3\n") +
                                                       "curv 0 1 1 2 3\nend\n# a comment\n" + kTriangleObj +
                                                       "  f 1 3 2\r\n");
    const Result<MeshData> mesh = loadObjMesh(obj);
    REQUIRE_MESSAGE(mesh.ok(), mesh.error().message);
    CHECK(mesh->triangleCount() == 2);  // indented and CRLF lines count too
    CHECK(mesh->positions.size() == 3);
}

TEST_CASE("JSON nested deeper than a scene needs is refused in one linear pass") {
    const std::string deep = std::string(30000, '[') + std::string(30000, ']');
    const Result<Scene> scene = parseSceneJson(deep, "", "deep.json");
    REQUIRE_FALSE(scene.ok());
    CHECK(scene.error().kind == ErrorKind::BadInput);
    CHECK(contains(scene.error().message, "deep.json: (document)"));
    CHECK(contains(scene.error().message, "30000"));
    CHECK(contains(scene.error().message, std::to_string(kMaxJsonNesting)));

    CHECK(jsonNestingDepth(R"({"a": [1, {"b": "[[[[ not nesting \" ]]"}]})") == 3);
    CHECK(jsonNestingDepth("") == 0);
    CHECK(jsonNestingDepth(std::string(kMaxJsonNesting, '[')) == kMaxJsonNesting);
}

TEST_CASE("checkReadableFile names the limit a file is over") {
    ScratchDir dir;
    const std::string file = dir.write("ten.bin", std::string(10, 'x'));
    CHECK(checkReadableFile(file, "test file", 10).ok());
    const Status over = checkReadableFile(file, "test file", 9);
    REQUIRE_FALSE(over.ok());
    CHECK(contains(over.error().message, "10 bytes"));
    CHECK(contains(over.error().message, "limit of 9"));
    const Status missing = checkReadableFile((dir.path / "absent").string(), "test file", 9);
    REQUIRE_FALSE(missing.ok());
    CHECK(contains(missing.error().message, "not found"));
}

TEST_CASE("meshes and textures no object uses are checked for form but never built") {
    // 40 spheres of 1024 segments would be 21 million vertices; none is used.
    std::string meshes = R"("used": {"box": [1, 1, 1]})";
    for (int i = 0; i < 40; ++i)
        meshes += ", \"ball" + std::to_string(i) + R"(": {"sphere": {"radius": 1, "segments": 1024}})";
    ScratchDir dir;
    dir.write("huge.png", pngHeaderClaiming(16000, 16000));  // refused if it were decoded
    const std::string text = R"({"synvis_scene": 1, "meshes": {)" + meshes + R"(},
        "materials": {"grey": {"color": [0.5, 0.5, 0.5]}, "unused": {"texture": "huge.png"}},
        "objects": [{"name": "crate", "mesh": "used", "material": "grey"}],
        "observers": [{"eye": [0, 0, -10], "look_at": [0, 0, 0]}]})";
    const Result<Scene> scene = parseSceneJson(text, dir.path.string(), "unused.json");
    REQUIRE_MESSAGE(scene.ok(), scene.error().message);
    REQUIRE(scene->meshes.size() == 1);
    CHECK(scene->meshes[0].name == "used");
    CHECK(scene->images.empty());
    REQUIRE(scene->materials.size() == 1);
    CHECK(scene->materials[0].name == "grey");

    // Form is still checked where nothing is built, and a path must still be a readable file.
    const Result<Scene> device_texture = parseSceneJson(
        R"({"synvis_scene": 1, "meshes": {"used": {"box": [1, 1, 1]}},
            "materials": {"grey": {}, "unused": {"texture": "/dev/zero"}},
            "objects": [{"name": "crate", "mesh": "used", "material": "grey"}],
            "observers": [{"eye": [0, 0, -10], "look_at": [0, 0, 0]}]})",
        "", "device.json");
    REQUIRE_FALSE(device_texture.ok());
    CHECK(contains(device_texture.error().message, "device.json: materials.unused.texture"));
    CHECK(contains(device_texture.error().message, "regular"));
    const std::string bad = R"({"synvis_scene": 1, "meshes": {"used": {"box": [1, 1, 1]}, "odd": {"sphere": {"segments": 3}}},
        "materials": {"grey": {}}, "objects": [{"name": "crate", "mesh": "used", "material": "grey"}],
        "observers": [{"eye": [0, 0, -10], "look_at": [0, 0, 0]}]})";
    const Result<Scene> refused = parseSceneJson(bad, "", "odd.json");
    REQUIRE_FALSE(refused.ok());
    CHECK(contains(refused.error().message, "odd.json: meshes.odd.sphere.segments"));
}

TEST_CASE("a scene's vertices, triangles and decoded texture bytes are bounded before they are built") {
    std::string meshes, objects;
    for (int i = 0; i < 4; ++i) {  // 4 spheres of 64 segments: 4 x 4096 triangles
        meshes += std::string(i ? ", " : "") + "\"ball" + std::to_string(i) + R"(": {"sphere": {"segments": 64}})";
        objects += std::string(i ? ", " : "") + R"({"name": "b)" + std::to_string(i) + R"(", "mesh": "ball)" +
                   std::to_string(i) + R"(", "material": "grey"})";
    }
    const std::string text = R"({"synvis_scene": 1, "meshes": {)" + meshes +
                             R"(}, "materials": {"grey": {}}, "objects": [)" + objects +
                             R"(], "observers": [{"eye": [0, 0, -10], "look_at": [0, 0, 0]}]})";
    CHECK(parseSceneJson(text, "", "balls.json").ok());  // far inside the default 16 million
    SceneLimits three_balls;
    three_balls.max_triangles = 3 * 4096;
    const Result<Scene> scene = parseSceneJson(text, "", "balls.json", three_balls);
    REQUIRE_FALSE(scene.ok());
    CHECK(scene.error().kind == ErrorKind::BadInput);
    CHECK(contains(scene.error().message, "balls.json: meshes.ball3"));
    CHECK(contains(scene.error().message, "16384 triangles"));
    CHECK(contains(scene.error().message, "SceneLimits::max_triangles"));

    SceneLimits tight;
    tight.max_vertices = 100;
    const std::string one_ball = R"({"synvis_scene": 1, "meshes": {"ball": {"sphere": {"segments": 16}}},
        "materials": {"grey": {}}, "objects": [{"name": "b", "mesh": "ball", "material": "grey"}],
        "observers": [{"eye": [0, 0, -10], "look_at": [0, 0, 0]}]})";
    const Result<Scene> small = parseSceneJson(one_ball, "", "ball.json", tight);  // 17 x 9 = 153 vertices
    REQUIRE_FALSE(small.ok());
    CHECK(contains(small.error().message, "ball.json: meshes.ball"));
    CHECK(contains(small.error().message, "153 vertices"));
    CHECK(contains(small.error().message, "SceneLimits::max_vertices"));
    tight.max_vertices = 153;
    CHECK(parseSceneJson(one_ball, "", "ball.json", tight).ok());

    // Textures: two used 2x2 images are 32 bytes decoded.
    ScratchDir dir;
    const unsigned char texels[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
    for (const char* name : {"a.png", "b.png"}) {
        REQUIRE(writePngRgba8TopDown((dir.path / name).string(), 2, 2, texels).ok());
    }
    const std::string textured = R"({"synvis_scene": 1, "meshes": {"crate": {"box": [1, 1, 1]}},
        "materials": {"a": {"texture": "a.png"}, "b": {"texture": "b.png"}},
        "objects": [{"name": "x", "mesh": "crate", "material": "a"}, {"name": "y", "mesh": "crate", "material": "b"}],
        "observers": [{"eye": [0, 0, -10], "look_at": [0, 0, 0]}]})";
    SceneLimits texture_budget;
    texture_budget.max_texture_bytes = 31;
    const Result<Scene> over = parseSceneJson(textured, dir.path.string(), "textured.json", texture_budget);
    REQUIRE_FALSE(over.ok());
    CHECK(contains(over.error().message, "textured.json: materials.b.texture"));
    CHECK(contains(over.error().message, "32 bytes"));
    CHECK(contains(over.error().message, "SceneLimits::max_texture_bytes"));
    texture_budget.max_texture_bytes = 32;
    const Result<Scene> within = parseSceneJson(textured, dir.path.string(), "textured.json", texture_budget);
    REQUIRE_MESSAGE(within.ok(), within.error().message);
    CHECK(within->images.size() == 2);
}

TEST_SUITE_END();
