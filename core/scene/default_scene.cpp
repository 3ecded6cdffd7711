#include <synvis/default_scene.hpp>

#include <synvis/scene_file.hpp>

#include "core/scene/mesh_primitives.hpp"

// Where the figure is hidden. The wall spans x in [2, 14], y in [-7, 7], z in [-41, -39]; the
// figure x in [-2.825, 2.825], y in [-9, 9], z in [-0.975, 0.975]. A figure point (x, y, 0) seen
// from (ex, 0, -100) is behind the wall when its ray crosses z = -40 (60% of the way) inside it:
//   2 <= ex + 0.6 (x - ex) <= 14   and   |0.6 y| <= 7   (0.6 * 9 = 5.4: height never saves it).
// ex = 0:  0.6 x <= 0.6 * 2.825 = 1.70 < 2 (1.74 for the arm's near corner x = 2.825, z = -0.725
//          seen past the wall's far face z = -39): nothing hidden, the whole figure is visible.
// ex = 5:  5 + 0.6 (x - 5) >= 2  <=>  x >= 0: the half x >= 0 is hidden (the wall's near face
//          z = -41 moves the edge to x = -0.08), and the figure is symmetric: about half hidden.
// ex = 20: x = -2.825 gives 20 - 0.6 * 22.825 = 6.31 and x = 2.825 gives 9.70, both in [2, 14]:
//          all hidden, as for ex from about (2 + 1.70) / 0.4 = 9.2 to (14 - 1.70) / 0.4 = 30.8.
// One ray per pixel centre agrees: 1322 figure pixels at ex = 0, all visible; 661 of 1322 hidden
// at ex = 5; all 1366 hidden at ex = 20.
// Screen x = 256 - 443.4 x / (z + 100) at ex = 0 (443.4 = 256 / tan 30; world +x is screen left).
// The figure's sizes were searched so that each of its edges projects at least 0.044 pixel from
// every pixel centre at ex = 0 and 5 (0.028 at ex = 20); the wall's left edges, the ones that cross
// the figure, stay 0.037 away. So exact ground-truth counts do not hinge on rounding. (The wall's
// far right edge, x = 14, passes 0.0015 pixel from centres at ex = 5; it covers no figure pixel.)

namespace synvis {
namespace {

// Dark green-khaki, against a blue-grey backdrop, olive-brown ground and grey concrete: the hues
// differ enough that no two shading levels in [0.35, 1] make any pair agree within 2/255.
constexpr glm::vec3 kBackdropColor{0.55f, 0.65f, 0.78f};
constexpr glm::vec3 kGroundColor{0.48f, 0.36f, 0.18f};
constexpr glm::vec3 kObstacleColor{0.62f, 0.62f, 0.60f};
constexpr glm::vec3 kFigureColor{0.20f, 0.38f, 0.10f};

struct FigurePart {
    glm::vec3 centre;
    glm::vec3 size;
};

// Feet at y = -9 (on the ground), head top at y = 9; parts touch, so the outline is one piece.
// The odd-looking sizes keep edges off pixel centres (see the top of this file).
constexpr FigurePart kFigureParts[] = {
    // Legs: x in [-1.55, -0.2] and [0.2, 1.55], y in [-9, -0.95].
    {{-0.875f, -4.975f, 0.0f}, {1.35f, 8.05f, 1.2f}},
    {{0.875f, -4.975f, 0.0f}, {1.35f, 8.05f, 1.2f}},
    // Torso: x in [-1.775, 1.775], y in [-0.95, 6.1].
    {{0.0f, 2.575f, 0.0f}, {3.55f, 7.05f, 1.95f}},
    // Head: y in [6.1, 9].
    {{0.0f, 7.55f, 0.0f}, {1.7f, 2.9f, 1.5f}},
    // Arms, hanging beside the torso: x in [-2.825, -1.775] and [1.775, 2.825], y in [-0.5, 6.05].
    {{-2.3f, 2.775f, 0.0f}, {1.05f, 6.55f, 1.45f}},
    {{2.3f, 2.775f, 0.0f}, {1.05f, 6.55f, 1.45f}},
};

MeshData makeFigure() {
    MeshData figure;
    for (const FigurePart& part : kFigureParts) appendTranslated(figure, makeBox(part.size), part.centre);
    figure.name = "figure";
    return figure;
}

int addMesh(Scene& scene, MeshData mesh, const char* name) {
    mesh.name = name;
    scene.meshes.push_back(std::move(mesh));
    return int(scene.meshes.size()) - 1;
}

int addMaterial(Scene& scene, const char* name, glm::vec3 color) {
    Material material;
    material.name = name;
    material.color = color;
    scene.materials.push_back(material);
    return int(scene.materials.size()) - 1;
}

void addObject(Scene& scene, const char* name, int mesh, int material, bool target, const glm::mat4& model) {
    Object object;
    object.name = name;
    object.mesh = mesh;
    object.material = material;
    object.target = target;
    object.model = model;
    scene.objects.push_back(object);
}

}  // namespace

Scene defaultScene(float eye_x) {
    Scene scene;
    scene.source = "<built-in default>";
    const glm::vec3 one(1.0f), none(0.0f);

    const int quad = addMesh(scene, makeQuad(300.0f, 300.0f), "quad");
    const int wall = addMesh(scene, makeBox({12.0f, 14.0f, 2.0f}), "wall");
    const int figure = addMesh(scene, makeFigure(), "figure");

    const int sky = addMaterial(scene, "backdrop", kBackdropColor);
    const int earth = addMaterial(scene, "ground", kGroundColor);
    const int concrete = addMaterial(scene, "concrete", kObstacleColor);
    const int khaki = addMaterial(scene, "khaki", kFigureColor);

    // Turned 180 degrees about Y so that its normal (+Z) faces the eye (-Z).
    addObject(scene, "backdrop", quad, sky, false, modelMatrix({0, 0, 60}, {0, 180, 0}, one));
    // -90 degrees about X turns the quad's +Z normal to +Y.
    addObject(scene, "ground", quad, earth, false, modelMatrix({0, -9, 0}, {-90, 0, 0}, one));
    addObject(scene, "obstacle", wall, concrete, false, modelMatrix({8, 0, -40}, none, one));
    addObject(scene, "figure", figure, khaki, true, glm::mat4(1.0f));

    // From the upper left front as the eye sees it (world +x is the eye's left).
    scene.lights.push_back({Light::Type::Ambient, glm::vec3(0.35f), glm::vec3(0, -1, 0), false});
    scene.lights.push_back(
        {Light::Type::Directional, glm::vec3(0.65f), glm::normalize(glm::vec3(-1.0f, -2.0f, 1.5f)), false});

    Observer eye;
    eye.name = "eye";
    eye.eye = {eye_x, 0.0f, -100.0f};
    eye.look_at = glm::vec3(0.0f);
    eye.up = {0.0f, 1.0f, 0.0f};
    eye.fov_y_deg = 60.0f;
    eye.width = 512;
    eye.height = 512;
    eye.near_plane = 0.1f;
    eye.far_plane = 5000.0f;
    scene.observers.push_back(eye);
    return scene;
}

}  // namespace synvis
