// The pass planner: what a query draws and keeps for a scene, an observer and an algorithm, and
// what it leaves out and why. Pure CPU: no GL context.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include <synvis/default_scene.hpp>
#include "core/scene/mesh_primitives.hpp"
#include <synvis/observer.hpp>
#include "core/query/pass_planner.hpp"
#include "core/query/screen_rect.hpp"

using namespace synvis;

namespace {

// The thesis's eye: at z = -100 looking at the origin along +z, 60 degrees, 512x512.
Observer testEye() {
    Observer eye;
    eye.name = "eye";
    eye.eye = {0.0f, 0.0f, -100.0f};
    eye.look_at = glm::vec3(0.0f);
    return eye;
}

int addMesh(Scene& scene, MeshData mesh) {
    scene.meshes.push_back(std::move(mesh));
    return int(scene.meshes.size()) - 1;
}

int addMaterial(Scene& scene, const std::string& name, float alpha = 1.0f) {
    Material material;
    material.name = name;
    material.alpha = alpha;
    scene.materials.push_back(material);
    return int(scene.materials.size()) - 1;
}

int addObject(Scene& scene, const std::string& name, int mesh, int material, bool target,
              glm::vec3 at = glm::vec3(0.0f)) {
    Object object;
    object.name = name;
    object.mesh = mesh;
    object.material = material;
    object.target = target;
    object.model = glm::translate(glm::mat4(1.0f), at);
    scene.objects.push_back(object);
    return int(scene.objects.size()) - 1;
}

// A box of this size at `at`, with its own mesh.
int addBox(Scene& scene, const std::string& name, bool target, glm::vec3 at, glm::vec3 size = glm::vec3(2.0f),
           int material = -1) {
    if (material < 0) material = scene.materials.empty() ? addMaterial(scene, "grey") : 0;
    return addObject(scene, name, addMesh(scene, makeBox(size)), material, target, at);
}

// The world point on the plane z = 0 (square to the test eye's view) that projects to window
// position (x, y), in double so that sub-pixel shapes are placed to far better than 1e-4 pixel.
glm::vec3 worldAtPixel(const Observer& o, double x, double y) {
    const glm::dmat4 inverse = glm::inverse(glm::dmat4(o.projection()) * glm::dmat4(o.view()));
    const glm::dvec2 ndc(x / o.width * 2.0 - 1.0, y / o.height * 2.0 - 1.0);
    glm::dvec4 a = inverse * glm::dvec4(ndc, -1.0, 1.0), b = inverse * glm::dvec4(ndc, 1.0, 1.0);
    const glm::dvec3 p = glm::dvec3(a) / a.w, q = glm::dvec3(b) / b.w;
    return glm::vec3(p + (q - p) * (-p.z / (q.z - p.z)));
}

// A quad at z = 0 whose projection is exactly the window rectangle [x0, x1] x [y0, y1].
MeshData pixelQuad(const Observer& o, double x0, double y0, double x1, double y1) {
    MeshData quad;
    quad.name = "pixel quad";
    quad.positions = {worldAtPixel(o, x0, y0), worldAtPixel(o, x1, y0), worldAtPixel(o, x1, y1),
                      worldAtPixel(o, x0, y1)};
    quad.normals.assign(4, glm::vec3(0.0f, 0.0f, -1.0f));
    quad.indices = {0, 1, 2, 0, 2, 3};
    return quad;
}

int addPixelQuad(Scene& scene, const Observer& o, const std::string& name, double x0, double y0, double x1, double y1) {
    const int material = scene.materials.empty() ? addMaterial(scene, "grey") : 0;
    return addObject(scene, name, addMesh(scene, pixelQuad(o, x0, y0, x1, y1)), material, true);
}

// A square speck `size` pixels wide centred on window position (x, y).
int addSpeck(Scene& scene, const Observer& o, const std::string& name, double x, double y, double size = 0.3) {
    return addPixelQuad(scene, o, name, x - size / 2, y - size / 2, x + size / 2, y + size / 2);
}

int objectIndex(const Scene& scene, const std::string& name) {
    for (int i = 0; i < int(scene.objects.size()); ++i)
        if (scene.objects[std::size_t(i)].name == name) return i;
    FAIL("no object " << name);
    return -1;
}

const PlannedTarget& plannedFor(const PassPlan& plan, const Scene& scene, const std::string& name) {
    const int object = objectIndex(scene, name);
    for (const PlannedTarget& t : plan.targets)
        if (t.object == object) return t;
    FAIL("no planned target " << name);
    return plan.targets.front();
}

// Whether a left_out line names `what` and gives a reason containing `why`.
bool leftOut(const PassPlan& plan, const std::string& what, const std::string& why) {
    return std::any_of(plan.left_out.begin(), plan.left_out.end(), [&](const std::string& line) {
        return line.rfind(what + ": ", 0) == 0 && line.find(why, what.size()) != std::string::npos;
    });
}

bool leftOutAtAll(const PassPlan& plan, const std::string& what) {
    return std::any_of(plan.left_out.begin(), plan.left_out.end(),
                       [&](const std::string& line) { return line.rfind(what + ": ", 0) == 0; });
}

bool contains(const rhi::Rect& r, int x, int y) { return x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height; }

bool drawn(const PassPlan& plan, int object) {
    return std::find(plan.scene_draws.begin(), plan.scene_draws.end(), object) != plan.scene_draws.end();
}

// A wall in front of a target box: the simplest scene every algorithm has something to do in.
Scene wallAndTarget() {
    Scene scene;
    scene.observers.push_back(testEye());
    addMaterial(scene, "grey");
    addBox(scene, "wall", false, {3.0f, 0.0f, -40.0f}, {6.0f, 6.0f, 1.0f});
    addBox(scene, "figure", true, {0.0f, 0.0f, 0.0f}, {4.0f, 10.0f, 2.0f});
    return scene;
}

PassPlan plan(const Scene& scene, Algorithm algorithm, bool enabled = true) {
    PlanOptions options;
    options.enabled = enabled;
    return planPasses(scene, scene.observers.front(), algorithm, options);
}

}  // namespace

