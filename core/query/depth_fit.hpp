// The depth range a query draws with: the observer's near and far pulled in to what is drawn, so a
// scope's near of 1 cm costs no depth precision where nothing is that close (DESIGN.md: the planner
// may draw with a tighter near/far, which changes no coverage, only depth precision).
#pragma once
#include <vector>

#include <synvis/observer.hpp>
#include <synvis/scene.hpp>

namespace synvis {

struct DepthRange {
    float near_plane = 0.0f, far_plane = 0.0f;
    bool fitted = false;  // tighter than the observer's own
};

// Near out to just short of the nearest drawn bounding box, far in to just past the farthest, both
// within the observer's [near, far]. The observer's own where nothing is drawn or a drawn box
// reaches its near plane. Only the projection's depth row changes: x, y and w, and so coverage,
// are the observer's bit for bit.
DepthRange fitDepthRange(const Scene& scene, const Observer& observer, const std::vector<int>& drawn);

// The observer as the passes draw with it.
Observer withDepthRange(const Observer& observer, const DepthRange& range);

}  // namespace synvis
