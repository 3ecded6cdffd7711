#include "core/query/query_passes.hpp"

#include <optional>

#include "core/counting/class_counting.hpp"
#include "core/counting/count_encoding.hpp"
#include "core/query/lighting.hpp"
#include "core/query/pixel_compare.hpp"

namespace synvis {
namespace {

// Shadows need depth textures and a shadowing light among the first kMaxDirectionalLights.
Status shadowsUsable(const Caps& caps, const Lighting& lighting) {
    if (!caps.depth_texture)
        return unavailable("shadows need depth textures (GL 1.4 / ARB_depth_texture), which this context lacks: "
                           "the scene is rendered without shadows");
    if (lighting.shadow_light < 0)
        return unavailable("the directional light with \"shadows\": true comes after the first " +
                           std::to_string(kMaxDirectionalLights) + " directional lights, which are all that are drawn: " +
                           "the scene is rendered without shadows");
    return {};
}

Result<rhi::TextureId> drawShadowMap(rhi::Device& device, const Scene& scene, const ShadowProjection& shadow,
                                     const std::vector<int>& casters, int slot, std::string label,
                                     std::optional<rhi::Rect> scissor = std::nullopt) {
    rhi::ShadowMapPassDesc pass;
    pass.label = std::move(label);
    pass.slot = slot;
    pass.size = shadow.size;
    pass.scissor = scissor;
    for (int i : casters) pass.casters.push_back({i, 0, shadow.casterMatrix(scene.objects[std::size_t(i)].model)});
    return device.drawShadowMap(pass);
}

}  // namespace

int levelOf(const PassPlan& plan, int object) {
    return object >= 0 && object < int(plan.level_of.size()) ? plan.level_of[std::size_t(object)] : 0;
}

Status checkDepthRange(const Observer& o, const PassPlan& plan) {
    if (plan.scene_draws.empty()) return {};  // nothing drawn, nothing lost
    const Observer drawn = withDepthRange(o, plan.depth);
    if (const std::string problem = depthRangeProblemFor(drawn.near_plane, drawn.far_plane, plan.depth.format);
        !problem.empty())
        return badInput("observer '" + o.name + "': " + (plan.depth.fitted ? "fitted to what is drawn, " : "") +
                        problem);
    return {};
}

Status checkObserverSize(const Observer& o, const rhi::DeviceDeclaration& device) {
    const int max_w = device.max_target_width, max_h = device.max_target_height;
    if (o.width < 1 || o.height < 1 || o.width > max_w || o.height > max_h)
        return badInput("observer '" + o.name + "': size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                        " is outside what this context supports (1.." + std::to_string(max_w) + " x 1.." +
                        std::to_string(max_h) + ")");
    return {};
}

rhi::RenderTargetDesc sceneTargetDesc(const PassPlan& plan, int w, int h) {
    rhi::RenderTargetDesc d{"scene", w, h, {}, true, plan.scene_depth_texture || plan.pictures, plan.multisample};
    if (plan.scene_color) d.colors.push_back({rhi::TextureFormat::RGBA8, rhi::AttachmentRole::ShadedColor});
    if (plan.scene_id) d.colors.push_back({rhi::TextureFormat::RGBA8, rhi::AttachmentRole::ObjectId});
    return d;
}

rhi::RenderTargetDesc targetOnlyDesc(const PassPlan& plan, int w, int h) {
    rhi::RenderTargetDesc d{"target-only", w, h, {}, plan.target_only_depth || plan.target_only_depth_texture,
                            plan.target_only_depth_texture, plan.multisample};
    if (plan.target_only_color) d.colors.push_back({rhi::TextureFormat::RGBA8, rhi::AttachmentRole::ShadedColor});
    d.colors.push_back({rhi::TextureFormat::RGBA8, rhi::AttachmentRole::ObjectId});
    return d;
}

rhi::TextureId attachmentWithRole(const rhi::Device& device, rhi::RenderTargetId target,
                                  const rhi::RenderTargetDesc& desc, rhi::AttachmentRole role) {
    for (std::size_t i = 0; i < desc.colors.size(); ++i)
        if (desc.colors[i].role == role) return device.attachment(target, int(i));
    return 0;
}

ShadowProjection shadowProjectionFor(const PassPlan& plan, const Scene& scene, const Observer& observer,
                                     const rhi::Device& device, std::vector<std::string>& warnings) {
    if (!plan.shadows) return {};
    if (shadowingLightCount(scene) > 1)
        warnings.push_back("more than one directional light has \"shadows\": true; only the first casts them");
    const Lighting lighting = lightingOf(scene);
    if (Status usable = shadowsUsable(device.caps(), lighting); !usable) {
        warnings.push_back(usable.error().message);
        return {};
    }
    return fitShadowProjection(scene, observer, plan.shadow_casters, lighting.to_light[lighting.shadow_light],
                               std::min(device.declaration().max_target_width, device.declaration().max_target_height));
}

std::vector<ObjectMatrices> objectMatrices(const Scene& scene, const Observer& observer, const PassPlan& plan) {
    const Observer drawn = withDepthRange(observer, plan.depth);
    std::vector<ObjectMatrices> matrices_of;
    matrices_of.reserve(scene.objects.size());
    for (const Object& object : scene.objects)
        matrices_of.push_back({modelViewProjectionFor(drawn, object.model, plan.depth.format),
                               glm::mat4(eyeRelativeModel(object.model, drawn.eye))});
    return matrices_of;
}

rhi::ObjectDraw objectDraw(int object, std::uint32_t id, const ObjectMatrices& matrices) {
    rhi::ObjectDraw draw{object, id, matrices.mvp};
    draw.eye_model = matrices.eye_model;
    return draw;
}

Result<rhi::ScenePassDesc> wholeScenePass(rhi::Device& device, const Scene& scene, const PassPlan& plan,
                                          const ShadowProjection& shadow,
                                          const std::vector<ObjectMatrices>& matrices_of) {
    const std::vector<int> targets = scene.targetIndices();
    std::vector<std::uint32_t> id_of(scene.objects.size(), kOtherId);
    for (std::size_t slot = 0; slot < targets.size(); ++slot) id_of[std::size_t(targets[slot])] = targetId(int(slot));
    rhi::ScenePassDesc pass;
    pass.label = "whole scene";
    pass.clear_color = glm::vec4(scene.background, 1.0f);
    for (int i : plan.scene_draws) {
        rhi::ObjectDraw& draw = pass.draws.emplace_back(objectDraw(i, id_of[std::size_t(i)], matrices_of[std::size_t(i)]));
        draw.level = levelOf(plan, i);
    }
    if (shadow.valid) {
        auto map = drawShadowMap(device, scene, shadow, plan.shadow_casters, 0, "shadow map: whole scene");
        if (!map) return map.error();
        pass.shadow_map = *map;
        for (rhi::ObjectDraw& draw : pass.draws)
            draw.shadow_lookup = shadow.lookupMatrix(scene.objects[std::size_t(draw.object)].model);
    }
    return pass;
}

bool targetAloneHasShadowMap(const Scene& scene, const PassPlan& plan, const ShadowProjection& shadow,
                             const PlannedTarget& planned) {
    const Object& object = scene.objects[std::size_t(planned.object)];
    return shadow.valid && plan.target_only_color && scene.materials[std::size_t(object.material)].alpha >= 1.0f;
}

Result<rhi::ScenePassDesc> targetAlonePass(rhi::Device& device, const Scene& scene, const PassPlan& plan,
                                           const ShadowProjection& shadow, const PlannedTarget& planned,
                                           const ObjectMatrices& matrices, const glm::vec4& clear_color) {
    const Object& object = scene.objects[std::size_t(planned.object)];
    rhi::ScenePassDesc alone;
    alone.label = "target only: " + object.name;
    alone.scissor = planned.rect;
    alone.clear_color = clear_color;
    alone.fog = false;
    alone.draws = {objectDraw(planned.object, targetId(planned.slot), matrices)};
    alone.draws[0].level = levelOf(plan, planned.object);
    if (targetAloneHasShadowMap(scene, plan, shadow, planned)) {
        auto map = drawShadowMap(device, scene, shadow, {planned.object}, 1, "shadow map: " + object.name + " alone",
                                 shadow.texelRect(scene, planned.object));
        if (!map) return map.error();
        alone.shadow_map = *map;
        alone.draws[0].shadow_lookup = shadow.lookupMatrix(object.model);
    }
    return alone;
}

TargetResult skippedTarget(const std::string& name, SkipReason skip) {
    TargetResult target;
    target.name = name;
    target.not_in_view_reason = skipReasonText(skip);
    finaliseCounts(target);
    if (skip == SkipReason::OutOfRange) target.status = TargetStatus::OutOfRange;
    return target;
}

TargetResult plannedTarget(const std::string& name, const PlannedTarget& planned) {
    TargetResult target;
    target.name = name;
    target.screen_rect = planned.rect;
    target.depth_resolution_m = planned.depth_resolution_m;
    target.depth_ambiguous_reason = planned.depth_ambiguous;
    return target;
}

void applyCounts(TargetResult& target, const ClassCounts& counts) {
    target.total = counts.covered;
    target.visible = counts.visible;
    target.hazy = counts.hazy;
    finaliseCounts(target);
    if (target.status == TargetStatus::Ok && !target.depth_ambiguous_reason.empty())
        target.status = TargetStatus::DepthAmbiguous;
    if (target.hazy > 0) target.mean_color_difference = double(counts.difference_sum) / 255.0 / double(target.hazy);
}

std::string countEncodingText(const rhi::Device& device, const Reduction& reduction) {
    if (device.declaration().compares_on_cpu) return "cpu";
    switch (reduction.kind) {
        case Reduction::Kind::Occlusion: return "samples-passed";
        case Reduction::Kind::Compute: return "atomic-uint64";
        case Reduction::Kind::Mipmap: return "float32-mipmap";
        default: return countEncodingName(classBufferEncoding(device));
    }
}

}  // namespace synvis
