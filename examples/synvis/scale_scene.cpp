#include "examples/synvis/scale_scene.hpp"

#include <cmath>
#include <filesystem>

#include <glm/gtc/constants.hpp>

#include <synvis/scene_file.hpp>

#include "core/scene/mesh_primitives.hpp"
#include "core/scene/obj_loader.hpp"

namespace synvis::cli {
namespace {

// A small linear congruential generator: the same numbers from the same seed on every platform
// (std:: distributions are not specified bit for bit).
class Dice {
public:
    explicit Dice(unsigned seed) : state_(seed * 2654435761u + 1u) {}
    float uniform(float lo, float hi) {
        state_ = state_ * 1664525u + 1013904223u;
        return lo + (hi - lo) * float(state_ >> 8) / float(1u << 24);
    }

private:
    unsigned state_;
};

constexpr float kFigureHeight = 1.8f;

// The model standing on y = 0, centred in x and z, kFigureHeight tall.
glm::mat4 standUp(const MeshData& mesh) {
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const glm::vec3& p : mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    const float scale = kFigureHeight / std::max(hi.y - lo.y, 1e-6f);
    const glm::vec3 centre = 0.5f * (lo + hi);
    return modelMatrix({0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, glm::vec3(scale)) *
           modelMatrix({-centre.x, -lo.y, -centre.z}, {0.0f, 0.0f, 0.0f}, glm::vec3(1.0f));
}

}  // namespace

std::vector<std::string> scaleSceneModels(const std::string& dir) {
    std::vector<std::string> found;
    for (const char* name : {"stanford-bunny.obj", "spot.obj", "suzanne.obj", "cow.obj", "teapot.obj"}) {
        const std::filesystem::path path = std::filesystem::path(dir) / name;
        if (std::filesystem::is_regular_file(path)) found.push_back(path.string());
    }
    return found;
}

Result<Scene> makeScaleScene(const ScaleSceneOptions& o) {
    if (o.observers < 1 || o.targets < 0 || o.walls < 0 || o.width < 1 || o.height < 1)
        return badInput("scale scene: observers >= 1, targets >= 0, walls >= 0 and a view of at least 1x1");
    Scene scene;
    scene.source = "<scale scene: " + std::to_string(o.observers) + " observers, " + std::to_string(o.targets) +
                   " targets, " + std::to_string(o.walls) + " walls>";
    scene.meshes.push_back(makeQuad(8.0f * o.arena_radius, 8.0f * o.arena_radius));
    scene.meshes.back().name = "ground";
    scene.meshes.push_back(makeBox({6.0f, 3.0f, 0.3f}));
    scene.meshes.back().name = "wall";
    std::vector<std::pair<int, glm::mat4>> figures;  // mesh, its stand-up matrix
    if (o.target_models.empty()) {
        scene.meshes.push_back(makeBox({0.8f, kFigureHeight, 0.8f}));
        scene.meshes.back().name = "box";
        figures.push_back({2, modelMatrix({0.0f, 0.5f * kFigureHeight, 0.0f}, {0, 0, 0}, glm::vec3(1.0f))});
    } else {
        for (const std::string& path : o.target_models) {
            Result<MeshData> mesh = loadObjMesh(path);
            if (!mesh) return mesh.error();
            figures.push_back({int(scene.meshes.size()), standUp(*mesh)});
            scene.meshes.push_back(std::move(*mesh));
        }
    }
    scene.materials = {{"ground", {0.35f, 0.45f, 0.25f}}, {"wall", {0.6f, 0.58f, 0.55f}},
                       {"figure", {0.55f, 0.35f, 0.2f}}};
    scene.lights = {{Light::Type::Ambient, glm::vec3(0.35f)},
                    {Light::Type::Directional, glm::vec3(0.65f), glm::normalize(glm::vec3(-1.0f, -2.0f, -0.5f))}};
    scene.objects.push_back({"ground", 0, 0, false, modelMatrix({0, 0, 0}, {-90.0f, 0, 0}, glm::vec3(1.0f))});

    Dice dice(o.seed);
    const float r = o.arena_radius;
    for (int i = 0; i < o.walls; ++i) {
        const float angle = dice.uniform(0.0f, 360.0f);
        const float radius = r * std::sqrt(dice.uniform(0.05f, 1.0f));
        const float a = glm::radians(dice.uniform(0.0f, 360.0f));
        scene.objects.push_back({"wall " + std::to_string(i), 1, 1, false,
                                 modelMatrix({radius * std::cos(a), 1.5f, radius * std::sin(a)}, {0, angle, 0},
                                             glm::vec3(1.0f))});
    }
    for (int i = 0; i < o.targets; ++i) {
        const auto& [mesh, stand] = figures[std::size_t(i) % figures.size()];
        const float radius = r * std::sqrt(dice.uniform(0.0f, 1.0f));
        const float a = glm::radians(dice.uniform(0.0f, 360.0f));
        const glm::mat4 place =
            modelMatrix({radius * std::cos(a), 0.0f, radius * std::sin(a)}, {0, dice.uniform(0.0f, 360.0f), 0},
                        glm::vec3(1.0f));
        scene.objects.push_back({"target " + std::to_string(i), mesh, 2, true, place * stand});
    }
    for (int i = 0; i < o.observers; ++i) {
        Observer& observer = scene.observers.emplace_back();
        const float a = glm::two_pi<float>() * (float(i) + 0.5f) / float(o.observers);
        observer.name = "observer " + std::to_string(i);
        observer.eye = {1.25f * r * std::cos(a), 1.7f, 1.25f * r * std::sin(a)};
        observer.look_at = {dice.uniform(-0.2f, 0.2f) * r, 0.9f, dice.uniform(-0.2f, 0.2f) * r};
        observer.fov_y_deg = 60.0f;
        observer.width = o.width;
        observer.height = o.height;
        observer.near_plane = 0.1f;
        observer.far_plane = 10.0f * r;
        observer.range = o.range;
    }
    return scene;
}

}  // namespace synvis::cli
