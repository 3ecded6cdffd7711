// One (observer, algorithm) query over the uploaded scene: the passes, in order.
#pragma once
#include "core/algorithm.hpp"
#include "core/frame_resources.hpp"
#include "core/results.hpp"
#include "core/scene.hpp"
#include "core/session.hpp"

namespace synvis {

Result<QueryResult> runVisibilityQuery(rhi::Device& device, FrameResources& resources, const Scene& scene,
                                       const Observer& observer, Algorithm algorithm, const QueryOptions& options);

}  // namespace synvis
