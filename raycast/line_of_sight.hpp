// The classic ray-casting peer of synthetic vision: a few rays from the observer's eye towards each
// target, and a threshold on how many get through.
//
// Where the rays go: the target's world-space bounding box is seen from the eye as an angular
// rectangle (its 8 corners projected onto the eye's image plane). The points are fixed positions in
// that rectangle, so they spread over the target as the eye sees it:
//   1 ray:   the centre;
//   5 rays:  the centre and the four points halfway from it to the middle of each edge (a plus sign);
//   12 rays: the cell centres of a 3 x 4 grid over the rectangle (4 x 3 when it is wider than tall).
// A ray passes when the first opaque surface it meets before the far side of the box (the depth of
// the box's farthest corner) is the target itself, or when it meets nothing opaque there: the line of
// sight to the target's volume is clear. Translucent surfaces let rays through (counted apart, as
// the hazy algorithm does); cut-away texels let them through (embree_scene.hpp).
// A ray aimed through a gap of the target's silhouette (between the legs) is clear and passes: the
// classic test knows the box, not the shape. That is part of what the peer costs in accuracy.
#pragma once
#include <string>
#include <vector>

#include <synvis/observer.hpp>
#include <synvis/status.hpp>

#include "raycast/embree_scene.hpp"

namespace synvis::raycast {

struct LineOfSightTest {
    std::string name;  // "1 ray", "5 rays", "12 rays 8-of-12"
    int rays = 1;      // 1, 5 or 12
    int threshold = 1; // visible when at least this many pass
};

// The classic three: 1 ray (1 of 1), 5 rays (3 of 5: a majority), 12 rays (8 of 12).
const std::vector<LineOfSightTest>& classicLineOfSightTests();

struct LineOfSightTarget {
    std::string name;
    int cast = 0;     // rays cast (0 when the target's box is wholly behind the eye)
    int passing = 0;  // rays that reached the target (through translucent surfaces or not)
    int through_translucent = 0;  // of the passing rays, those that crossed a translucent surface
    double visible_fraction = 0.0;  // passing / cast
    bool visible = false;           // passing >= threshold
};

// Per target of the scene, in EmbreeScene::targets() order.
std::vector<LineOfSightTarget> lineOfSight(const EmbreeScene& scene, const Observer& observer,
                                           const LineOfSightTest& test);

// Where the rays of `test` point, as world directions from the eye (for tests and pictures).
std::vector<glm::dvec3> lineOfSightDirections(const Bounds& box, const Observer& observer, int rays);

}  // namespace synvis::raycast
