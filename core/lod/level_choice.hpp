// Which level of detail an object is drawn at for an observer: the coarsest whose error, projected
// at the object's nearest distance from the eye, stays within the bound in pixels.
#pragma once
#include <vector>

#include <synvis/observer.hpp>
#include <synvis/scene.hpp>

#include "core/lod/mesh_levels.hpp"

namespace synvis {

// How many pixels one metre spans at `distance` from the eye, at the centre of the view (where a
// length projects smallest; off-axis it projects larger by at most 1/cos^2 of the half-angle, which
// the error model leaves to the bound's margin: see pixelsPerMetreBound).
double pixelsPerMetre(const Observer& observer, double distance);
// The same anywhere in the view: off-axis, a length at a given eye distance can span up to
// 1/cos^2(half diagonal angle) more pixels than at the centre.
double pixelsPerMetreBound(const Observer& observer, double distance);

// How many pixels a metre anywhere on the object (its model-space box placed by `model`) can span at
// most: the projection's largest stretch over the box, from its least depth and greatest angle off
// the axis; infinity where the eye is inside the box.
double pixelsPerMetreOver(const Observer& observer, const MeshData& mesh, const glm::dmat4& model);

// The nearest distance from the observer's eye to the object's world-space bounding box (0 inside).
double nearestDistance(const Observer& observer, const MeshData& mesh, const glm::dmat4& model);

// The largest factor by which the model matrix stretches a length.
double largestScale(const glm::dmat4& model);

// The default of QueryOptions::lod_relative: a level may move at most 2% of an object's projected
// area. At 0.5 px of error that keeps full detail for an object whose bounding box projects
// smaller than about 100 x 100 pixels, where a pixel is a lot of what there is to see.
inline constexpr double kDefaultLodRelative = 0.02;

// The silhouette band a level with `error_px` of projected error can move, over the object's
// projected area, both taken from its bounding box's projected rectangle (perimeter and area):
// error * 2 (w + h) / (w h). Infinity where the box straddles the eye plane or projects to nothing.
double silhouetteBandFraction(const Observer& observer, const Object& object, const MeshData& mesh, double error_px);

// The level for the object: the coarsest whose error projects to at most bound_px and, where
// relative > 0, whose silhouette band (silhouetteBandFraction) is at most that fraction of the
// object's projected area. 0 (full detail) when bound_px <= 0, the mesh has no coarser levels, or the
// eye is inside its bounds.
int chooseLevel(const Observer& observer, const Object& object, const MeshData& mesh, const MeshLevels& levels,
                double bound_px, double relative = 0.0);

}  // namespace synvis
