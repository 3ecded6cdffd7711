// One ray per pixel centre (or s x s per pixel) through the observer's camera: the per-pixel peer of
// synthetic vision, and the supersampled ground truth of `synvis bench accuracy`.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <synvis/observer.hpp>
#include <synvis/status.hpp>

#include "raycast/embree_scene.hpp"

namespace synvis::raycast {

struct PixelRayOptions {
    // s: each pixel is sampled at ((i + 0.5) / s, (j + 0.5) / s), i, j in [0, s); 1 is the pixel centre.
    int supersampling = 1;
    // Given: each pixel is sampled at these offsets from its lower left corner instead (each in
    // [0, 1)), as a multisampled context puts its samples (rhi::MultisamplePattern); supersampling
    // is then ignored, and counts are in these samples.
    std::vector<std::array<double, 2>> positions;
    int threads = 2;
    int packet = 16;  // rays per Embree packet: 1, 4, 8 or 16 (1 where the device has no native packets)
    // true: every pixel of the view gets a ray, as rendering the view by ray casting does. false: only
    // the pixels of each target's screen rectangle, as a caster that knows where targets are would do.
    bool whole_view = true;
};

// Counts in samples (pixels when supersampling is 1).
struct PixelRayTarget {
    std::string name;
    std::uint64_t total = 0;    // samples whose ray hits the target when it is alone
    std::uint64_t clear = 0;    // the first surface of any kind is the target (false-colour's visible)
    std::uint64_t reached = 0;  // the first opaque surface is the target (hazy's visible + hazy)
    double clear_fraction = 0.0, reached_fraction = 0.0;  // of total; 0 when total is 0
};

struct PixelRayResult {
    int width = 0, height = 0, supersampling = 1, packet = 1, threads = 1;
    std::vector<PixelRayTarget> targets;  // EmbreeScene::targets() order
    std::uint64_t rays = 0;               // rays cast, whole scene and target alone
    double time_ms = 0.0;                 // wall clock of the casting (the BVH is built beforehand)
};

// Errors: a bad supersampling, packet or thread count, an observer with no pixels.
Result<PixelRayResult> castPixelRays(const EmbreeScene& scene, const Observer& observer,
                                     const PixelRayOptions& options = {});

}  // namespace synvis::raycast
