// Input at the edges that used to be misread without a word: numbers an OBJ parser turns into 0, and
// a near plane so small that 24-bit depth puts every surface at the far plane (nothing drawn, every
// target "not seen"). Both are refused, naming the file and line or the JSON path, and the limit.
#include <doctest/doctest.h>

#include <string>

#include <synvis/default_scene.hpp>
#include <synvis/observer.hpp>
#include <synvis/scene_file.hpp>
#include <synvis/session.hpp>

#include "core/scene/obj_loader.hpp"
#include "tests/support/every_combination.hpp"
#include "tests/support/gl_skips.hpp"

using namespace synvis;

namespace {

const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

bool says(const Error& error, const std::string& text) { return error.message.find(text) != std::string::npos; }

std::string sceneWithNear(const std::string& near, const std::string& far) {
    return R"({"synvis_scene": 1, "meshes": {"m": {"box": [1, 1, 1]}}, "materials": {"a": {"color": [1, 1, 1]}},
      "objects": [{"name": "t", "mesh": "m", "material": "a", "target": true}],
      "observers": [{"name": "eye", "eye": [0, 0, -5], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_y_deg": 60,
                     "width": 64, "height": 64, "near": )" +
           near + R"(, "far": )" + far + "}]}";
}

}  // namespace

TEST_SUITE("scene") {

TEST_CASE("an OBJ number that is not a finite decimal is refused with its file, line and statement") {
    struct Case {
        std::string text, where;
    };
    const Case cases[] = {
        {"v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "mesh.obj:1: OBJ 'v' statement: 'nan'"},
        {kTriangle + "vn 0 0 inf\nf 1//1 2//1 3//1\n", "mesh.obj:4: OBJ 'vn' statement: 'inf'"},
        {kTriangle + "vt -INF 0\nf 1/1 2/1 3/1\n", "mesh.obj:4: OBJ 'vt' statement: '-INF'"},
        {kTriangle + "vt 0,5 0\nf 1/1 2/1 3/1\n", "mesh.obj:4: OBJ 'vt' statement: '0,5'"},
        {"v 0 0 0\r\nv 1 0x10 0\r\nv 0 1 0\r\nf 1 2 3\r\n", "mesh.obj:2: OBJ 'v' statement: '0x10'"},
        {"v 0 0 0\rv 1 0\rv 0 1 0\rf 1 2 3\r", "mesh.obj:2: OBJ 'v' statement: 2 numbers, at least 3 expected"},
        {kTriangle + "vn 0 1\nf 1//1 2//1 3//1\n", "mesh.obj:4: OBJ 'vn' statement: 2 numbers, at least 3"},
        {"v 1e39 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "not finite"},  // finite in double, not in float
    };
    for (const Case& c : cases) {
        const Result<MeshData> mesh = parseObjMesh(c.text, "mesh.obj");
        INFO(c.text);
        REQUIRE_FALSE(mesh.ok());
        CHECK(mesh.error().kind == ErrorKind::BadInput);
        CHECK_MESSAGE(says(mesh.error(), c.where), mesh.error().message);
    }
}

TEST_CASE("OBJ numbers in every legal form still load: exponents, signs, w, vertex colours, comments") {
    const std::string text = "# a comment\nv +0 -0.0 0e0\nv 1.5E+0 0 0 1\nv 0 1 0 0.2 0.4 0.6\n"
                             "vn 0 0 1 # trailing\nvt .5\nvt 1 1 0\nf 1/1/1 2/2/1 3/1/1\n";
    const Result<MeshData> mesh = parseObjMesh(text, "fine.obj");
    REQUIRE_MESSAGE(mesh.ok(), mesh.error().message);
    CHECK(mesh->triangleCount() == 1);
    CHECK(mesh->positions[1].x == 1.5f);
}

TEST_CASE("far / near up to 2^24 is accepted; deeper is refused naming the JSON path and the limit") {
    CHECK(depthRangeProblem(Observer{}).empty());  // 0.1 .. 5000
    Observer deep;
    deep.near_plane = 1.0f;
    deep.far_plane = float(kMaxFarOverNear);
    CHECK(depthRangeProblem(deep).empty());
    deep.far_plane = float(2.0 * kMaxFarOverNear);
    CHECK(depthRangeProblem(deep).find("raise near to at least") != std::string::npos);

    CHECK(parseSceneJson(sceneWithNear("0.01", "100000"), "", "scope.json").ok());  // 1e7: within
    const Result<Scene> refused = parseSceneJson(sceneWithNear("1e-30", "100"), "", "scope.json");
    REQUIRE_FALSE(refused.ok());
    CHECK(refused.error().kind == ErrorKind::BadInput);
    CHECK_MESSAGE(says(refused.error(), "scope.json: observers[0].near: far / near = 1e+32"), refused.error().message);
    CHECK(says(refused.error(), "2^24"));
    CHECK(says(refused.error(), "5.96046e-06"));  // 100 / 2^24
}

}  // TEST_SUITE

TEST_SUITE("library-gl") {

TEST_CASE("an observer whose near and far 24-bit depth cannot draw is refused by evaluate and by a frame") {
    SKIP_WITHOUT_GL();
    std::unique_ptr<Session> session = synvis::testing::requireSession("auto", "auto");
    const Scene scene = defaultScene(5.0f);
    REQUIRE(session->setScene(scene).ok());
    Observer scope = scene.observers[0];
    scope.near_plane = 1e-30f;
    const auto one = session->evaluate(scope, Algorithm::FalseColor);
    REQUIRE_FALSE(one.ok());
    CHECK(one.error().kind == ErrorKind::BadInput);
    CHECK_MESSAGE(says(one.error(), "observer '" + scope.name + "': far / near"), one.error().message);
    const auto frame = session->evaluateFrame({scope}, Algorithm::FalseColor);
    REQUIRE_FALSE(frame.ok());
    CHECK(says(frame.error(), "raise near"));
    // The same observer with near at the limit draws the figure.
    scope.near_plane = float(double(scope.far_plane) / kMaxFarOverNear);
    const auto fine = session->evaluate(scope, Algorithm::FalseColor);
    REQUIRE_MESSAGE(fine.ok(), fine.error().message);
    CHECK(fine->targets[0].total > 0);
}

}  // TEST_SUITE
