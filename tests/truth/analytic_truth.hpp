// Exact ground truth for planar scenes: oriented rectangles and boxes, intersected analytically with
// the ray through every pixel centre, in double precision, with no GL and no library code involved.
// The same description also becomes the synvis Scene the library is run on (toSynvisScene), so a test
// feeds the library exactly the geometry the truth was computed for.
#pragma once
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <synvis/observer.hpp>
#include <synvis/scene.hpp>
#include "tests/truth/truth_counts.hpp"

namespace synvis::truth {

struct PlanarShape {
    enum class Kind {
        Rectangle,  // lies in its local XY plane, normal +Z, like makeQuad
        Box         // six rectangles, like makeBox
    };
    Kind kind = Kind::Rectangle;
    std::string name;
    glm::dvec3 centre{0.0};
    glm::dvec3 half_extents{1.0};  // a rectangle uses x and y only
    glm::dvec3 rotation_deg{0.0};  // about X, then Y, then Z (the scene file's order)
    bool target = false;           // targets are numbered in list order: the target index
};

struct PlanarScene {
    std::vector<PlanarShape> shapes;
    Observer observer;
};

PlanarShape rectangle(std::string name, glm::dvec3 centre, glm::dvec2 half_extents, bool target,
                      glm::dvec3 rotation_deg = glm::dvec3(0.0));
PlanarShape box(std::string name, glm::dvec3 centre, glm::dvec3 half_extents, bool target,
                glm::dvec3 rotation_deg = glm::dvec3(0.0));

// Rotation about X, then Y, then Z, of column vectors: Rz * Ry * Rx (the scene file's order).
glm::dmat3 rotationXYZ(const glm::dvec3& degrees);

struct AnalyticOptions {
    // A pixel centre this close to a projected edge (in pixels) is ambiguous. Rasterisers snap
    // vertices to a sub-pixel grid (llvmpipe and most GPUs: 1/256 px) and transform them in float,
    // which moves an edge by up to a few thousandths of a pixel; 0.01 px covers that with margin.
    double edge_epsilon_px = 0.01;
    // Two surfaces whose window depths (GL's [0, 1] depth) are this close tie: a 24-bit depth buffer
    // resolves 2^-24, and float interpolation of z/w adds about as much again; 8 steps is the margin.
    double depth_epsilon = 8.0 / 16777216.0;
};

// Per target, in list order: coverage alone, front-most coverage, and the undecidable pixels.
TruthCounts analyticTruth(const PlanarScene& scene, const AnalyticOptions& options = {});

// The equivalent synvis Scene: one object per shape (makeBox / makeQuad with a model matrix
// translate * rotateZ * rotateY * rotateX), colours that stay distinguishable under the lighting for targets and
// obstacles, plain lighting without shadows or fog, and the one observer.
Scene toSynvisScene(const PlanarScene& scene);

// toSynvisScene's lights: ambient 0.35 and one sun of 0.65 from above, left and front.
std::vector<Light> plainLights();

}  // namespace synvis::truth