TEST_SUITE("planner") {

TEST_CASE("colour-based keeps shaded colours and plain depth buffers, no IDs") {
    const Scene scene = wallAndTarget();
    const PassPlan p = plan(scene, Algorithm::Color);
    CHECK(p.enabled);
    CHECK(p.scene_color);
    CHECK_FALSE(p.scene_id);
    CHECK_FALSE(p.scene_depth_texture);
    CHECK(p.target_only_pass);
    CHECK(p.target_only_color);
    CHECK(p.target_only_depth);  // the target's front surface, where it hides part of itself
    CHECK_FALSE(p.target_only_depth_texture);
    CHECK(leftOut(p, "whole-scene ID attachment", "color compares shaded colours, not IDs"));
    CHECK(leftOut(p, "depth textures", "plain depth buffer for occlusion"));
    CHECK_FALSE(leftOutAtAll(p, "whole-scene colour attachment"));
    CHECK_FALSE(leftOutAtAll(p, "target-only colour"));
}

TEST_CASE("false-colour keeps IDs only: no shaded colour, no target-only colour or depth") {
    const Scene scene = wallAndTarget();
    const PassPlan p = plan(scene, Algorithm::FalseColor);
    CHECK_FALSE(p.scene_color);
    CHECK(p.scene_id);
    CHECK_FALSE(p.scene_depth_texture);
    CHECK(p.target_only_pass);  // the target's ID alone, for its coverage
    CHECK_FALSE(p.target_only_color);
    CHECK_FALSE(p.target_only_depth);
    CHECK_FALSE(p.target_only_depth_texture);
    CHECK(leftOut(p, "whole-scene colour attachment", "false-color compares IDs"));
    CHECK(leftOut(p, "target-only colour", "only the target's ID, for coverage"));
    CHECK(leftOut(p, "target-only depth", "coverage"));
    CHECK(leftOut(p, "depth textures", "not depths"));
}

TEST_CASE("hazy where nothing can change a colour at the same depth compares as false-colour") {
    const Scene scene = wallAndTarget();  // opaque, no fog, no shadows
    const PassPlan p = plan(scene, Algorithm::Hazy);
    CHECK(p.compare_as == Algorithm::FalseColor);
    // The compare reads no colour, but hazy's detection levels need the apparent contrast, which is
    // measured in the shaded scene: the colour attachment is kept, and the plan says why.
    CHECK(p.scene_color);
    REQUIRE(p.kept.size() == 1);
    CHECK(p.kept[0].find("apparent contrast") != std::string::npos);
    CHECK(plan(scene, Algorithm::FalseColor).kept.empty());
    CHECK(p.scene_id);
    CHECK_FALSE(p.scene_depth_texture);
    CHECK_FALSE(p.target_only_color);
    CHECK_FALSE(p.target_only_depth_texture);
    CHECK(leftOut(p, "hazy's colours and depths", "no fog or shadow"));
    CHECK(plan(scene, Algorithm::Color).compare_as == Algorithm::Color);  // colour-based keeps its own test
    CHECK(planPasses(scene, scene.observers[0], Algorithm::Hazy, {false}).compare_as == Algorithm::Hazy);
}

TEST_CASE("hazy keeps colours and depth textures, no IDs, where fog, a pane or a shadow can change colours") {
    Scene scene = wallAndTarget();
    SUBCASE("fog") { scene.fog.density = 0.01f; }
    SUBCASE("a translucent pane") {
        addMaterial(scene, "glass");
        scene.materials.back().alpha = 0.5f;
        scene.objects[0].material = int(scene.materials.size()) - 1;  // the wall
    }
    SUBCASE("a shadow") {
        scene.lights.push_back({Light::Type::Directional, glm::vec3(0.5f), glm::vec3(0, -1, 0), true});
    }
    const PassPlan p = plan(scene, Algorithm::Hazy);
    CHECK(p.compare_as == Algorithm::Hazy);
    CHECK(p.scene_color);
    CHECK_FALSE(p.scene_id);
    CHECK(p.scene_depth_texture);
    CHECK(p.target_only_color);
    CHECK(p.target_only_depth);
    CHECK(p.target_only_depth_texture);
    CHECK(leftOut(p, "whole-scene ID attachment", "hazy compares shaded colours and depths, not IDs"));
    CHECK_FALSE(leftOutAtAll(p, "depth textures"));
}

TEST_CASE("blending only where a drawn object is translucent, and never for IDs") {
    Scene scene = wallAndTarget();
    SUBCASE("all opaque") {
        for (Algorithm a : allAlgorithms()) {
            CAPTURE(algorithmName(a));
            const PassPlan p = plan(scene, a);
            CHECK_FALSE(p.blending);
            CHECK(leftOut(p, "blending pass", "no drawn object is translucent (alpha < 1)"));
        }
    }
    SUBCASE("a translucent pane outside the view frustum does not count") {
        const int glass = addMaterial(scene, "glass", 0.3f);
        addBox(scene, "pane", false, {500.0f, 0.0f, 0.0f}, {4.0f, 4.0f, 0.1f}, glass);
        const PassPlan p = plan(scene, Algorithm::Hazy);
        CHECK_FALSE(p.blending);
        CHECK(leftOut(p, "blending pass", "no drawn object is translucent"));
        CHECK(leftOut(p, "object pane", "outside the view frustum"));
    }
    SUBCASE("a translucent pane in view") {
        const int glass = addMaterial(scene, "glass", 0.3f);
        addBox(scene, "pane", false, {0.0f, 0.0f, -20.0f}, {4.0f, 4.0f, 0.1f}, glass);
        CHECK(plan(scene, Algorithm::Color).blending);
        CHECK(plan(scene, Algorithm::Hazy).blending);
        const PassPlan ids = plan(scene, Algorithm::FalseColor);
        CHECK_FALSE(ids.blending);
        CHECK(leftOut(ids, "blending pass", "false-color writes IDs, which are never blended"));
    }
}

TEST_CASE("a shadow pass only for a directional light with shadows, casters in view or not") {
    Scene scene = wallAndTarget();
    const int glass = addMaterial(scene, "glass", 0.5f);
    const int pane = addBox(scene, "pane", false, {0.0f, 0.0f, -20.0f}, {4.0f, 4.0f, 0.1f}, glass);
    const int tower = addBox(scene, "tower", false, {0.0f, 0.0f, -300.0f}, {4.0f, 40.0f, 4.0f});  // behind the eye
    scene.lights.push_back({Light::Type::Ambient, glm::vec3(0.3f), glm::vec3(0, -1, 0), true});  // ambient: no shadow
    scene.lights.push_back({Light::Type::Directional, glm::vec3(0.7f), glm::vec3(0, -1, 0), false});

    SUBCASE("no light casts shadows") {
        const PassPlan p = plan(scene, Algorithm::Color);
        CHECK_FALSE(p.shadows);
        CHECK(p.shadow_casters.empty());
        CHECK(leftOut(p, "shadow pass", "no directional light casts shadows"));
    }
    SUBCASE("a directional light casts shadows") {
        scene.lights.back().shadows = true;
        for (Algorithm a : {Algorithm::Color, Algorithm::Hazy}) {
            CAPTURE(algorithmName(a));
            const PassPlan p = plan(scene, a);
            CHECK(p.shadows);
            CHECK_FALSE(leftOutAtAll(p, "shadow pass"));
            CHECK(std::count(p.shadow_casters.begin(), p.shadow_casters.end(), tower) == 1);
            CHECK(std::count(p.shadow_casters.begin(), p.shadow_casters.end(), pane) == 0);  // translucent
            CHECK(std::count(p.shadow_casters.begin(), p.shadow_casters.end(), objectIndex(scene, "figure")) == 1);
            CHECK_FALSE(drawn(p, tower));  // it shades the view without being in it
        }
        const PassPlan ids = plan(scene, Algorithm::FalseColor);
        CHECK_FALSE(ids.shadows);
        CHECK(ids.shadow_casters.empty());
        CHECK(leftOut(ids, "shadow pass", "false-color renders flat IDs"));
    }
}

TEST_CASE("the whole-scene pass draws what is in the view frustum and says why the rest is not drawn") {
    Scene scene = wallAndTarget();
    const int beside = addBox(scene, "wall7", false, {200.0f, 0.0f, 0.0f});
    const int above = addBox(scene, "roof", false, {0.0f, 200.0f, 0.0f});
    const int beyond = addBox(scene, "far hill", false, {0.0f, 0.0f, 6000.0f}, glm::vec3(10.0f));
    const int behind = addBox(scene, "bush", false, {0.0f, 0.0f, -150.0f});
    const int ground = addObject(scene, "ground", addMesh(scene, makeQuad(300.0f, 300.0f)), 0, false);
    scene.objects[std::size_t(ground)].model = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -9.0f, 0.0f)) *
                                               glm::rotate(glm::mat4(1.0f), glm::radians(-90.0f), glm::vec3(1, 0, 0));
    for (Algorithm a : allAlgorithms()) {
        CAPTURE(algorithmName(a));
        const PassPlan p = plan(scene, a);
        CHECK(p.scene_draws == std::vector<int>{0, 1, ground});  // the ground straddles the eye plane: drawn
        CHECK_FALSE(drawn(p, beside));
        CHECK(leftOut(p, "object wall7", "outside the view frustum"));
        CHECK(leftOut(p, "object roof", "outside the view frustum"));
        CHECK(leftOut(p, "object far hill", "outside the view frustum"));
        CHECK(leftOut(p, "object bush", "behind the eye"));
        CHECK_FALSE(drawn(p, above));
        CHECK_FALSE(drawn(p, beyond));
        CHECK_FALSE(drawn(p, behind));
    }
}

