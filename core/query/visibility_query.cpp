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
#include "core/query/query_passes.hpp"
#include "core/query/sample_grid.hpp"
#include "core/util/clock.hpp"

namespace synvis {

Result<QueryResult> runVisibilityQuery(rhi::Device& device, FrameResources& resources, const Scene& scene,
                                       const Observer& observer, Algorithm algorithm, const QueryOptions& options) {
    const auto t_start = Clock::now();
    const rhi::DeviceDeclaration& declared = device.declaration();
    SYNVIS_TRY(checkObserverSize(observer, declared));
    auto reduction = resolveReduction(options.reduction, device.caps(), declared);
    if (!reduction) return reduction.error();
    const PassPlan plan = planPasses(scene, observer, algorithm, planOptions(device, options.plan, options.lod_error_px,
                                                                              multisampleGridOf(options.samples, options.sample_pattern)));
    SYNVIS_TRY(checkDepthRange(observer, plan));
    // What the compare runs: the algorithm asked for, or a cheaper one the plan found equivalent.
    const Algorithm compared = plan.compare_as;
    SYNVIS_TRY(prepareReduction(device, resources, *reduction, compared));
    const int w = observer.width, h = observer.height;
    const AlgorithmNeeds needs = needsOf(compared);
    PassImages images(options, observer.name, algorithmName(algorithm));

    QueryResult result;
    result.observer = observer.name;
    result.algorithm = algorithmName(algorithm);
    result.backend = device.name();
    result.reduction = reduction->name();
    result.count_encoding = countEncodingText(device, *reduction);
    result.width = w;
    result.height = h;

    GpuTimerScope gpu_timer(device);
    const ShadowProjection shadow = shadowProjectionFor(plan, scene, observer, device, result.warnings);

    const std::vector<ObjectMatrices> matrices_of = objectMatrices(scene, observer, plan);
    const auto t_render = Clock::now();
    auto whole = wholeScenePass(device, scene, plan, shadow, matrices_of);
    if (!whole) return whole.error();
    const rhi::ScenePassDesc& scene_pass = *whole;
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
        if (planned.skip != SkipReason::None || planned.rect.empty() || !target_rt) {
            result.targets.push_back(skippedTarget(object.name, planned.skip));
            continue;
        }
        TargetResult& target = result.targets.emplace_back(plannedTarget(object.name, planned));

        // The target alone, limited to its screen rectangle.
        const auto t_target = Clock::now();
        auto alone = targetAlonePass(device, scene, plan, shadow, planned, matrices_of[std::size_t(planned.object)],
                                     scene_pass.clear_color);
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
        applyCounts(result.targets[index], frame_counts.counts(ticket));
        // Contrast is measured where the scene's colour is on the CPU: the batched frame.
        result.targets[index].contrast_absent_reason =
            "one query at a time counts on the GPU and reads no scene colour back (the batched frame measures it)";
    }
    assessDetections(result, observer, scene.detection);
    result.timing_ms.gpu = gpu_timer.stop();
    // The GPU's interval lies inside the CPU's (the query ends after finish()), so a longer one is
    // a broken timer: llvmpipe answers a context's first real query with a timestamp (hours).
    if (result.timing_ms.gpu > msSince(t_start) + 1.0) result.timing_ms.gpu = -1.0;
    SYNVIS_TRY(images.writeAllVisible(w, h));
    result.timing_ms.total = msSince(t_start);
    return result;
}

}  // namespace synvis
