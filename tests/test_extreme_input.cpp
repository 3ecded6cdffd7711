// Input at the edges that used to be misread without a word: numbers an OBJ parser turns into 0, and
// a near plane so small that 24-bit depth puts every surface at the far plane (nothing drawn, every
// target "not seen"). Both are refused, naming the file and line or the JSON path, and the limit.
#include <doctest/doctest.h>

#include <string>

#include <synvis/default_scene.hpp>
#include <synvis/observer.hpp>
#include <synvis/scene_file.hpp>
#include <synvis/session.hpp>

#include "core/query/session_access.hpp"
#include "core/rhi/device_declaration.hpp"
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

TEST_CASE("far / near up to 2^24 can be drawn; deeper is a problem naming the limit and the near that would do") {
    CHECK(depthRangeProblem(0.1, 5000.0).empty());
    CHECK(depthRangeProblem(1.0, kMaxFarOverNear).empty());
    const std::string deep = depthRangeProblem(1e-30, 100.0);
    CHECK(deep.find("far / near = 1e+32") != std::string::npos);
    CHECK(deep.find("2^24") != std::string::npos);
    CHECK(deep.find("5.96046e-06") != std::string::npos);  // 100 / 2^24
    CHECK_FALSE(depthRangeProblem(0.0, 1.0).empty());
    CHECK_FALSE(depthRangeProblem(2.0, 1.0).empty());
    // A scene file may ask for it: the query pulls near in to what it draws before judging.
    CHECK(parseSceneJson(sceneWithNear("1e-30", "100"), "", "scope.json").ok());
}

}  // TEST_SUITE

TEST_SUITE("library-gl") {

TEST_CASE("near 1e-30: fitted to what is drawn it counts as near 0.1 does; where nothing lets it be fitted, refused") {
    SKIP_WITHOUT_GL();
    std::unique_ptr<Session> session = synvis::testing::requireSession("auto", "auto");
    // A box 4.5 to 5.5 m out, alone: near is pulled out to just short of it.
    const Result<Scene> box = parseSceneJson(sceneWithNear("1e-30", "100"), "", "scope.json");
    const Result<Scene> plain = parseSceneJson(sceneWithNear("0.1", "100"), "", "plain.json");
    REQUIRE(box.ok());
    REQUIRE(plain.ok());
    for (Algorithm algorithm : {Algorithm::FalseColor, Algorithm::Color}) {
        REQUIRE(session->setScene(*plain).ok());
        const auto expected = session->evaluate(plain->observers[0], algorithm);
        REQUIRE(session->setScene(*box).ok());
        const auto one = session->evaluate(box->observers[0], algorithm);
        const auto frame = session->evaluateFrame(box->observers, algorithm);
        REQUIRE(expected.ok());
        REQUIRE_MESSAGE(one.ok(), one.error().message);
        REQUIRE_MESSAGE(frame.ok(), frame.error().message);
        CHECK(expected->targets[0].total == 144);  // the box's face: 12 x 12 pixels
        CHECK(one->targets[0].total == expected->targets[0].total);
        CHECK(one->targets[0].visible == expected->targets[0].visible);
        CHECK(frame->observers[0].targets[0].visible == expected->targets[0].visible);
    }
    CHECK(session->explain(box->observers[0], Algorithm::FalseColor).find("depth range: near") != std::string::npos);

    // The default scene's ground runs under the eye: nothing to fit near to, so it is refused.
    const Scene scene = defaultScene(5.0f);
    REQUIRE(session->setScene(scene).ok());
    Observer scope = scene.observers[0];
    scope.near_plane = 1e-30f;
    const auto refused = session->evaluate(scope, Algorithm::FalseColor);
    REQUIRE_FALSE(refused.ok());
    CHECK(refused.error().kind == ErrorKind::BadInput);
    CHECK_MESSAGE(says(refused.error(), "observer '" + scope.name + "'"), refused.error().message);
    CHECK(says(refused.error(), "raise near"));
    const auto refused_frame = session->evaluateFrame({scope}, Algorithm::FalseColor);
    REQUIRE_FALSE(refused_frame.ok());
    // Past 2^24 for 24-bit depth; past 2^100 for reversed float depth (fbo-mrt where it has it).
    const bool reversed = SessionAccess::device(*session).declaration().scene_depth == DepthFormat::ReversedFloat32;
    CHECK_MESSAGE(says(refused_frame.error(), reversed ? "2^100" : "2^24"), refused_frame.error().message);
}

}  // TEST_SUITE