TEST_CASE("translucent objects are drawn after the opaque ones, far to near") {
    Scene scene;
    scene.observers.push_back(testEye());
    addMaterial(scene, "grey");
    const int glass = addMaterial(scene, "glass", 0.4f);
    const glm::vec3 pane(6.0f, 6.0f, 0.1f);
    const int near_pane = addBox(scene, "near pane", false, {0.0f, 0.0f, -60.0f}, pane, glass);
    const int wall = addBox(scene, "wall", false, {10.0f, 0.0f, 10.0f});
    const int far_pane = addBox(scene, "far pane", false, {0.0f, 0.0f, 40.0f}, pane, glass);
    const int figure = addBox(scene, "figure", true, {0.0f, 0.0f, 20.0f});
    const int mid_pane = addBox(scene, "mid pane", false, {3.0f, 0.0f, -10.0f}, pane, glass);
    const PassPlan p = plan(scene, Algorithm::Hazy);
    CHECK(p.scene_draws == std::vector<int>{wall, figure, far_pane, mid_pane, near_pane});
    CHECK(p.blending);
    // The unplanned run draws in the same order, so that both blend alike.
    CHECK(plan(scene, Algorithm::Hazy, false).scene_draws == p.scene_draws);
}

TEST_CASE("each target gets its slot among the targets and a conservative rectangle") {
    Scene scene = wallAndTarget();  // objects: wall, figure
    const Observer& eye = scene.observers.front();
    addBox(scene, "tree", false, {-5.0f, 0.0f, 10.0f});
    addBox(scene, "tank", true, {-20.0f, -5.0f, 30.0f}, {6.0f, 3.0f, 8.0f});
    const PassPlan p = plan(scene, Algorithm::Color);
    REQUIRE(p.targets.size() == 2);
    CHECK(p.targets[0].object == objectIndex(scene, "figure"));
    CHECK(p.targets[0].slot == 0);
    CHECK(p.targets[1].object == objectIndex(scene, "tank"));
    CHECK(p.targets[1].slot == 1);
    for (const PlannedTarget& t : p.targets) {
        const Object& object = scene.objects[std::size_t(t.object)];
        CAPTURE(object.name);
        CHECK(t.skip == SkipReason::None);
        REQUIRE_FALSE(t.rect.empty());
        CHECK(t.rect.area() < 512LL * 512LL / 4);  // limited to the target, not the view
        // Every pixel whose centre lies in the box's projection is inside the rectangle.
        const ScreenExtent e = screenExtent(meshBounds(scene.meshes[std::size_t(object.mesh)]),
                                            modelViewProjection(eye, object.model), eye.width, eye.height);
        REQUIRE_FALSE(e.straddles_eye);
        for (int y = 0; y < eye.height; ++y)
            for (int x = 0; x < eye.width; ++x)
                if (x + 0.5 >= e.x0 && x + 0.5 <= e.x1 && y + 0.5 >= e.y0 && y + 0.5 <= e.y1)
                    REQUIRE(contains(t.rect, x, y));
        // And the rectangle is the projection plus one pixel of margin, no more.
        CHECK(t.rect.x >= int(std::floor(e.x0)) - 1);
        CHECK(t.rect.x + t.rect.width <= int(std::ceil(e.x1)) + 1);
    }
}

