#include "examples/synvis/accuracy_suite.hpp"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>

#include <synvis/default_scene.hpp>
#include <synvis/scene_file.hpp>

#include "core/scene/image_io.hpp"
#include "core/scene/mesh_primitives.hpp"
#include "core/scene/obj_loader.hpp"
#include "core/query/screen_rect.hpp"

namespace synvis::cli {

int addMaterial(Scene& scene, const char* name, glm::vec3 color, int texture) {
    Material m;
    m.name = name;
    m.color = color;
    m.texture = texture;
    scene.materials.push_back(m);
    return int(scene.materials.size()) - 1;
}

void addObject(Scene& scene, std::string name, MeshData mesh, int material, bool target, const glm::mat4& model) {
    scene.meshes.push_back(std::move(mesh));
    Object o;
    o.name = std::move(name);
    o.mesh = int(scene.meshes.size()) - 1;
    o.material = material;
    o.target = target;
    o.model = model;
    scene.objects.push_back(o);
}

void addLights(Scene& scene) {
    scene.background = {0.55f, 0.65f, 0.78f};
    scene.lights.push_back({Light::Type::Ambient, glm::vec3(0.35f), glm::vec3(0, -1, 0), false});
    scene.lights.push_back(
        {Light::Type::Directional, glm::vec3(0.65f), glm::normalize(glm::vec3(-1.0f, -2.0f, 1.5f)), false});
}

namespace {
glm::mat4 at(glm::vec3 position) { return glm::translate(glm::mat4(1.0f), position); }
}  // namespace

glm::mat4 placeMesh(const MeshData& mesh, glm::vec3 position, float size, float yaw_deg) {
    const Bounds b = meshBounds(mesh);
    const glm::vec3 extent = b.hi - b.lo;
    const float scale = size / std::max(extent.x, std::max(extent.y, extent.z));
    glm::mat4 m = glm::rotate(at(position), glm::radians(yaw_deg), glm::vec3(0, 1, 0));
    m = glm::scale(m, glm::vec3(scale));
    return glm::translate(m, -b.centre());
}

namespace {

// A 512 x 512 eye; the suite renders it at each size of the sweep.
Observer eyeAt(glm::vec3 eye, glm::vec3 look_at, float fov_y_deg, float near_plane, float far_plane) {
    Observer o;
    o.eye = eye;
    o.look_at = look_at;
    o.fov_y_deg = fov_y_deg;
    o.width = o.height = 512;
    o.near_plane = near_plane;
    o.far_plane = far_plane;
    return o;
}

// Figures 6 x 18 x 2 from 150 to 1800 units away, two of them half behind a wall: at 32 x 32 the
// farthest is under a pixel, at 2048 x 2048 it is about 35 pixels tall.
Scene farScene() {
    Scene scene;
    scene.source = "<far small targets>";
    const int ground = addMaterial(scene, "ground", {0.48f, 0.36f, 0.18f});
    const int sky = addMaterial(scene, "sky", {0.55f, 0.65f, 0.78f});
    const int concrete = addMaterial(scene, "concrete", {0.62f, 0.62f, 0.60f});
    const int khaki = addMaterial(scene, "khaki", {0.20f, 0.38f, 0.10f});
    addObject(scene, "ground", makeQuad(8000, 8000), ground, false,
              glm::rotate(at({0, -9, 0}), glm::radians(-90.0f), glm::vec3(1, 0, 0)));
    addObject(scene, "backdrop", makeQuad(8000, 3000), sky, false,
              glm::rotate(at({0, 0, 3000}), glm::radians(180.0f), glm::vec3(0, 1, 0)));
    struct Placement {
        const char* name;
        float x, distance;
        bool half_hidden;
    };
    const Placement placements[] = {{"far_150", -20, 150, false},
                                    {"far_400_half", 40, 400, true},
                                    {"far_900", -90, 900, false},
                                    {"far_1800_half", 150, 1800, true}};
    for (const Placement& p : placements) {
        const float z = p.distance - 100.0f;  // the eye is at z = -100
        addObject(scene, p.name, makeBox({6, 18, 2}), khaki, true, at({p.x, 0, z}));
        // A wall 10 units nearer, covering the target's +x half (the eye's left half).
        if (p.half_hidden) addObject(scene, std::string("wall_") + p.name, makeBox({8, 24, 1}), concrete, false,
                                     at({p.x + 4.0f, 0, z - 10.0f}));
    }
    addLights(scene);
    scene.observers.push_back(eyeAt({0, 2, -100}, {0, 0, 1000}, 30.0f, 1.0f, 5000.0f));
    return scene;
}

// The Stanford bunny behind a crate and the textured Spot behind a fence, side by side.
Result<Scene> modelScene(const std::string& dir) {
    Result<MeshData> bunny = loadObjMesh(dir + "/stanford-bunny.obj");
    if (!bunny) return bunny.error();
    Result<MeshData> spot = loadObjMesh(dir + "/spot.obj");
    if (!spot) return spot.error();
    Result<Image> texture = loadImageRgba8(dir + "/spot_texture.png");
    if (!texture) return texture.error();
    Scene scene;
    scene.source = "<bunny and spot behind obstacles>";
    scene.images.push_back(std::move(*texture));
    const glm::mat4 bunny_place = placeMesh(*bunny, {14, 0, 0}, 20.0f, 200.0f);
    const glm::mat4 spot_place = placeMesh(*spot, {-14, 0, 0}, 20.0f, 100.0f);
    addObject(scene, "bunny", std::move(*bunny), addMaterial(scene, "fur", {0.80f, 0.62f, 0.40f}), true, bunny_place);
    addObject(scene, "spot", std::move(*spot), addMaterial(scene, "spot", glm::vec3(1.0f), 0), true, spot_place);
    addObject(scene, "crate", makeBox({10, 14, 4}), addMaterial(scene, "crate", {0.20f, 0.30f, 0.75f}), false,
              at({7.0f, -4.0f, -18.0f}));
    addObject(scene, "fence", makeQuad(9.0f, 30.0f), addMaterial(scene, "fence", {1.0f, 0.0f, 1.0f}), false,
              at({-20.0f, 0.0f, -15.0f}));
    addLights(scene);
    scene.observers.push_back(eyeAt({0.0f, 6.0f, -70.0f}, {0.0f, 0.0f, 0.0f}, 45.0f, 0.5f, 1000.0f));
    return scene;
}

}  // namespace

std::vector<AccuracyScene> accuracySuite(const SuiteOptions& options, std::vector<std::string>& skipped) {
    std::vector<AccuracyScene> suite;
    suite.push_back({"default", defaultScene(5.0f)});  // the figure half behind the wall
    if (options.quick) return suite;
    suite.push_back({"far", farScene()});
    if (options.scenes_dir.empty()) {
        skipped.push_back("effects: docs/scenes/effects.json not found (give --data DIR)");
    } else if (Result<Scene> effects = loadSceneFile(options.scenes_dir + "/effects.json"); effects) {
        effects->observers.resize(1);
        suite.push_back({"effects", std::move(*effects)});
    } else {
        skipped.push_back("effects: " + effects.error().message);
    }
    if (options.models_dir.empty()) {
        skipped.push_back("models: data/models not found (give --models DIR)");
    } else if (Result<Scene> models = modelScene(options.models_dir); models) {
        suite.push_back({"models", std::move(*models)});
    } else {
        skipped.push_back("models: " + models.error().message);
    }
    return suite;
}

}  // namespace synvis::cli
