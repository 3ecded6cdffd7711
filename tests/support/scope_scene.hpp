// The scope of the deep-range tests (tests/test_deep_range.cpp, test_depth_trust.cpp,
// test_reversed_depth.cpp): a 1-degree view down +z at a wall and a figure just behind it, and the
// per-observer and batched counts those tests compare.
#pragma once
#include <doctest/doctest.h>

#include <vector>

#include <synvis/scene.hpp>
#include <synvis/session.hpp>

#include "core/scene/mesh_primitives.hpp"

namespace synvis::testing {

// A wall (D / 250 wide and tall, 20 cm thick) at distance D and a figure `gap` metres behind it,
// smaller than the wall (hidden) or beside it (in the open); a 256 x 256 scope of 1 degree from the
// origin with the near and far given. Objects: the figure (mesh and material 1), the wall (0).
inline Scene scopeScene(double distance, double gap, bool beside, float near, float far) {
    const float size = float(distance / 250.0);
    Scene scene;
    scene.source = "<scope scene>";
    scene.meshes = {makeBox({size, size, 0.2f}), makeBox({0.4f * size, 0.6f * size, 0.3f})};
    scene.materials = {{"wall", {0.5f, 0.5f, 0.5f}}, {"figure", {0.4f, 0.5f, 0.2f}}};
    // Lit, so colour tells the wall's face from the figure's (unlit, both would be black).
    scene.lights = {{Light::Type::Ambient, glm::vec3(0.4f)},
                    {Light::Type::Directional, glm::vec3(0.6f), glm::normalize(glm::vec3(0.3f, -1.0f, 0.5f))}};
    const double figure_z = distance + 0.1 + gap + 0.15;  // back face of the wall + gap + half its depth
    // The figure first: drawn before the wall, it keeps any pixel where their depths tie (the first
    // drawn wins), so a depth buffer too coarse to part them shows it through the wall.
    scene.objects.push_back({"figure", 1, 1, true, modelMatrix({beside ? 0.8 * size : 0.0, 0.0, figure_z}, {0, 0, 0}, glm::dvec3(1.0))});
    scene.objects.push_back({"wall", 0, 0, false, modelMatrix({0, 0, distance}, {0, 0, 0}, glm::dvec3(1.0))});
    Observer scope;
    scope.name = "scope";
    scope.eye = {0, 0, 0};
    scope.look_at = {0, 0, 1};
    scope.fov_y_deg = 1.0f;
    scope.width = scope.height = 256;
    scope.near_plane = near;
    scope.far_plane = far;
    scene.observers = {scope};
    return scene;
}

// Every observer's counts, one query at a time.
inline std::vector<QueryResult> countEach(Session& session, const Scene& scene, Algorithm algorithm) {
    REQUIRE(session.setScene(scene).ok());
    std::vector<QueryResult> results;
    for (const Observer& observer : scene.observers) {
        auto r = session.evaluate(observer, algorithm);
        REQUIRE_MESSAGE(r.ok(), (r.ok() ? "" : r.error().message));
        results.push_back(*r);
    }
    return results;
}

// Every observer's counts, in one batched frame.
inline std::vector<QueryResult> countFrame(Session& session, const Scene& scene, Algorithm algorithm) {
    REQUIRE(session.setScene(scene).ok());
    auto frame = session.evaluateFrame(scene.observers, algorithm);
    REQUIRE_MESSAGE(frame.ok(), (frame.ok() ? "" : frame.error().message));
    return frame->observers;
}

}  // namespace synvis::testing