TEST_CASE("a target straddling the eye plane is planned over the whole view") {
    Scene scene;
    scene.observers.push_back(testEye());
    addBox(scene, "convoy", true, {0.0f, -5.0f, -75.0f}, {2.0f, 2.0f, 150.0f});  // z from -150 to 0
    const PassPlan p = plan(scene, Algorithm::Color);
    REQUIRE(p.targets.size() == 1);
    CHECK(p.targets[0].skip == SkipReason::None);
    CHECK(p.targets[0].rect == rhi::Rect{0, 0, 512, 512});
}

TEST_CASE("a target partly off-screen has its rectangle clamped to the view") {
    Scene scene;
    const Observer eye = testEye();
    scene.observers.push_back(eye);
    addPixelQuad(scene, eye, "edge", -40.0, 100.3, 20.25, 130.5);
    const PassPlan p = plan(scene, Algorithm::FalseColor);
    REQUIRE(p.targets.size() == 1);
    CHECK(p.targets[0].rect == rhi::Rect{0, 99, 22, 33});
}

TEST_CASE("targets with no pixel centre to cover are skipped, with a margin toward drawing") {
    Scene scene;
    const Observer eye = testEye();
    scene.observers.push_back(eye);
    addSpeck(scene, eye, "on a centre", 300.5, 300.5);            // 0.3 px: covers exactly (300, 300)
    addSpeck(scene, eye, "on a corner", 100.0, 100.0);            // 0.35 px from every centre
    addPixelQuad(scene, eye, "sliver", 50.6, 20.0, 51.4, 90.0);   // 0.8 px wide, between two centre columns
    addPixelQuad(scene, eye, "just short", 200.5 + 1e-4, 40.2, 200.9, 40.8);  // 1e-4 px from (200, 40)'s centre
    addPixelQuad(scene, eye, "clearly short", 210.5 + 1e-2, 40.2, 210.9, 40.8);
    const PassPlan p = plan(scene, Algorithm::Color);

    const PlannedTarget& on_centre = plannedFor(p, scene, "on a centre");
    CHECK(on_centre.skip == SkipReason::None);
    CHECK(contains(on_centre.rect, 300, 300));
    CHECK(on_centre.rect.area() <= 16);
    CHECK(plannedFor(p, scene, "just short").skip == SkipReason::None);  // rounding could cover it: drawn
    for (const char* name : {"on a corner", "sliver", "clearly short"}) {
        CAPTURE(name);
        const PlannedTarget& t = plannedFor(p, scene, name);
        CHECK(t.skip == SkipReason::NoPixelCentre);
        CHECK(t.rect.empty());
        CHECK(leftOut(p, std::string("target ") + name, "covers no pixel centre"));
        CHECK_FALSE(drawn(p, t.object));  // it can write no pixel of the scene either
    }
}

