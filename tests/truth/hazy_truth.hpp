// Ground truth for the hazy algorithm and the effects it sees: the planar scenes of analytic_truth.hpp
// with surfaces that are opaque, translucent (blended, no depth written, occlude nothing) or cut out
// by a texture whose alpha is known texel by texel, under lights (the first directional light with
// "shadows" casts them: from every opaque or cut-out surface in the scene, and from the target
// itself when it is drawn alone) and exponential fog. One ray per
// sample through the truth's own camera, in double precision; no GL and no library renderer involved.
// The library's rule it reproduces: same depth + same colour = visible, same depth + other colour =
// hazy, other depth (something opaque nearer) = hidden; the target alone is drawn without fog.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <synvis/observer.hpp>
#include <synvis/scene.hpp>
#include "tests/truth/analytic_truth.hpp"

namespace synvis::truth {

enum class Surface {
    Opaque,       // occludes, writes depth
    Translucent,  // alpha < 1: blended over what is behind it, writes no depth, occludes nothing
    CutOut        // opaque where the filtered texture alpha >= the cut-off; elsewhere not there at all
};

struct HazyShape {
    PlanarShape geometry;  // a CutOut must be a Rectangle (its uvs are makeQuad's)
    Surface surface = Surface::Opaque;
    glm::dvec3 color{0.20, 0.30, 0.75};
    double alpha = 1.0;  // Translucent only; Opaque and CutOut materials have alpha 1
};

HazyShape hazyShape(PlanarShape geometry, glm::dvec3 color, Surface surface = Surface::Opaque, double alpha = 1.0);

// The one texture every CutOut shape uses: RGB white (so it leaves the colour alone), alpha per texel.
// Sampled as the library samples it, bilinearly without mipmaps; the wrap mode is not part of the
// contract, so the truth tries both REPEAT and CLAMP_TO_EDGE and calls a sample ambiguous where they
// disagree.
struct CutOutTexture {
    Image image;          // rows top-down, as Scene::images holds them
    double cutoff = 0.5;  // Material::alpha_cutoff
};

struct HazyScene {
    std::vector<HazyShape> shapes;
    CutOutTexture net;          // used when a shape is CutOut
    std::vector<Light> lights;  // ambient and directional (the first with shadows casts them)
    Fog fog;                    // density 0: no fog
    glm::dvec3 background{0.5, 0.5, 0.5};
    Observer observer;
};

// alpha[row * width + column], row 0 the top row of the image; RGB white.
Image alphaTexture(int width, int height, const std::vector<std::uint8_t>& alpha);

// Per target, in list order. Each count has its own ambiguity: the pixels whose class a correct
// renderer may decide either way (a centre within edge_offset_px of an edge, depths that tie, a
// filtered alpha next to the cut-off, a colour change next to the tolerance), so that for every
// class |library - truth| <= ambiguous.
struct HazyTargetTruth {
    std::string name;
    std::uint64_t total = 0;         // covered when drawn alone
    std::uint64_t visible = 0;       // front-most opaque surface is the target, colour unchanged
    std::uint64_t hazy = 0;          // front-most opaque surface is the target, colour changed (pane, fog)
    std::uint64_t hidden = 0;        // something opaque is nearer
    std::uint64_t unobstructed = 0;  // front-most of all surfaces is the target: false-colour's visible
    std::uint64_t total_ambiguous = 0, visible_ambiguous = 0, hazy_ambiguous = 0, hidden_ambiguous = 0,
                  unobstructed_ambiguous = 0;
    // Bounds on the library's mean_color_difference (RGB distance / sqrt(3), 0..1) over the pixels that
    // may be hazy, with the 8-bit rounding of both renders allowed for; both 0 when none may be hazy.
    double min_color_difference = 0.0, max_color_difference = 0.0;
};

struct HazyTruthCounts {
    int width = 0, height = 0;
    std::vector<HazyTargetTruth> targets;

    const HazyTargetTruth* find(const std::string& name) const;
};

struct HazyTruthOptions {
    // Each pixel is also sampled at +-offset in x and in y; where the five samples disagree the pixel
    // lies on a geometric or alpha edge and is ambiguous (as in embree_truth.hpp, and for the same
    // reason: rasterisers move edges by a few thousandths of a pixel).
    double edge_offset_px = 0.02;
    // Window depths this close tie (analytic_truth.hpp's margin: 24-bit depth plus float interpolation).
    double depth_epsilon = 8.0 / 16777216.0;
    // A filtered alpha this close to the cut-off may land on either side: GPUs and llvmpipe filter
    // with 8-bit weights and 8-bit texels, a few levels of error (0.03 is about 8 levels).
    double alpha_margin = 0.03;
    // A shadow map puts a shadow edge within about a texel of the exact one: a point this close (in
    // world units, along its surface) to a shadow edge may fall on either side. The library's map
    // is 2048 texels across the receivers in view, so a few texels of the test scenes' extent.
    double shadow_edge_margin = 0.02;
};

HazyTruthCounts hazyTruth(const HazyScene& scene, const HazyTruthOptions& options = {});

// The shapes alone, every surface treated as opaque: for analyticTruth's totals (and its visible
// counts where every surface is opaque), an independent check of this truth's geometry.
PlanarScene geometryOnly(const HazyScene& scene);

// What the library is given: toSynvisScene(geometryOnly(scene))'s meshes and objects, with one material
// per shape (colour, alpha, the texture and cut-off for CutOut), the scene's lights, fog and background.
Scene toSynvisScene(const HazyScene& scene);

}  // namespace synvis::truth
