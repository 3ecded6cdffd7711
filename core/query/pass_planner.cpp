#include "core/query/pass_planner.hpp"

#include <algorithm>
#include <sstream>
#include <utility>

#include <synvis/observer.hpp>

#include "core/lod/level_choice.hpp"
#include "core/query/depth_trust.hpp"
#include "core/query/eye_box.hpp"
#include "core/query/screen_rect.hpp"

namespace synvis {

const char* skipReasonText(SkipReason reason) {
    switch (reason) {
        case SkipReason::None: return "in view";
        case SkipReason::OutsideFrustum: return "outside the view frustum";
        case SkipReason::BehindEye: return "behind the eye";
        case SkipReason::NoPixelCentre: return "covers no pixel centre";
        case SkipReason::OutOfRange: return "farther than the observer's range";
    }
    return "?";
}

namespace {

// "2%", "0.5%": a fraction as --explain prints it.
std::string percentText(double fraction) {
    std::ostringstream text;
    text << fraction * 100.0 << "%";
    return text.str();
}

// Where one object lands in this view.
struct Placement {
    ScreenExtent extent;
    SkipReason skip = SkipReason::None;
    bool has_triangles = true;
    double eye_distance = 0.0;  // from the eye to its bounding box's centre, for sorting translucent draws
    double nearest_distance = 0.0;  // from the eye to the nearest point of its world-space bounding box
};

void leaveOut(PassPlan& plan, const std::string& what, const std::string& why) {
    plan.left_out.push_back(what + ": " + why);
}

const MeshData* meshOf(const Scene& scene, const Object& object) {
    if (object.mesh < 0 || object.mesh >= int(scene.meshes.size())) return nullptr;
    return &scene.meshes[std::size_t(object.mesh)];
}

bool hasTriangles(const MeshData* mesh) { return mesh && !mesh->positions.empty() && mesh->triangleCount() > 0; }

bool isTranslucent(const Scene& scene, const Object& object) {
    if (object.material < 0 || object.material >= int(scene.materials.size())) return false;
    return scene.materials[std::size_t(object.material)].alpha < 1.0f;
}

bool castsShadows(const Light& light) { return light.type == Light::Type::Directional && light.shadows; }

bool anyLightCastsShadows(const Scene& scene) {
    return std::any_of(scene.lights.begin(), scene.lights.end(), castsShadows);
}

// Order matters: a box wholly behind the eye is also beyond the near plane; "behind" says more.
SkipReason skipFor(const ScreenExtent& extent, int width, int height) {
    if (extent.behind_eye) return SkipReason::BehindEye;
    if (extent.outside_frustum) return SkipReason::OutsideFrustum;
    if (!coversPixelCentre(extent, width, height)) return SkipReason::NoPixelCentre;
    return SkipReason::None;
}

const char* placementText(const Placement& placement) {
    return placement.has_triangles ? skipReasonText(placement.skip) : "its mesh has no triangles";
}

std::vector<Placement> placeObjects(const Scene& scene, const Observer& observer) {
    std::vector<Bounds> mesh_bounds;
    mesh_bounds.reserve(scene.meshes.size());
    for (const MeshData& mesh : scene.meshes) mesh_bounds.push_back(meshBounds(mesh));

    std::vector<Placement> placed(scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& object = scene.objects[i];
        Placement& p = placed[i];
        p.has_triangles = hasTriangles(meshOf(scene, object));
        if (!p.has_triangles) {
            p.skip = SkipReason::NoPixelCentre;
            continue;
        }
        const Bounds& bounds = mesh_bounds[std::size_t(object.mesh)];
        p.extent = screenExtent(bounds, modelViewProjection(observer, object.model), observer.width, observer.height);
        p.skip = skipFor(p.extent, observer.width, observer.height);
        const glm::dmat4 eye_model = eyeRelativeModel(object.model, observer.eye);
        p.eye_distance = glm::length(glm::dvec3(eye_model * glm::dvec4(glm::dvec3(bounds.centre()), 1.0)));
        if (observer.range > 0.0f) p.nearest_distance = nearestDistance(eyeRelativeBox(bounds, eye_model));
    }
    return placed;
}

// Opaque objects first in file order, then translucent ones far to near, so that each blends over
// what lies behind it. Ties keep file order.
std::vector<int> drawOrder(const Scene& scene, const std::vector<Placement>& placed, const std::vector<int>& drawn) {
    std::vector<int> order;
    std::vector<std::pair<double, int>> translucent;
    for (int i : drawn) {
        if (isTranslucent(scene, scene.objects[std::size_t(i)]))
            translucent.emplace_back(placed[std::size_t(i)].eye_distance, i);
        else
            order.push_back(i);
    }
    std::stable_sort(translucent.begin(), translucent.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    for (const auto& [distance, i] : translucent) order.push_back(i);
    return order;
}

std::string whatIsCompared(Algorithm algorithm) {
    const AlgorithmNeeds needs = needsOf(algorithm);
    if (needs.depth_textures) return "shaded colours and depths";
    if (needs.scene_color) return "shaded colours";
    return "IDs";
}

void planAttachments(PassPlan& plan, Algorithm algorithm) {
    const AlgorithmNeeds needs = needsOf(algorithm);
    const std::string compares = std::string(algorithmName(algorithm)) + " compares " + whatIsCompared(algorithm);
    plan.scene_color = needs.scene_color;
    plan.scene_id = needs.scene_id;
    plan.scene_depth_texture = needs.depth_textures;
    plan.target_only_pass = true;  // the target's own coverage, whatever the algorithm compares
    plan.target_only_color = needs.target_only_color;
    // A target hiding part of itself must show its front surface; without colour any of its
    // fragments marks coverage, front or back.
    plan.target_only_depth = needs.target_only_color;
    plan.target_only_depth_texture = needs.depth_textures && plan.target_only_depth;

    if (!plan.scene_color) leaveOut(plan, "whole-scene colour attachment", compares + ", not shaded colours");
    if (!plan.scene_id) leaveOut(plan, "whole-scene ID attachment", compares + ", not IDs");
    if (!plan.scene_depth_texture)
        leaveOut(plan, "depth textures",
                 compares + ", not depths (the scene pass keeps a plain depth buffer for occlusion)");
    if (!plan.target_only_color)
        leaveOut(plan, "target-only colour",
                 std::string(algorithmName(algorithm)) + "'s target-only pass writes only the target's ID, for coverage");
    if (!plan.target_only_depth)
        leaveOut(plan, "target-only depth", "with no colour kept, any fragment of the target marks its coverage");
}

// Hazy tells apart what changes a target's colour where its depth is unchanged: something
// translucent in front, fog, a shadow. With none of them in this view, same depth means same colour
// and its answer is false-colour's, which needs no colours, no depths and no target-only shading.
Algorithm comparisonFor(PassPlan& plan, const Scene& scene, Algorithm algorithm) {
    if (algorithm != Algorithm::Hazy) return algorithm;
    const bool any_translucent = std::any_of(plan.scene_draws.begin(), plan.scene_draws.end(), [&](int i) {
        return isTranslucent(scene, scene.objects[std::size_t(i)]);
    });
    if (any_translucent || scene.fog.density > 0.0f || anyLightCastsShadows(scene)) return algorithm;
    leaveOut(plan, "hazy's colours and depths",
             "nothing drawn is translucent and there is no fog or shadow, so no colour can change where the depth "
             "is the same: compared as false-colour (hazy 0)");
    return Algorithm::FalseColor;
}

// Hazy compared as false-colour needs no shaded colour to count, but its detection levels need the
// apparent contrast, which is measured in the shaded scene: the colour attachment stays.
void planContrastColour(PassPlan& plan, Algorithm algorithm) {
    if (plan.scene_color || !needsOf(algorithm).scene_color) return;
    plan.scene_color = true;
    const std::string dropped = "whole-scene colour attachment: ";
    plan.left_out.erase(std::remove_if(plan.left_out.begin(), plan.left_out.end(),
                                       [&](const std::string& line) { return line.rfind(dropped, 0) == 0; }),
                        plan.left_out.end());
    plan.kept.push_back("whole-scene colour: " + std::string(algorithmName(algorithm)) + " compares as " +
                        algorithmName(plan.compare_as) +
                        ", which reads no colour, but the apparent contrast (detection) is measured in the shaded scene");
}

void planSceneDraws(PassPlan& plan, const Scene& scene, const std::vector<Placement>& placed) {
    std::vector<int> drawn;
    for (int i = 0; i < int(scene.objects.size()); ++i) {
        const Placement& p = placed[std::size_t(i)];
        const Object& object = scene.objects[std::size_t(i)];
        if (p.skip == SkipReason::None)
            drawn.push_back(i);
        else if (!object.target)  // a skipped target gets its own line in planTargets
            leaveOut(plan, "object " + object.name, placementText(p));
    }
    plan.scene_draws = drawOrder(scene, placed, drawn);
}

void planBlending(PassPlan& plan, const Scene& scene, Algorithm algorithm) {
    const bool any_translucent = std::any_of(plan.scene_draws.begin(), plan.scene_draws.end(), [&](int i) {
        return isTranslucent(scene, scene.objects[std::size_t(i)]);
    });
    if (!any_translucent)
        leaveOut(plan, "blending pass", "no drawn object is translucent (alpha < 1)");
    else if (!needsOf(algorithm).scene_color)
        leaveOut(plan, "blending pass",
                 std::string(algorithmName(algorithm)) +
                     " writes IDs, which are never blended: a translucent surface hides the target like any other");
    else
        plan.blending = true;
}

// Every opaque object with triangles, in view or not: a caster outside the frustum still shades
// what is in it. Translucent surfaces cast no shadows (docs/design.md, Counts).
std::vector<int> shadowCasters(const Scene& scene, const std::vector<Placement>& placed) {
    std::vector<int> casters;
    for (int i = 0; i < int(scene.objects.size()); ++i)
        if (placed[std::size_t(i)].has_triangles && !isTranslucent(scene, scene.objects[std::size_t(i)]))
            casters.push_back(i);
    return casters;
}

void planShadows(PassPlan& plan, const Scene& scene, const std::vector<Placement>& placed, Algorithm algorithm) {
    if (!anyLightCastsShadows(scene)) {
        leaveOut(plan, "shadow pass", "no directional light casts shadows");
    } else if (!needsOf(algorithm).scene_color) {
        leaveOut(plan, "shadow pass",
                 std::string(algorithmName(algorithm)) + " renders flat IDs, which shadows do not change");
    } else {
        plan.shadows = true;
        plan.shadow_casters = shadowCasters(scene, placed);
    }
}

void planTargets(PassPlan& plan, const Scene& scene, const Observer& observer, const std::vector<Placement>& placed) {
    const std::vector<int> targets = scene.targetIndices();
    bool any_planned = false;
    for (int slot = 0; slot < int(targets.size()); ++slot) {
        const int object = targets[std::size_t(slot)];
        const Placement& p = placed[std::size_t(object)];
        PlannedTarget& t = plan.targets.emplace_back();
        t.object = object;
        t.slot = slot;
        t.skip = p.skip;
        // Out of range costs nothing, wherever it is; an object is an occluder at any distance.
        if (observer.range > 0.0f && p.has_triangles && p.nearest_distance > double(observer.range))
            t.skip = SkipReason::OutOfRange;
        if (t.skip == SkipReason::None) t.rect = conservativeRect(p.extent, observer.width, observer.height);
        if (t.skip == SkipReason::None && t.rect.empty()) t.skip = SkipReason::NoPixelCentre;  // cannot happen; kept safe
        if (t.skip == SkipReason::None)
            any_planned = true;
        else
            leaveOut(plan, "target " + scene.objects[std::size_t(object)].name,
                     t.skip == SkipReason::OutOfRange ? skipReasonText(t.skip) : placementText(p));
    }
    if (any_planned) return;
    plan.target_only_pass = plan.target_only_color = plan.target_only_depth = plan.target_only_depth_texture = false;
    leaveOut(plan, "target-only, compare and reduce passes",
             targets.empty() ? "the scene has no targets" : "no target can cover a pixel centre in this view");
}

// Everything any algorithm might read, every object, every target over the whole view: the
// baseline that the planned run is measured against. Draw order is the planned one, so that both
// runs blend alike.
PassPlan unplannedPlan(const Scene& scene, const Observer& observer, const std::vector<Placement>& placed) {
    PassPlan plan;
    plan.enabled = false;
    plan.scene_color = plan.scene_id = plan.scene_depth_texture = true;
    plan.target_only_pass = plan.target_only_color = plan.target_only_depth = plan.target_only_depth_texture = true;
    plan.blending = true;
    plan.shadows = anyLightCastsShadows(scene);
    if (plan.shadows) plan.shadow_casters = shadowCasters(scene, placed);
    std::vector<int> every(scene.objects.size());
    for (int i = 0; i < int(every.size()); ++i) every[std::size_t(i)] = i;
    plan.scene_draws = drawOrder(scene, placed, every);
    const std::vector<int> targets = scene.targetIndices();
    for (int slot = 0; slot < int(targets.size()); ++slot)
        plan.targets.push_back({targets[std::size_t(slot)], slot, rhi::Rect{0, 0, observer.width, observer.height},
                                SkipReason::None});
    return plan;
}

// Levels apply to planned and unplanned runs alike: they change what is drawn, not what is kept.
void planLevels(PassPlan& plan, const Scene& scene, const Observer& observer, const PlanOptions& options) {
    plan.level_of.assign(scene.objects.size(), 0);
    const bool usable = options.lod_error_px > 0.0 && options.levels && options.levels->size() == scene.meshes.size();
    if (!usable) return;
    plan.lod_error_px = options.lod_error_px;
    plan.lod_relative = options.lod_relative;
    for (int i : plan.scene_draws) {
        const Object& object = scene.objects[std::size_t(i)];
        const MeshData& mesh = scene.meshes[std::size_t(object.mesh)];
        const MeshLevels& levels = (*options.levels)[std::size_t(object.mesh)];
        const int level = chooseLevel(observer, object, mesh, levels, options.lod_error_px, options.lod_relative);
        const int by_pixels = options.lod_relative > 0.0 ? chooseLevel(observer, object, mesh, levels, options.lod_error_px) : level;
        plan.level_of[std::size_t(i)] = level;
        std::string line = object.name + ": " + describeLevel(mesh, levels, level);
        if (by_pixels > level)  // the relative bound held it finer than the pixel bound would
            line += " (the pixel bound alone would take level " + std::to_string(by_pixels) +
                    ", whose silhouette band is more than " + percentText(options.lod_relative) + " of its projected area)";
        plan.levels_chosen.push_back(line);
    }
}

PassPlan planWithoutLevels(const Scene& scene, const Observer& observer, Algorithm algorithm, const PlanOptions& options) {
    const std::vector<Placement> placed = placeObjects(scene, observer);
    if (!options.enabled) {
        PassPlan plan = unplannedPlan(scene, observer, placed);
        plan.compare_as = algorithm;
        return plan;
    }
    PassPlan plan;
    planSceneDraws(plan, scene, placed);
    plan.compare_as = comparisonFor(plan, scene, algorithm);
    planAttachments(plan, plan.compare_as);
    planContrastColour(plan, algorithm);
    planBlending(plan, scene, algorithm);
    planShadows(plan, scene, placed, algorithm);
    planTargets(plan, scene, observer, placed);
    return plan;
}

}  // namespace

namespace {

// Grown outward to whole blocks of the grid; the view is whole blocks, so it stays inside.
rhi::Rect toWholeBlocks(const rhi::Rect& r, const rhi::MultisampleGrid& grid, int width, int height) {
    if (r.empty() || grid.samples() == 1) return r;
    const auto down = [](int v, int step) { return v >= 0 ? v / step * step : -((-v + step - 1) / step * step); };
    const int x0 = std::max(0, down(r.x, grid.columns)), y0 = std::max(0, down(r.y, grid.rows));
    const int x1 = std::min(width, -down(-(r.x + r.width), grid.columns));
    const int y1 = std::min(height, -down(-(r.y + r.height), grid.rows));
    return {x0, y0, x1 - x0, y1 - y0};
}

}  // namespace

PassPlan planPasses(const Scene& scene, const Observer& observer, Algorithm algorithm, const PlanOptions& options) {
    PassPlan plan = planWithoutLevels(scene, observer, algorithm, options);
    plan.multisample = options.multisample;
    plan.pictures = options.pictures;
    for (PlannedTarget& t : plan.targets) t.rect = toWholeBlocks(t.rect, options.multisample, observer.width, observer.height);
    planLevels(plan, scene, observer, options);
    plan.depth = fitDepthRange(scene, observer, plan.scene_draws);
    plan.depth.format = options.depth_format;
    planDepthTrust(plan, scene, observer);
    return plan;
}

namespace {

std::string joined(const std::vector<std::string>& parts, const char* separator) {
    std::string out;
    for (const std::string& part : parts) out += (out.empty() ? "" : separator) + part;
    return out;
}

std::string depthText(bool texture) { return texture ? "depth texture" : "depth buffer"; }

std::string rectText(const rhi::Rect& r) {
    return std::to_string(r.width) + "x" + std::to_string(r.height) + " at (" + std::to_string(r.x) + "," +
           std::to_string(r.y) + ")";
}

std::string sceneAttachments(const PassPlan& plan) {
    std::vector<std::string> parts;
    if (plan.scene_color) parts.push_back("colour");
    if (plan.scene_id) parts.push_back("id");
    parts.push_back(depthText(plan.scene_depth_texture));  // always: occlusion needs it
    return joined(parts, " + ");
}

std::string targetAttachments(const PassPlan& plan) {
    std::vector<std::string> parts;
    if (plan.target_only_color) parts.push_back("colour");
    parts.push_back("id");  // always: the target's coverage
    if (plan.target_only_depth) parts.push_back(depthText(plan.target_only_depth_texture));
    return joined(parts, " + ");
}

std::string sceneDrawsText(const PassPlan& plan, const Scene& scene) {
    int translucent = 0;
    for (int i : plan.scene_draws) translucent += isTranslucent(scene, scene.objects[std::size_t(i)]) ? 1 : 0;
    const int drawn = int(plan.scene_draws.size()), all = int(scene.objects.size());
    std::string text = std::to_string(drawn) + (drawn == all ? "" : " of " + std::to_string(all)) + " objects";
    if (plan.blending && translucent > 0)
        text += " (" + std::to_string(drawn - translucent) + " opaque, then " + std::to_string(translucent) +
                " translucent far to near, blended)";
    return text;
}

// What the compare shader reads: the algorithm's needs, whatever else the plan keeps.
std::string compareText(Algorithm algorithm) {
    const AlgorithmNeeds needs = needsOf(algorithm);
    std::vector<std::string> scene_side, target_side;
    if (needs.scene_color) scene_side.push_back("colour");
    if (needs.scene_id) scene_side.push_back("id");
    if (needs.depth_textures) scene_side.push_back("depth");
    if (needs.target_only_color) target_side.push_back("colour");
    target_side.push_back("id");
    if (needs.depth_textures) target_side.push_back("depth");
    const char* classes = needs.classes > 2 ? "covered, visible, hazy, colour difference" : "covered, visible";
    return std::string("with ") + needs.compare_shader + ": scene " + joined(scene_side, " + ") + " vs target " +
           joined(target_side, " + ") + " -> " + classes;
}

}  // namespace

std::string explainDepthTrust(const PassPlan& plan, const Scene& scene, const std::string& observer_name) {
    std::ostringstream out;
    for (const PlannedTarget& t : plan.targets) {
        if (t.depth_resolution_m <= 0.0) continue;
        out << "depth resolution at " << (observer_name.empty() ? "" : observer_name + " / ")
            << scene.objects[std::size_t(t.object)].name << ": " << t.depth_resolution_m << " m"
            << (t.depth_ambiguous.empty() ? "" : " -> depth_ambiguous: " + t.depth_ambiguous) << "\n";
    }
    return out.str();
}

std::string explainPlan(const PassPlan& plan, const Scene& scene, const Observer& observer, Algorithm algorithm) {
    std::ostringstream out;
    out << "plan for observer " << observer.name << " (" << observer.width << "x" << observer.height << "), "
        << algorithmName(algorithm) << (plan.enabled ? "" : ", unplanned: everything drawn and kept") << ":\n";
    int step = 0;
    if (plan.shadows)
        out << "  " << ++step << ". shadow map: " << plan.shadow_casters.size()
            << " opaque casters, fitted to the targets in view\n";
    out << "  " << ++step << ". whole scene: " << sceneDrawsText(plan, scene) << " -> " << sceneAttachments(plan)
        << "\n";
    for (const PlannedTarget& t : plan.targets) {
        if (!plan.target_only_pass || t.skip != SkipReason::None) continue;
        const std::string& name = scene.objects[std::size_t(t.object)].name;
        const std::string area = std::to_string(t.rect.width) + "x" + std::to_string(t.rect.height);
        if (plan.shadows && plan.target_only_color)
            out << "  " << ++step << ". shadow map: " << name << " alone (it shadows only itself)\n";
        out << "  " << ++step << ". target " << name << " alone in " << rectText(t.rect) << " -> "
            << targetAttachments(plan) << "\n";
        out << "  " << ++step << ". compare " << name << " in " << area << " " << compareText(plan.compare_as) << "\n";
        out << "  " << ++step << ". reduce " << name << ": " << area << " pixels -> counts\n";
    }
    if (plan.depth.fitted)
        out << "depth range: near " << plan.depth.near_plane << ", far " << plan.depth.far_plane
            << " (the observer's " << observer.near_plane << " and " << observer.far_plane
            << ", pulled in to what is drawn: finer depth, the same coverage)\n";
    out << "depth: " << depthFormatText(plan.depth.format) << "\n";
    out << explainDepthTrust(plan, scene);
    if (plan.lod_error_px > 0.0) {
        out << "levels of detail (error at most " << plan.lod_error_px << " px"
            << (plan.lod_relative > 0.0 ? ", silhouette band at most " + percentText(plan.lod_relative) + " of the area" : std::string())
            << "):\n";
        for (const std::string& line : plan.levels_chosen) out << "  " << line << "\n";
    }
    if (!plan.kept.empty()) {
        out << "kept, though the compare does not read it:\n";
        for (const std::string& line : plan.kept) out << "  " << line << "\n";
    }
    if (!plan.left_out.empty()) {
        out << "left out:\n";
        for (const std::string& line : plan.left_out) out << "  " << line << "\n";
    }
    return out.str();
}

}  // namespace synvis