TEST_CASE("a 32-target view where 28 targets cannot be seen plans exactly 4") {
    Scene scene;
    const Observer eye = testEye();
    scene.observers.push_back(eye);
    addMaterial(scene, "grey");
    // In view: a box, a patch, a target crossing the view's edge and a 0.3-pixel speck on a pixel centre.
    addBox(scene, "in view 0", true, {0.0f, 0.0f, 0.0f});
    addPixelQuad(scene, eye, "in view 1", 10.0, 10.0, 40.0, 30.0);
    addPixelQuad(scene, eye, "in view 2", -8.0, 400.0, 3.0, 420.0);
    addSpeck(scene, eye, "in view 3", 300.5, 300.5);
    int n = 0;
    const auto name = [&](const char* kind) { return std::string(kind) + " " + std::to_string(n++); };
    for (int i = 0; i < 10; ++i) {  // off-screen: beside, above, below and past the far plane
        const float s = float(i + 1);
        const glm::vec3 at[] = {{200.0f * s, 0, 0}, {-200.0f * s, 0, 0}, {0, 150.0f * s, 0}, {0, -150.0f * s, 0},
                                {0, 0, 6000.0f * s}};
        addBox(scene, name("off-screen"), true, at[i % 5]);
    }
    for (int i = 0; i < 9; ++i)  // behind the eye, some of them well inside the view's cone seen backwards
        addBox(scene, name("behind"), true, {float(i - 4) * 10.0f, float(i % 3) * 5.0f, -120.0f - float(i) * 20.0f});
    for (int i = 0; i < 9; ++i) {  // smaller than the gaps between pixel centres
        if (i % 3 == 2)
            addPixelQuad(scene, eye, name("sliver"), 60.6 + i * 20, 200.0, 61.4 + i * 20, 260.0);
        else
            addSpeck(scene, eye, name("speck"), 100.0 + i * 17, 450.0 + i);
    }
    REQUIRE(scene.targetIndices().size() == 32);

    const PassPlan p = plan(scene, Algorithm::FalseColor);
    REQUIRE(p.targets.size() == 32);
    int planned = 0, outside = 0, behind = 0, no_centre = 0;
    for (int slot = 0; slot < 32; ++slot) {
        const PlannedTarget& t = p.targets[std::size_t(slot)];
        CHECK(t.slot == slot);
        planned += t.skip == SkipReason::None;
        outside += t.skip == SkipReason::OutsideFrustum;
        behind += t.skip == SkipReason::BehindEye;
        no_centre += t.skip == SkipReason::NoPixelCentre;
        CHECK(t.rect.empty() == (t.skip != SkipReason::None));
    }
    CHECK(planned == 4);
    CHECK(outside == 10);
    CHECK(behind == 9);
    CHECK(no_centre == 9);
    for (int slot = 0; slot < 4; ++slot) CHECK(p.targets[std::size_t(slot)].skip == SkipReason::None);
    CHECK(contains(p.targets[3].rect, 300, 300));  // the speck on a pixel centre
    CHECK(p.targets[2].rect.x == 0);
    CHECK(p.scene_draws == std::vector<int>{0, 1, 2, 3});
    const auto target_lines = std::count_if(p.left_out.begin(), p.left_out.end(),
                                            [](const std::string& line) { return line.rfind("target ", 0) == 0; });
    CHECK(target_lines == 28);
}

