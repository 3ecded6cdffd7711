#include "core/scene/bench_scenes.hpp"

#include <algorithm>
#include <string>

#include <synvis/default_scene.hpp>
#include <synvis/scene_file.hpp>

namespace synvis {
namespace {

// Feet on the ground (the figure mesh stands on y = -9 at the origin), positions (x, z). From the
// eye at (0, 0, -100) a point (x, z) lies behind the wall (x in [2, 14] at z = -40) when
// 2 <= x * 60 / (z + 100) <= 14: so (6, -20) and (10, 20) are hidden, (18, -20) and (24, 0) half
// hidden, and (-4, 20) is partly behind the figure at the origin.
constexpr float kFigurePositions[kManyTargetFigures][2] = {
    {0, 0},    {-36, -20}, {18, -20}, {6, -20}, {-40, 0}, {-20, 0},  {24, 0},   {-4, 20},
    {-28, 20}, {10, 20},   {40, 20},  {-60, 20}, {-50, 40}, {-14, 40}, {30, 40}, {55, 40},
};

}  // namespace

Scene manyTargetScene(int targets) {
    targets = std::clamp(targets, 1, kManyTargetFigures);
    Scene scene = defaultScene(0.0f);
    scene.source = "<many-target scene, " + std::to_string(targets) + " of " + std::to_string(kManyTargetFigures) +
                   " figures targets>";
    // The default scene's last object is its figure: the template for the others.
    const Object figure = scene.objects.back();
    scene.objects.pop_back();
    for (int i = 0; i < kManyTargetFigures; ++i) {
        Object o = figure;
        o.name = i == 0 ? "figure" : "figure_" + std::string(i < 9 ? "0" : "") + std::to_string(i + 1);
        o.target = i < targets;
        o.model = modelMatrix({kFigurePositions[i][0], 0.0f, kFigurePositions[i][1]}, glm::vec3(0.0f), glm::vec3(1.0f));
        scene.objects.push_back(o);
    }
    return scene;
}

}  // namespace synvis
