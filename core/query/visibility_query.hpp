// One (observer, algorithm) query over the uploaded scene: the passes, in order.
#pragma once
#include <synvis/results.hpp>
#include <synvis/scene.hpp>
#include <synvis/session.hpp>

#include "core/query/pixel_compare.hpp"
#include "core/query/frame_resources.hpp"

namespace synvis {

Result<QueryResult> runVisibilityQuery(rhi::Device& device, FrameResources& resources, const Scene& scene,
                                       const Observer& observer, Algorithm algorithm, const QueryOptions& options);

}  // namespace synvis