TEST_CASE("a view with no target to draw has no target-only, compare or reduce passes") {
    Scene scene;
    scene.observers.push_back(testEye());
    addBox(scene, "wall", false, {0.0f, 0.0f, 0.0f});
    SUBCASE("no targets at all") {
        const PassPlan p = plan(scene, Algorithm::Color);
        CHECK_FALSE(p.target_only_pass);
        CHECK_FALSE(p.target_only_color);
        CHECK(leftOut(p, "target-only, compare and reduce passes", "the scene has no targets"));
    }
    SUBCASE("every target behind the eye") {
        addBox(scene, "ghost", true, {0.0f, 0.0f, -200.0f});
        const PassPlan p = plan(scene, Algorithm::Hazy);
        CHECK_FALSE(p.target_only_pass);
        CHECK_FALSE(p.target_only_depth_texture);
        CHECK(p.scene_draws == std::vector<int>{0});
        CHECK(leftOut(p, "target ghost", "behind the eye"));
        CHECK(leftOut(p, "target-only, compare and reduce passes", "no target can cover a pixel centre"));
    }
}

TEST_CASE("the unplanned run keeps everything and draws every target over the whole view") {
    Scene scene = wallAndTarget();
    const int glass = addMaterial(scene, "glass", 0.5f);
    addBox(scene, "pane", false, {500.0f, 0.0f, 0.0f}, glm::vec3(1.0f), glass);  // outside the frustum
    addBox(scene, "ghost", true, {0.0f, 0.0f, -200.0f});                         // behind the eye
    for (Algorithm a : allAlgorithms()) {
        CAPTURE(algorithmName(a));
        const PassPlan p = plan(scene, a, false);
        CHECK_FALSE(p.enabled);
        CHECK(p.scene_color);
        CHECK(p.scene_id);
        CHECK(p.scene_depth_texture);
        CHECK(p.target_only_pass);
        CHECK(p.target_only_color);
        CHECK(p.target_only_depth);
        CHECK(p.target_only_depth_texture);
        CHECK(p.blending);
        CHECK_FALSE(p.shadows);  // no light casts shadows: there is no shadow map to render
        CHECK(p.scene_draws.size() == scene.objects.size());
        REQUIRE(p.targets.size() == 2);
        for (const PlannedTarget& t : p.targets) {
            CHECK(t.skip == SkipReason::None);
            CHECK(t.rect == rhi::Rect{0, 0, 512, 512});
        }
        CHECK(p.left_out.empty());
    }
}

