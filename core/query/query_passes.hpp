// The passes one observer's query is made of, built the same way for the one-at-a-time query
// (visibility_query.cpp) and the batched frame (core/frame/): the same descriptions, shadow maps and
// target-alone passes, so the two paths cannot drift apart.
#pragma once
#include <string>
#include <vector>

#include <synvis/evaluation_options.hpp>
#include <synvis/reduction.hpp>
#include <synvis/results.hpp>
#include <synvis/scene.hpp>

#include "core/counting/class_counting.hpp"
#include "core/query/pass_planner.hpp"
#include "core/query/sample_grid.hpp"
#include "core/query/shadow_projection.hpp"
#include "core/rhi/device_declaration.hpp"
#include "core/rhi/rhi.hpp"

namespace synvis {

// The level of detail the plan draws the object at (0 where it chose none).
int levelOf(const PassPlan& plan, int object);

// The plan's options for a query or frame: the device's levels of detail go with the bound.
inline PlanOptions planOptions(const rhi::Device& device, const QueryOptions& options) {
    const bool pictures = !options.dump_images_dir.empty() || options.pass_images != nullptr;
    return {options.plan, options.lod_error_px, &device.meshLevels(), device.declaration().scene_depth,
            multisampleGridOf(options.samples, options.sample_pattern), pictures, options.lod_relative};
}

// Bad input naming the observer when the plan's depth range (its near and far, pulled in to what is
// drawn) is still past what the plan's depth format draws (depthRangeProblemFor: 24-bit far / near
// at most 2^24; reversed float far / near at most 2^100).
Status checkDepthRange(const Observer& observer, const PassPlan& plan);

// Bad input naming the observer when its size is outside what the device renders.
Status checkObserverSize(const Observer& observer, const rhi::DeviceDeclaration& device);

// The whole scene's attachments, as planned: colour and/or IDs, a depth buffer always (occlusion).
rhi::RenderTargetDesc sceneTargetDesc(const PassPlan& plan, int width, int height);
// The target alone: its ID (coverage) always, its shaded colour and depth where planned.
rhi::RenderTargetDesc targetOnlyDesc(const PassPlan& plan, int width, int height);

// The texture of the first attachment with `role`, or 0.
rhi::TextureId attachmentWithRole(const rhi::Device& device, rhi::RenderTargetId target,
                                  const rhi::RenderTargetDesc& desc, rhi::AttachmentRole role);

// The shadow map's projection where the plan has a shadow pass and the context can draw one; why
// not, in `warnings`, where it cannot.
ShadowProjection shadowProjectionFor(const PassPlan& plan, const Scene& scene, const Observer& observer,
                                     const rhi::Device& device, std::vector<std::string>& warnings);

// An object's matrices for one observer, all made from the eye-relative model in double and
// rounded once: what its draws carry.
struct ObjectMatrices {
    glm::mat4 mvp{1.0f};        // modelViewProjectionFor, with the plan's depth range and format
    glm::mat4 eye_model{1.0f};  // eyeRelativeModel, for lighting and fog
};

// Every object's matrices for this observer.
std::vector<ObjectMatrices> objectMatrices(const Scene& scene, const Observer& observer, const PassPlan& plan);

// A draw of `object` with `id` and its matrices.
rhi::ObjectDraw objectDraw(int object, std::uint32_t id, const ObjectMatrices& matrices);

// The whole-scene pass as planned: targets in their own IDs, everything else "other"; its shadow map
// (slot 0) drawn first where `shadow` is valid. `matrices_of` holds each object's for this observer.
Result<rhi::ScenePassDesc> wholeScenePass(rhi::Device& device, const Scene& scene, const PassPlan& plan,
                                          const ShadowProjection& shadow,
                                          const std::vector<ObjectMatrices>& matrices_of);

// Whether targetAlonePass draws the target's own shadow map (slot 1) first.
bool targetAloneHasShadowMap(const Scene& scene, const PassPlan& plan, const ShadowProjection& shadow,
                             const PlannedTarget& planned);

// One target as it looks with nothing between it and the eye: no fog, shadowed only by itself (its
// own map in slot 1, in the same projection, so its self-shadows fall where they fall in the whole
// scene), limited to its screen rectangle.
Result<rhi::ScenePassDesc> targetAlonePass(rhi::Device& device, const Scene& scene, const PassPlan& plan,
                                           const ShadowProjection& shadow, const PlannedTarget& planned,
                                           const ObjectMatrices& matrices, const glm::vec4& clear_color);

// The result of a target the plan gives no passes: counts 0, status out_of_range or not_in_view.
TargetResult skippedTarget(const std::string& name, SkipReason skip);

// A counted target's result before its counts: its name, screen rectangle and depth trust.
TargetResult plannedTarget(const std::string& name, const PlannedTarget& planned);

// Fills the target's counts, hidden, fractions, status and mean colour difference from its classes:
// the one place both paths turn class counts into a result. A count the plan could not trust to
// depth (PlannedTarget::depth_ambiguous) gets status depth_ambiguous.
void applyCounts(TargetResult& target, const ClassCounts& counts);

// The name of what holds counts on the GPU for this reduction ("uint32", "samples-passed", "cpu").
std::string countEncodingText(const rhi::Device& device, const Reduction& reduction);

// Ends the device's GPU timer on every way out of a query, errors included.
class GpuTimerScope {
public:
    explicit GpuTimerScope(rhi::Device& device) : device_(device) { device_.beginGpuTimer(); }
    ~GpuTimerScope() {
        if (!stopped_) device_.endGpuTimer();
    }
    GpuTimerScope(const GpuTimerScope&) = delete;
    GpuTimerScope& operator=(const GpuTimerScope&) = delete;
    double stop() {
        stopped_ = true;
        return device_.endGpuTimer();
    }

private:
    rhi::Device& device_;
    bool stopped_ = false;
};

}  // namespace synvis
