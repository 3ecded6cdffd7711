// Whether a target's count can be trusted to the depth buffer: the depth resolution at its distance
// (in the format and range the passes draw with), and whether an opaque occluder lies nearer to it
// than that. Where the resolution is finer than a pixel's footprint there, surfaces that depth could
// confuse lie within a pixel of each other and rasterisation decides, not depth; where it is
// coarser, an occluder within it of the target may be drawn in front of or behind it by rounding,
// and the target's count is marked depth_ambiguous instead of looking certain.
#pragma once
#include <synvis/observer.hpp>
#include <synvis/scene.hpp>

#include "core/query/pass_planner.hpp"

namespace synvis {

// Fills every planned target's depth_resolution_m and depth_ambiguous (the reason, "" when trusted).
// Reckoned from bounding boxes, so it errs toward "ambiguous": an occluder whose box comes within
// the resolution of the target's may not have a surface that does.
void planDepthTrust(PassPlan& plan, const Scene& scene, const Observer& observer);

}  // namespace synvis
