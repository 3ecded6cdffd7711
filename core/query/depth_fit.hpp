// The depth range a query draws with: the observer's near and far pulled in to what is drawn, so a
// scope's near of 1 cm costs no depth precision where nothing is that close (docs/design.md: the planner
// may draw with a tighter near/far, which changes no coverage, only depth precision).
#pragma once
#include <string>
#include <vector>

#include <synvis/observer.hpp>
#include <synvis/scene.hpp>

#include "core/rhi/depth_format.hpp"

namespace synvis {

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

// The observer's projection with its depth row for the range's format: GL's own (window depth 0
// at near, 1 at far, through clip depth [-1, 1]) for Fixed24; for ReversedFloat32 a [0, 1] clip
// depth that is 1 at near and 0 at far. Rows x, y and w are the observer's in either.
glm::dmat4 projectionFor(const Observer& drawn, DepthFormat format);

// projectionFor * viewRotation * eyeRelativeModel in double, rounded once: modelViewProjection's
// matrix bit for bit in rows x, y and w (so coverage), its depth row the format's.
glm::mat4 modelViewProjectionFor(const Observer& drawn, const glm::dmat4& model, DepthFormat format);

// Why the range cannot be drawn in its format, or empty: for Fixed24 depthRangeProblem (far / near
// at most 2^24); for ReversedFloat32 only what float cannot hold (see depth_fit.cpp).
std::string depthRangeProblemFor(double near_plane, double far_plane, DepthFormat format);

}  // namespace synvis
