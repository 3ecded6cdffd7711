// A batched frame: every observer's scene pass into scene pages, every (observer, target) "target
// alone" pass into atlas pages, then one read-back per page and every pair compared and counted on
// the CPU with the reference compare (core/query/pixel_compare.hpp). Counts equal the one-at-a-time
// query's bit for bit: the same plans, the same passes at whole-pixel offsets, the same per-pixel rule.
#pragma once
#include <vector>

#include <synvis/frame.hpp>
#include <synvis/scene.hpp>

#include "core/frame/frame_layout.hpp"
#include "core/query/frame_resources.hpp"
#include "core/rhi/rhi.hpp"

namespace synvis {

Result<FrameResult> runBatchedFrame(rhi::Device& device, FrameResources& resources, const Scene& scene,
                                    const std::vector<Observer>& observers, Algorithm algorithm,
                                    const FrameOptions& options);

// The layout runBatchedFrame would draw, for --explain.
Result<FrameLayout> batchedFrameLayout(const rhi::Device& device, const Scene& scene,
                                       const std::vector<Observer>& observers, Algorithm algorithm,
                                       const FrameOptions& options);

}  // namespace synvis
