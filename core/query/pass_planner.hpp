// The pass planner: from the scene, the observer and the algorithm, the passes and attachments
// a query needs and nothing else, with each thing left out and why (`synvis run --explain`).
#pragma once
#include <string>
#include <vector>

#include <synvis/scene.hpp>

#include "core/lod/mesh_levels.hpp"
#include "core/query/depth_fit.hpp"
#include "core/query/pixel_compare.hpp"
#include "core/rhi/rhi.hpp"

namespace synvis {

// Why a target gets no passes. Its counts are then 0 and its status "not_in_view".
// OutOfRange (farther than Observer::range) gives status "out_of_range"; the others "not_in_view".
enum class SkipReason { None, OutsideFrustum, BehindEye, NoPixelCentre, OutOfRange };
const char* skipReasonText(SkipReason reason);  // "outside the view frustum", ...

struct PlannedTarget {
    int object = -1;         // index into Scene::objects
    int slot = 0;            // position among the scene's targets (its ID is targetId(slot))
    rhi::Rect rect;          // scissor for its passes; empty when skipped
    SkipReason skip = SkipReason::None;
    // At its far side, in the plan's depth range and format (core/query/depth_trust.hpp); 0 when skipped.
    double depth_resolution_m = 0.0;
    std::string depth_ambiguous;  // why its count is not trusted to depth; "" when it is
};

struct PassPlan {
    bool enabled = true;               // false: everything drawn, every target over the whole view
    // The comparison that runs: the algorithm asked for, except hazy where nothing drawn is
    // translucent and there is neither fog nor a shadow: no colour can differ where the depth is the
    // same, so hazy's answer is false-colour's (visible where the target's ID shows, hazy 0).
    Algorithm compare_as = Algorithm::FalseColor;
    bool scene_color = false;          // whole-scene shaded colour attachment
    bool scene_id = false;             // whole-scene ID attachment
    bool scene_depth_texture = false;  // the scene's depth read by the compare (else a plain depth buffer)
    bool target_only_pass = false;     // each target alone (colour and/or ID)
    bool target_only_color = false;
    bool target_only_depth = false;    // depth test in the target-only pass (self-occlusion matters)
    bool target_only_depth_texture = false;  // that depth read by the compare (else a plain depth buffer)
    bool blending = false;             // a translucent pass after the opaque one
    bool shadows = false;              // a shadow-map pass
    std::vector<int> scene_draws;      // objects in the whole-scene pass: opaque first, then translucent far to near
    // The shadow pass's objects: every opaque object, in view or not (a caster outside the frustum
    // still shades what is in it), in file order; translucent surfaces cast no shadows. Empty
    // without shadows.
    std::vector<int> shadow_casters;
    std::vector<PlannedTarget> targets;
    std::vector<std::string> left_out;  // "what: why", one line each
    std::vector<std::string> kept;      // drawn though the compare does not read it: "what: why"
    // Per object, the level of detail it is drawn at in the scene pass and, for a target, alone
    // (0: full detail; core/lod/level_choice.hpp). Shadow maps draw full detail.
    std::vector<int> level_of;
    double lod_error_px = 0.0;  // the bound the levels were chosen by (0: full detail everywhere)
    double lod_relative = 0.0;  // and the relative bound with it (PlanOptions::lod_relative)
    std::vector<std::string> levels_chosen;  // "tank: level 3 of 9 (4312 of 69451 triangles)", per drawn object
    // The near and far the passes draw with: the observer's, pulled in to the drawn objects
    // (core/query/depth_fit.hpp). Coverage is the observer's own either way.
    DepthRange depth;
    // Multisampled render targets (PlanOptions::multisample): every target's rectangle is then whole
    // blocks of this grid, so that no two rectangles share a pixel's samples.
    rhi::MultisampleGrid multisample;
    bool pictures = false;  // PlanOptions::pictures
};

struct PlanOptions {
    bool enabled = true;  // false: the unplanned run, for comparison
    // > 0 with `levels` (one per scene mesh): each drawn object at the coarsest level whose error
    // projects to at most this many pixels.
    double lod_error_px = 0.0;
    const std::vector<MeshLevels>* levels = nullptr;
    // How the device's scene passes hold depth (DeviceDeclaration::scene_depth): what the plan's depth
    // range and every target's depth resolution are reckoned in.
    DepthFormat depth_format = DepthFormat::Fixed24;
    // > 1x1: the observer is held at its samples and drawn multisampled (core/query/sample_grid.hpp);
    // rectangles are grown to whole blocks of the grid and the render targets ask for it.
    rhi::MultisampleGrid multisample;
    // Pass pictures asked for (QueryOptions::pass_images, dump_images_dir): the scene's depth is kept
    // in a texture for its picture, and a batched frame draws each view whole.
    bool pictures = false;
    // With lod_error_px: the largest fraction of an object's projected area a level's silhouette band
    // may be (QueryOptions::lod_relative; core/lod/level_choice.hpp); 0: the pixel bound alone.
    double lod_relative = 0.0;
};

PassPlan planPasses(const Scene& scene, const Observer& observer, Algorithm algorithm, const PlanOptions& options);

// "depth resolution at [observer / ]target: ... m", a line per counted target, with the reason where
// its count is depth_ambiguous.
std::string explainDepthTrust(const PassPlan& plan, const Scene& scene, const std::string& observer_name = {});

// The plan as `--explain` prints it: passes and attachments, then every thing left out with its reason.
std::string explainPlan(const PassPlan& plan, const Scene& scene, const Observer& observer, Algorithm algorithm);

}  // namespace synvis
