// Scenes the benchmarks measure on, beside the built-in default scene.
#pragma once
#include <synvis/scene.hpp>

namespace synvis {

// The default scene (eye_x = 0) with 16 figures spread over the view: the default figure at the
// origin, others nearer and farther, some fully or partly behind the wall or behind another figure.
// The first `targets` figures (1..16) are targets, the others ordinary objects, so that
// manyTargetScene(16) and manyTargetScene(1) draw the same geometry and differ only in how many
// targets are counted ("false-colour with 16 targets vs 1 target").
Scene manyTargetScene(int targets = 16);

constexpr int kManyTargetFigures = 16;

}  // namespace synvis
