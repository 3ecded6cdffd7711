// A scale scene (examples/synvis/scale_scene.hpp) for the batched-frame and samples tests:
// observers of several sizes (tiles of several sizes on a page), boxes among walls, and optionally
// what makes colour and hazy differ from false-colour: two glass walls and shadows.
#pragma once
#include <doctest/doctest.h>

#include <utility>
#include <vector>

#include "examples/synvis/scale_scene.hpp"

namespace synvis::testing {

struct MixedSceneOptions {
    int observers = 3, targets = 8, walls = 12;
    unsigned seed = 7;
    std::vector<std::pair<int, int>> sizes;  // observer i gets sizes[i % n]
    bool glass = true, shadows = true;
};

inline Scene mixedScaleScene(const MixedSceneOptions& o) {
    cli::ScaleSceneOptions options;
    options.observers = o.observers;
    options.targets = o.targets;
    options.walls = o.walls;
    options.arena_radius = 12.0f;
    options.seed = o.seed;
    Result<Scene> made = cli::makeScaleScene(options);
    REQUIRE(made.ok());
    Scene scene = std::move(*made);
    for (std::size_t i = 0; i < scene.observers.size() && !o.sizes.empty(); ++i) {
        scene.observers[i].width = o.sizes[i % o.sizes.size()].first;
        scene.observers[i].height = o.sizes[i % o.sizes.size()].second;
    }
    if (o.glass) {
        Material glass;
        glass.name = "glass";
        glass.color = {0.7f, 0.85f, 1.0f};
        glass.alpha = 0.4f;
        scene.materials.push_back(glass);
        for (Object& object : scene.objects)
            if (object.name == "wall 0" || object.name == "wall 3") object.material = int(scene.materials.size()) - 1;
        scene.lights[1].shadows = o.shadows;
    }
    return scene;
}

}  // namespace synvis::testing