TEST_CASE("the default scene: every object drawn, the figure limited to its rectangle") {
    const Scene scene = defaultScene(5.0f);
    const PassPlan p = planPasses(scene, scene.observers.front(), Algorithm::Color, {});
    CHECK(p.scene_draws == std::vector<int>{0, 1, 2, 3});
    CHECK_FALSE(p.blending);
    CHECK_FALSE(p.shadows);
    const PlannedTarget& figure = plannedFor(p, scene, "figure");
    CHECK(figure.skip == SkipReason::None);
    CHECK(figure.rect.area() > 0);
    CHECK(figure.rect.area() < 60 * 100);
    CHECK(contains(figure.rect, 256, 256));
}

TEST_CASE("explainPlan lists the passes in order and every thing left out") {
    Scene scene = wallAndTarget();
    addBox(scene, "wall7", false, {300.0f, 0.0f, 0.0f});
    addBox(scene, "ghost", true, {0.0f, 0.0f, -200.0f});
    scene.lights.push_back({Light::Type::Directional, glm::vec3(0.7f), glm::vec3(0, -1, 0), true});
    for (Algorithm a : allAlgorithms()) {
        for (bool enabled : {true, false}) {
            CAPTURE(algorithmName(a));
            CAPTURE(enabled);
            const PassPlan p = plan(scene, a, enabled);
            const std::string text = explainPlan(p, scene, scene.observers.front(), a);
            CAPTURE(text);
            CHECK(text.find(algorithmName(a)) != std::string::npos);
            const std::size_t whole = text.find(". whole scene: ");
            const std::size_t alone = text.find(". target figure alone in ");
            const std::size_t compare = text.find(". compare figure");
            const std::size_t reduce = text.find(". reduce figure");
            REQUIRE(whole != std::string::npos);
            REQUIRE(alone != std::string::npos);
            REQUIRE(compare != std::string::npos);
            REQUIRE(reduce != std::string::npos);
            CHECK(whole < alone);
            CHECK(alone < compare);
            CHECK(compare < reduce);
            CHECK((text.find("shadow map") != std::string::npos) == p.shadows);
            CHECK((text.find("left out:") != std::string::npos) == !p.left_out.empty());
            for (const std::string& line : p.left_out) CHECK(text.find(line) != std::string::npos);
            if (enabled) CHECK(text.find("ghost alone") == std::string::npos);
        }
    }
}

TEST_CASE("screenRect keeps its contract") {
    const MeshData box = makeBox(glm::vec3(2.0f));
    const Observer eye = testEye();
    const auto at = [&](glm::vec3 p) { return modelViewProjection(eye, glm::translate(glm::mat4(1.0f), p)); };
    CHECK(screenRect(box, at({0, 0, -150}), 512, 512).empty());   // behind the eye
    CHECK(screenRect(box, at({300, 0, 0}), 512, 512).empty());    // beside the view
    CHECK(screenRect(box, at({0, 0, 6000}), 512, 512).empty());   // past the far plane
    const rhi::Rect r = screenRect(box, at({0, 0, 0}), 512, 512);
    CHECK(contains(r, 255, 255));
    CHECK(contains(r, 256, 256));
    CHECK(r.area() < 20 * 20);
    CHECK(screenRect(MeshData{}, at({0, 0, 0}), 512, 512).empty());
    const ScreenExtent behind = screenExtent(meshBounds(box), at({0, 0, -150}), 512, 512);
    CHECK(behind.behind_eye);
    CHECK(behind.outside_frustum);
}

}  // TEST_SUITE
