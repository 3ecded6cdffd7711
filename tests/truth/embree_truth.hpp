// Ground truth for any triangle scene: one Embree ray per pixel centre through the truth's own camera
// (pinhole_camera.hpp), with the meshes in world space. Independent of GL and of the library's
// renderers; it shares only the scene data (MeshData and Object::model) with them, and the Embree
// scene of the ray-casting peer (raycast/embree_scene.hpp, plain geometry: every surface opaque).
#pragma once
#include <synvis/observer.hpp>
#include <synvis/scene.hpp>
#include <synvis/status.hpp>
#include "tests/truth/truth_counts.hpp"

namespace synvis::truth {

struct EmbreeTruthOptions {
    // Each pixel is also sampled at +-offset in x and in y; when the five samples disagree the pixel
    // lies on an edge that GL's tie-breaking decides, and it is ambiguous. Rasterisers move edges by
    // a few thousandths of a pixel (sub-pixel snapping, float transforms): 0.02 px is well past that.
    double edge_offset_px = 0.02;
    int threads = 2;
};

// Per target of the scene (Scene::targetIndices order): total = pixels whose ray hits the target
// with only the target in the scene, visible = the target is the first hit in the whole scene.
// Rays start at the near plane and end at the far plane, as GL clips.
Result<TruthCounts> embreeTruth(const Scene& scene, const Observer& observer,
                                const EmbreeTruthOptions& options = {});

}  // namespace synvis::truth
