// The depth range a query draws with: the observer's near and far pulled in to what is drawn, so a
// scope's near of 1 cm costs no depth precision where nothing is that close (DESIGN.md: the planner
// may draw with a tighter near/far, which changes no coverage, only depth precision).
#pragma once
#include <vector>

#include <synvis/observer.hpp>
#include <synvis/scene.hpp>

namespace synvis {

// How a device's scene passes hold depth.
enum class DepthFormat {
    Fixed24,          // 24-bit fixed point, window depth 0 at near and 1 at far (every back end)
    ReversedFloat32,  // 32-bit float, reversed: 1 at near, 0 at far (Caps::reversed_float_depth)
};

struct DepthRange {
    float near_plane = 0.0f, far_plane = 0.0f;
    bool fitted = false;  // tighter than the observer's own
    DepthFormat format = DepthFormat::Fixed24;
};

// The smallest distance along the view axis that separates two depths at view depth `depth` (metres
// from the eye plane) with this range and format: surfaces nearer to each other than this may be
// drawn in either order.
double depthResolutionAt(const DepthRange& range, double depth);

// Near out to just short of the nearest drawn bounding box, far in to just past the farthest, both
// within the observer's [near, far]. The observer's own where nothing is drawn or a drawn box
// reaches its near plane. Only the projection's depth row changes: x, y and w, and so coverage,
// are the observer's bit for bit.
DepthRange fitDepthRange(const Scene& scene, const Observer& observer, const std::vector<int>& drawn);

// The observer as the passes draw with it.
Observer withDepthRange(const Observer& observer, const DepthRange& range);

}  // namespace synvis
