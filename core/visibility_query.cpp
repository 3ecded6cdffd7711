#include "core/visibility_query.hpp"

#include <algorithm>
#include <chrono>

#include "core/class_counting.hpp"
#include "core/count_encoding.hpp"
#include "core/pass_images.hpp"
#include "core/screen_rect.hpp"

namespace synvis {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

Status checkSize(const Observer& o, const Caps& caps) {
    if (o.width < 1 || o.height < 1 || o.width > caps.maxTargetWidth() || o.height > caps.maxTargetHeight())
        return badInput("observer '" + o.name + "': size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                        " is outside what this context supports (1.." + std::to_string(caps.maxTargetWidth()) +
                        " x 1.." + std::to_string(caps.maxTargetHeight()) + ")");
    return {};
}

// Colour where the algorithm compares colours, IDs where it compares IDs; depth for occlusion.
rhi::RenderTargetDesc sceneTargetDesc(const AlgorithmNeeds& needs, int w, int h) {
    rhi::RenderTargetDesc d{"scene", w, h, {}, true, needs.depth_textures};
    if (needs.scene_color) d.colors.push_back({rhi::TextureFormat::RGBA8, rhi::AttachmentRole::ShadedColor});
    if (needs.scene_id) d.colors.push_back({rhi::TextureFormat::RGBA8, rhi::AttachmentRole::ObjectId});
    return d;
}

// The target alone: its ID (coverage) always, its shaded colour where compared. Depth only
// matters when colour is kept: a target hiding part of itself shows its front surface.
rhi::RenderTargetDesc targetOnlyDesc(const AlgorithmNeeds& needs, int w, int h) {
    rhi::RenderTargetDesc d{"target-only", w, h, {}, needs.target_only_color || needs.depth_textures,
                            needs.depth_textures};
    if (needs.target_only_color) d.colors.push_back({rhi::TextureFormat::RGBA8, rhi::AttachmentRole::ShadedColor});
    d.colors.push_back({rhi::TextureFormat::RGBA8, rhi::AttachmentRole::ObjectId});
    return d;
}

rhi::TextureId attachmentWithRole(rhi::Device& device, rhi::RenderTargetId target, const rhi::RenderTargetDesc& desc,
                                  rhi::AttachmentRole role) {
    for (std::size_t i = 0; i < desc.colors.size(); ++i)
        if (desc.colors[i].role == role) return device.attachment(target, int(i));
    return 0;
}

Result<Reduction> resolveReduction(const Reduction& asked, const Caps& caps) {
    using Kind = Reduction::Kind;
    if (!caps.shaders) {
        if (asked.kind == Kind::PingPong || asked.kind == Kind::CopyReduce)
            return unavailable("reduction " + asked.name() +
                               " needs shaders; this back end compares and counts on the CPU (use --reduction cpu)");
        return Reduction{Kind::Cpu, 1};
    }
    // The GPU steps render into textures: through FBOs (pingpong) or through the drawable (copy-reduce).
    const Kind gpu_steps = caps.framebuffer_object ? Kind::PingPong : Kind::CopyReduce;
    if (asked.kind == Kind::Auto) return Reduction{gpu_steps, 1};
    if (asked.kind != Kind::Cpu && asked.kind != gpu_steps)
        return unavailable("reduction " + asked.name() + " does not exist on this back end: it renders into textures " +
                           (caps.framebuffer_object ? "through framebuffer objects (use pingpong:K)"
                                                    : "by copying the drawable (use copy-reduce:K)"));
    return asked;
}

// Opaque objects first, then translucent ones far to near, so each blends over what is behind it.
std::vector<int> drawOrder(const Scene& scene, const Observer& observer) {
    std::vector<int> opaque, translucent;
    for (int i = 0; i < int(scene.objects.size()); ++i)
        (scene.materials[std::size_t(scene.objects[std::size_t(i)].material)].alpha < 1.0f ? translucent : opaque)
            .push_back(i);
    const auto distance = [&](int i) {
        return glm::length(glm::vec3(scene.objects[std::size_t(i)].model[3]) - observer.eye);
    };
    std::stable_sort(translucent.begin(), translucent.end(), [&](int a, int b) { return distance(a) > distance(b); });
    opaque.insert(opaque.end(), translucent.begin(), translucent.end());
    return opaque;
}

}  // namespace

Result<QueryResult> runVisibilityQuery(rhi::Device& device, FrameResources& resources, const Scene& scene,
                                       const Observer& observer, Algorithm algorithm, const QueryOptions& options) {
    const auto t_start = Clock::now();
    SYNVIS_TRY(checkSize(observer, device.caps()));
    auto reduction = resolveReduction(options.reduction, device.caps());
    if (!reduction) return reduction.error();
    const bool on_gpu = device.caps().shaders;
    const int w = observer.width, h = observer.height;
    const AlgorithmNeeds needs = needsOf(algorithm);
    PassImages images(options.dump_images_dir, observer.name, algorithmName(algorithm));

    QueryResult result;
    result.observer = observer.name;
    result.algorithm = algorithmName(algorithm);
    result.backend = device.name();
    result.reduction = reduction->name();
    result.count_encoding = on_gpu ? countEncodingName(chooseCountEncoding(device.caps())) : "cpu";
    result.width = w;
    result.height = h;

    // Whole scene: every object, targets in their own IDs, everything else "other".
    const std::vector<int> targets = scene.targetIndices();
    std::vector<std::uint32_t> id_of(scene.objects.size(), kOtherId);
    for (std::size_t slot = 0; slot < targets.size(); ++slot) id_of[std::size_t(targets[slot])] = targetId(int(slot));
    rhi::ScenePassDesc scene_pass;
    scene_pass.label = "whole scene";
    scene_pass.clear_color = glm::vec4(scene.background, 1.0f);
    scene_pass.eye = observer.eye;
    std::vector<glm::mat4> mvp_of;
    for (const Object& object : scene.objects) mvp_of.push_back(modelViewProjection(observer, object.model));
    for (int i : drawOrder(scene, observer))
        scene_pass.draws.push_back({i, id_of[std::size_t(i)], mvp_of[std::size_t(i)]});

    const auto t_render = Clock::now();
    const rhi::RenderTargetDesc scene_desc = sceneTargetDesc(needs, w, h);
    auto scene_target = resources.target(scene_desc);
    if (!scene_target) return scene_target.error();
    SYNVIS_TRY(device.drawScene(*scene_target, scene_pass));
    device.finish();
    result.timing_ms.render += msSince(t_render);
    const rhi::TextureId scene_color = attachmentWithRole(device, *scene_target, scene_desc, rhi::AttachmentRole::ShadedColor);
    const rhi::TextureId scene_id = attachmentWithRole(device, *scene_target, scene_desc, rhi::AttachmentRole::ObjectId);
    SYNVIS_TRY(images.writeAttachment(device, scene_color, w, h, "scene", PassImages::Kind::Color));
    SYNVIS_TRY(images.writeAttachment(device, scene_id, w, h, "false-color", PassImages::Kind::Ids));

    const rhi::RenderTargetDesc target_desc = targetOnlyDesc(needs, w, h);
    auto target_rt = resources.target(target_desc);
    if (!target_rt) return target_rt.error();
    for (std::size_t slot = 0; slot < targets.size(); ++slot) {
        const int object_index = targets[slot];
        const Object& object = scene.objects[std::size_t(object_index)];
        TargetResult& target = result.targets.emplace_back();
        target.name = object.name;
        const glm::mat4 mvp = mvp_of[std::size_t(object_index)];
        target.screen_rect = screenRect(scene.meshes[std::size_t(object.mesh)], mvp, w, h);
        if (target.screen_rect.empty()) {  // off-screen or behind the eye: nothing to draw
            finaliseCounts(target);
            continue;
        }

        // The target alone, limited to its screen rectangle.
        const auto t_target = Clock::now();
        rhi::ScenePassDesc alone;
        alone.label = "target only: " + object.name;
        alone.scissor = target.screen_rect;
        alone.clear_color = scene_pass.clear_color;
        alone.eye = observer.eye;
        alone.fog = false;  // the target as it looks with nothing between it and the eye
        alone.draws = {{object_index, targetId(int(slot)), mvp}};
        SYNVIS_TRY(device.drawScene(*target_rt, alone));
        device.finish();
        result.timing_ms.render += msSince(t_target);

        CompareInputs in;
        in.algorithm = algorithm;
        in.target_id = targetId(int(slot));
        in.rect = target.screen_rect;
        in.width = w;
        in.height = h;
        in.scene_color = scene_color;
        in.scene_id = scene_id;
        in.target_color = attachmentWithRole(device, *target_rt, target_desc, rhi::AttachmentRole::ShadedColor);
        in.target_id_texture = attachmentWithRole(device, *target_rt, target_desc, rhi::AttachmentRole::ObjectId);
        in.scene_depth = device.depthAttachment(*scene_target);
        in.target_depth = device.depthAttachment(*target_rt);
        CountTimes times;
        ClassImage classes;
        ClassImage* keep = images.enabled() ? &classes : nullptr;
        auto counts = on_gpu ? countOnGpu(device, resources, in, *reduction, times, keep)
                             : countOnCpu(device, in, times, keep);
        if (!counts) return counts.error();
        result.timing_ms.compare += times.compare_ms;
        result.timing_ms.reduce += times.reduce_ms;
        target.total = counts->covered;
        target.visible = counts->visible;
        target.hazy = counts->hazy;
        finaliseCounts(target);
        if (target.hazy > 0) target.mean_color_difference = double(counts->difference_sum) / 255.0 / double(target.hazy);

        const rhi::TextureId shown = in.target_color ? in.target_color : in.target_id_texture;
        SYNVIS_TRY(images.writeAttachment(device, shown, w, h, object.name + "-target-only",
                                          in.target_color ? PassImages::Kind::Color : PassImages::Kind::Ids,
                                          target.screen_rect));
        SYNVIS_TRY(images.writeVisibleSurface(w, h, target.screen_rect, classes, object.name + "-visible"));
    }
    result.timing_ms.total = msSince(t_start);
    return result;
}

}  // namespace synvis
