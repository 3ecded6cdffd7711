#include "core/query/visibility_query.hpp"

#include <chrono>
#include <optional>

#include <algorithm>
#include <vector>

#include "core/counting/class_counting.hpp"
#include "core/detection/apparent_contrast.hpp"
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
namespace {

// Every pixel's class in the target's rectangle, by a compare through the class buffer (or on the
// CPU where the device compares there), outside the strategy's timings: what the apparent contrast
// reads where the strategy itself never sees a pixel's class.
Result<ClassImage> pixelClasses(rhi::Device& device, FrameResources& resources, const CompareInputs& in) {
    ClassImage classes;
    CountTimes untimed;
    auto counted = device.declaration().compares_on_cpu
                       ? countOnCpu(device, in, untimed, &classes)
                       : countOnGpu(device, resources, in, Reduction{Reduction::Kind::Cpu, 1}, untimed, &classes);
    if (!counted) return counted.error();
    return classes;
}

// The apparent contrast of what is seen of the target against the ring around it, in the scene's
// shaded colour over its rectangle: the batched frame's measure, from the same pixels.
Result<ContrastMeasure> contrastOf(rhi::Device& device, rhi::TextureId scene_color, const rhi::Rect& rect,
                                   const ClassImage& classes, int ring_px) {
    std::vector<std::uint8_t> colors(std::size_t(rect.area()) * 4);
    SYNVIS_TRY(device.readTexture(scene_color, rect, colors.data(), colors.size()));
    std::vector<std::uint8_t> shows_target(std::size_t(rect.area()), 0);
    for (std::size_t i = 0; i < shows_target.size() && i < classes.size(); ++i)
        shows_target[i] = classes[i].visible || classes[i].hazy;
    return measureApparentContrast(rect.width, rect.height, shows_target, colors, ring_px);
}

}  // namespace

Result<QueryResult> runVisibilityQuery(rhi::Device& device, FrameResources& resources, const Scene& scene,
                                       const Observer& observer, Algorithm algorithm, const QueryOptions& options) {
    const auto t_start = Clock::now();
    const rhi::DeviceDeclaration& declared = device.declaration();
    SYNVIS_TRY(checkObserverSize(observer, declared));
    auto reduction = resolveReduction(options.reduction, device.caps(), declared);
    if (!reduction) return reduction.error();
    const PassPlan plan = planPasses(scene, observer, algorithm, planOptions(device, options));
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
    // The shaded colour the contrast is measured in: the compare's, or kept for it (planContrastColour).
    const rhi::TextureId contrast_color =
        plan.enabled && plan.scene_color ? attachmentWithRole(device, *scene_target, scene_desc, rhi::AttachmentRole::ShadedColor)
                                         : scene_color;
    // Supersampled, the ring is ring_px of the observer's pixels in samples (as the batched frame's).
    const auto grid = sampleGridFor(options.samples);
    const int ring_samples = scene.detection.ring_px * (grid ? std::max(grid->columns, grid->rows) : 1);
    std::vector<ContrastMeasure> contrasts;
    const rhi::TextureId scene_id = sceneInput(needs.scene_id, rhi::AttachmentRole::ObjectId);
    const rhi::TextureId scene_depth = needs.depth_textures ? device.depthAttachment(*scene_target) : 0;
    SYNVIS_TRY(images.writeAttachment(device, scene_color, w, h, "scene", PassImages::Kind::Color));
    SYNVIS_TRY(images.writeAttachment(device, scene_id, w, h, "false-color", PassImages::Kind::Ids));
    if (images.enabled())  // the plan keeps the scene's depth in a texture for this picture
        SYNVIS_TRY(images.writeDepthAttachment(device, device.depthAttachment(*scene_target), w, h,
                                               rhi::depthTextureFormat(declared.scene_depth), plan.depth));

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
        ContrastMeasure& contrast = contrasts.emplace_back();
        if (contrast_color) {
            Result<ClassImage> measured = keep ? Result<ClassImage>(classes) : pixelClasses(device, resources, in);
            if (!measured) return measured.error();
            auto contrast_measured = contrastOf(device, contrast_color, target.screen_rect, *measured, ring_samples);
            if (!contrast_measured) return contrast_measured.error();
            contrast = *contrast_measured;
        } else {
            contrast.absent_reason = "false-color draws no shaded scene to measure contrast in";
        }

        const rhi::TextureId shown = in.target_color ? in.target_color : in.target_id_texture;
        SYNVIS_TRY(images.writeAttachment(device, shown, w, h, object.name + "-target-only",
                                          in.target_color ? PassImages::Kind::Color : PassImages::Kind::Ids,
                                          target.screen_rect));
        SYNVIS_TRY(images.writeVisibleSurface(w, h, target.screen_rect, classes, object.name + "-visible"));
    }
    CountTimes resolve_times;
    SYNVIS_TRY(frame_counts.resolve(resolve_times));
    result.timing_ms.reduce += resolve_times.reduce_ms;
    for (std::size_t c = 0; c < counted.size(); ++c) {
        const auto& [index, ticket] = counted[c];
        applyCounts(result.targets[index], frame_counts.counts(ticket));
        result.targets[index].contrast = contrasts[c].contrast;
        result.targets[index].contrast_absent_reason = contrasts[c].absent_reason;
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
