#include "core/query/visibility_query.hpp"

#include <chrono>
#include <optional>

#include "core/counting/class_counting.hpp"
#include "core/query/lighting.hpp"
#include "core/query/shadow_projection.hpp"
#include "core/counting/count_encoding.hpp"
#include "core/counting/frame_counting.hpp"
#include "core/counting/reduction_support.hpp"
#include "core/query/pass_images.hpp"
#include "core/query/pass_planner.hpp"
#include "core/util/clock.hpp"

namespace synvis {
namespace {


Status checkSize(const Observer& o, const rhi::DeviceDeclaration& device) {
    const int max_w = device.max_target_width, max_h = device.max_target_height;
    if (o.width < 1 || o.height < 1 || o.width > max_w || o.height > max_h)
        return badInput("observer '" + o.name + "': size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                        " is outside what this context supports (1.." + std::to_string(max_w) + " x 1.." +
                        std::to_string(max_h) + ")");
    return {};
}

// The whole scene's attachments, as planned: colour and/or IDs, a depth buffer always (occlusion).
rhi::RenderTargetDesc sceneTargetDesc(const PassPlan& plan, int w, int h) {
    rhi::RenderTargetDesc d{"scene", w, h, {}, true, plan.scene_depth_texture};
    if (plan.scene_color) d.colors.push_back({rhi::TextureFormat::RGBA8, rhi::AttachmentRole::ShadedColor});
    if (plan.scene_id) d.colors.push_back({rhi::TextureFormat::RGBA8, rhi::AttachmentRole::ObjectId});
    return d;
}

// The target alone: its ID (coverage) always, its shaded colour and depth where planned.
rhi::RenderTargetDesc targetOnlyDesc(const PassPlan& plan, int w, int h) {
    rhi::RenderTargetDesc d{"target-only", w, h, {}, plan.target_only_depth || plan.target_only_depth_texture,
                            plan.target_only_depth_texture};
    if (plan.target_only_color) d.colors.push_back({rhi::TextureFormat::RGBA8, rhi::AttachmentRole::ShadedColor});
    d.colors.push_back({rhi::TextureFormat::RGBA8, rhi::AttachmentRole::ObjectId});
    return d;
}

rhi::TextureId attachmentWithRole(rhi::Device& device, rhi::RenderTargetId target, const rhi::RenderTargetDesc& desc,
                                  rhi::AttachmentRole role) {
    for (std::size_t i = 0; i < desc.colors.size(); ++i)
        if (desc.colors[i].role == role) return device.attachment(target, int(i));
    return 0;
}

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

// The shadow map's projection where the plan has a shadow pass and the context can draw one; why
// not, in `warnings`, where it cannot.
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

// One target as it looks with nothing between it and the eye: no fog, shadowed only by itself (its
// own map, in the same projection, so its self-shadows fall where they fall in the whole scene).
Result<rhi::ScenePassDesc> targetAlonePass(rhi::Device& device, const Scene& scene, const Observer& observer,
                                           const PassPlan& plan, const ShadowProjection& shadow,
                                           const PlannedTarget& planned, const glm::mat4& mvp,
                                           const glm::vec4& clear_color) {
    const Object& object = scene.objects[std::size_t(planned.object)];
    rhi::ScenePassDesc alone;
    alone.label = "target only: " + object.name;
    alone.scissor = planned.rect;
    alone.clear_color = clear_color;
    alone.eye = observer.eye;
    alone.fog = false;
    alone.draws = {{planned.object, targetId(planned.slot), mvp}};
    if (shadow.valid && plan.target_only_color && scene.materials[std::size_t(object.material)].alpha >= 1.0f) {
        auto map = drawShadowMap(device, scene, shadow, {planned.object}, 1, "shadow map: " + object.name + " alone",
                                 shadow.texelRect(scene, planned.object));
        if (!map) return map.error();
        alone.shadow_map = *map;
        alone.draws[0].shadow_lookup = shadow.lookupMatrix(object.model);
    }
    return alone;
}

// Ends the device's GPU timer on every way out of a query, errors included.
class GpuTimerScope {
public:
    explicit GpuTimerScope(rhi::Device& device) : device_(device) { device_.beginGpuTimer(); }
    ~GpuTimerScope() {
        if (!stopped_) device_.endGpuTimer();
    }
    double stop() {
        stopped_ = true;
        return device_.endGpuTimer();
    }

private:
    rhi::Device& device_;
    bool stopped_ = false;
};

}  // namespace

Result<QueryResult> runVisibilityQuery(rhi::Device& device, FrameResources& resources, const Scene& scene,
                                       const Observer& observer, Algorithm algorithm, const QueryOptions& options) {
    const auto t_start = Clock::now();
    const rhi::DeviceDeclaration& declared = device.declaration();
    SYNVIS_TRY(checkSize(observer, declared));
    auto reduction = resolveReduction(options.reduction, device.caps(), declared);
    if (!reduction) return reduction.error();
    const PassPlan plan = planPasses(scene, observer, algorithm, {options.plan});
    // What the compare runs: the algorithm asked for, or a cheaper one the plan found equivalent.
    const Algorithm compared = plan.compare_as;
    SYNVIS_TRY(prepareReduction(device, resources, *reduction, compared));
    const bool on_gpu = !declared.compares_on_cpu;
    const int w = observer.width, h = observer.height;
    const AlgorithmNeeds needs = needsOf(compared);
    PassImages images(options.dump_images_dir, observer.name, algorithmName(algorithm));

    QueryResult result;
    result.observer = observer.name;
    result.algorithm = algorithmName(algorithm);
    result.backend = device.name();
    result.reduction = reduction->name();
    result.count_encoding = !on_gpu ? "cpu"
                            : reduction->kind == Reduction::Kind::Occlusion ? "samples-passed"
                            : reduction->kind == Reduction::Kind::Compute   ? "atomic-uint64"
                            : reduction->kind == Reduction::Kind::Mipmap    ? "float32-mipmap"
                                                                            : countEncodingName(classBufferEncoding(device));
    result.width = w;
    result.height = h;

    GpuTimerScope gpu_timer(device);
    const ShadowProjection shadow = shadowProjectionFor(plan, scene, observer, device, result.warnings);

    // Whole scene, as planned: targets in their own IDs, everything else "other".
    const std::vector<int> targets = scene.targetIndices();
    std::vector<std::uint32_t> id_of(scene.objects.size(), kOtherId);
    for (std::size_t slot = 0; slot < targets.size(); ++slot) id_of[std::size_t(targets[slot])] = targetId(int(slot));
    std::vector<glm::mat4> mvp_of;
    for (const Object& object : scene.objects) mvp_of.push_back(modelViewProjection(observer, object.model));
    rhi::ScenePassDesc scene_pass;
    scene_pass.label = "whole scene";
    scene_pass.clear_color = glm::vec4(scene.background, 1.0f);
    scene_pass.eye = observer.eye;
    for (int i : plan.scene_draws) scene_pass.draws.push_back({i, id_of[std::size_t(i)], mvp_of[std::size_t(i)]});

    const auto t_render = Clock::now();
    if (shadow.valid) {
        auto map = drawShadowMap(device, scene, shadow, plan.shadow_casters, 0, "shadow map: whole scene");
        if (!map) return map.error();
        scene_pass.shadow_map = *map;
        for (rhi::ObjectDraw& draw : scene_pass.draws)
            draw.shadow_lookup = shadow.lookupMatrix(scene.objects[std::size_t(draw.object)].model);
    }
    const rhi::RenderTargetDesc scene_desc = sceneTargetDesc(plan, w, h);
    auto scene_target = resources.target(scene_desc);
    if (!scene_target) return scene_target.error();
    SYNVIS_TRY(device.drawScene(*scene_target, scene_pass));
    device.finish();
    result.timing_ms.render += msSince(t_render);
    // Only what this algorithm compares goes to the compare (an unplanned run keeps more).
    const auto sceneInput = [&](bool needed, rhi::AttachmentRole role) -> rhi::TextureId {
        return needed ? attachmentWithRole(device, *scene_target, scene_desc, role) : 0;
    };
    const rhi::TextureId scene_color = sceneInput(needs.scene_color, rhi::AttachmentRole::ShadedColor);
    const rhi::TextureId scene_id = sceneInput(needs.scene_id, rhi::AttachmentRole::ObjectId);
    const rhi::TextureId scene_depth = needs.depth_textures ? device.depthAttachment(*scene_target) : 0;
    SYNVIS_TRY(images.writeAttachment(device, scene_color, w, h, "scene", PassImages::Kind::Color));
    SYNVIS_TRY(images.writeAttachment(device, scene_id, w, h, "false-color", PassImages::Kind::Ids));

    const rhi::RenderTargetDesc target_desc = targetOnlyDesc(plan, w, h);
    rhi::RenderTargetId target_rt = 0;
    if (plan.target_only_pass) {
        auto created = resources.target(target_desc);
        if (!created) return created.error();
        target_rt = *created;
    }
    // Counts some strategies answer only when the frame resolves, after the loop.
    FrameCounting frame_counts(device, resources, *reduction, plan.targets.size());
    std::vector<std::pair<std::size_t, std::size_t>> counted;  // (index in result.targets, ticket)
    for (const PlannedTarget& planned : plan.targets) {
        const Object& object = scene.objects[std::size_t(planned.object)];
        TargetResult& target = result.targets.emplace_back();
        target.name = object.name;
        if (planned.skip != SkipReason::None || planned.rect.empty() || !target_rt) {
            target.not_in_view_reason = skipReasonText(planned.skip);
            finaliseCounts(target);
            continue;
        }
        target.screen_rect = planned.rect;
        const glm::mat4 mvp = mvp_of[std::size_t(planned.object)];

        // The target alone, limited to its screen rectangle.
        const auto t_target = Clock::now();
        auto alone = targetAlonePass(device, scene, observer, plan, shadow, planned, mvp, scene_pass.clear_color);
        if (!alone) return alone.error();
        SYNVIS_TRY(device.drawScene(target_rt, *alone));
        device.finish();
        result.timing_ms.render += msSince(t_target);

        CompareInputs in;
        in.algorithm = compared;
        in.target_id = targetId(planned.slot);
        in.rect = target.screen_rect;
        in.width = w;
        in.height = h;
        in.scene_color = scene_color;
        in.scene_id = scene_id;
        in.scene_depth = scene_depth;
        in.target_color = needs.target_only_color
                              ? attachmentWithRole(device, target_rt, target_desc, rhi::AttachmentRole::ShadedColor)
                              : 0;
        in.target_id_texture = attachmentWithRole(device, target_rt, target_desc, rhi::AttachmentRole::ObjectId);
        in.target_depth = needs.depth_textures ? device.depthAttachment(target_rt) : 0;
        CountTimes times;
        ClassImage classes;
        ClassImage* keep = images.enabled() ? &classes : nullptr;
        auto ticket = frame_counts.add(in, times, keep);
        if (!ticket) return ticket.error();
        result.timing_ms.compare += times.compare_ms;
        result.timing_ms.reduce += times.reduce_ms;
        counted.emplace_back(result.targets.size() - 1, *ticket);

        const rhi::TextureId shown = in.target_color ? in.target_color : in.target_id_texture;
        SYNVIS_TRY(images.writeAttachment(device, shown, w, h, object.name + "-target-only",
                                          in.target_color ? PassImages::Kind::Color : PassImages::Kind::Ids,
                                          target.screen_rect));
        SYNVIS_TRY(images.writeVisibleSurface(w, h, target.screen_rect, classes, object.name + "-visible"));
    }
    CountTimes resolve_times;
    SYNVIS_TRY(frame_counts.resolve(resolve_times));
    result.timing_ms.reduce += resolve_times.reduce_ms;
    for (const auto& [index, ticket] : counted) {
        TargetResult& target = result.targets[index];
        const ClassCounts& counts = frame_counts.counts(ticket);
        target.total = counts.covered;
        target.visible = counts.visible;
        target.hazy = counts.hazy;
        finaliseCounts(target);
        if (target.hazy > 0) target.mean_color_difference = double(counts.difference_sum) / 255.0 / double(target.hazy);
    }
    result.timing_ms.gpu = gpu_timer.stop();
    // The GPU's interval lies inside the CPU's (the query ends after finish()), so a longer one is
    // a broken timer: llvmpipe answers a context's first real query with a timestamp (hours).
    if (result.timing_ms.gpu > msSince(t_start) + 1.0) result.timing_ms.gpu = -1.0;
    SYNVIS_TRY(images.writeAllVisible(w, h));
    result.timing_ms.total = msSince(t_start);
    return result;
}

}  // namespace synvis
