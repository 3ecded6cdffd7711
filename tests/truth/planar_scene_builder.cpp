// The synvis Scene of a PlanarScene. Kept apart from the truth's geometry (analytic_truth.cpp): this
// file only says how the library is to draw the shapes, with the library's own primitives.
#include <glm/gtc/matrix_transform.hpp>

#include "core/scene/mesh_primitives.hpp"
#include "tests/truth/analytic_truth.hpp"

namespace synvis::truth {

namespace {

// Target colours far apart in every channel from each other and from the obstacle colour under any
// of the scene's light levels, so the colour-based algorithm never mistakes one for another.
const glm::vec3 kTargetColors[] = {{0.90f, 0.25f, 0.05f}, {0.10f, 0.85f, 0.15f}, {0.95f, 0.90f, 0.05f},
                                   {0.85f, 0.10f, 0.85f}};
const glm::vec3 kObstacleColor{0.20f, 0.30f, 0.75f};

glm::mat4 modelMatrix(const PlanarShape& shape) {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(shape.centre));
    m = glm::rotate(m, glm::radians(float(shape.rotation_deg.z)), glm::vec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(float(shape.rotation_deg.y)), glm::vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(float(shape.rotation_deg.x)), glm::vec3(1, 0, 0));
    return m;
}

}  // namespace

std::vector<Light> plainLights() {
    Light ambient;
    ambient.type = Light::Type::Ambient;
    ambient.color = glm::vec3(0.35f);
    Light sun;
    sun.type = Light::Type::Directional;
    sun.direction = {-1.0f, -2.0f, -1.5f};
    sun.color = glm::vec3(0.65f);
    return {ambient, sun};
}

Scene toSynvisScene(const PlanarScene& planar) {
    Scene scene;
    scene.source = "<planar truth scene>";
    scene.background = {0.5f, 0.5f, 0.5f};

    Material obstacle;
    obstacle.name = "obstacle";
    obstacle.color = kObstacleColor;
    scene.materials.push_back(obstacle);

    int target_count = 0;
    for (const PlanarShape& shape : planar.shapes) {
        const glm::vec3 full = glm::vec3(shape.half_extents) * 2.0f;
        MeshData mesh = shape.kind == PlanarShape::Kind::Box ? makeBox(full) : makeQuad(full.x, full.y);
        mesh.name = shape.name;
        scene.meshes.push_back(std::move(mesh));

        Object object;
        object.name = shape.name;
        object.mesh = int(scene.meshes.size()) - 1;
        object.target = shape.target;
        object.model = modelMatrix(shape);
        object.material = 0;
        if (shape.target) {
            const int palette = int(sizeof(kTargetColors) / sizeof(kTargetColors[0]));
            Material m;
            m.name = shape.name;
            m.color = kTargetColors[target_count++ % palette];
            scene.materials.push_back(m);
            object.material = int(scene.materials.size()) - 1;
        }
        scene.objects.push_back(std::move(object));
    }

    scene.lights = plainLights();
    scene.observers = {planar.observer};
    return scene;
}

}  // namespace synvis::truth
