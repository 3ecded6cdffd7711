// raycast's Embree side: the device, one object-space scene per mesh and level of detail (built when
// first drawn, kept until the next upload), the instance scenes a pass casts into, the intersection
// filter (cut-away texels, translucent layers), and the threads that cast.
#pragma once
#include <embree3/rtcore.h>

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <synvis/scene.hpp>

#include "backends/raycast/raycast_device.hpp"
#include "raycast/embree_geometry.hpp"

namespace synvis {

// A surface a ray passed through: a translucent layer in front of the first opaque hit.
struct RayLayer {
    float t = 0.0f;
    unsigned instance = 0, primitive = 0;
    float u = 0.0f, v = 0.0f;
};

constexpr int kMaxRayLayers = 16;  // translucent layers kept per ray (the nearest ones)

// What one instance of a pass is drawn with: its object's material, as the filter needs it.
struct InstanceSurface {
    const Image* cut_out = nullptr;  // the cut-out texture, null when not cut out
    float alpha = 1.0f, cutoff = 0.0f;
    bool translucent = false;
};

// The context every ray passes: Embree's first (the filter receives a pointer to it).
struct RayContext {
    RTCIntersectContext base;
    const InstanceSurface* instances = nullptr;
    int layer_count = 0;
    RayLayer layers[kMaxRayLayers];
};

// A closest hit: the instance (draw), triangle and barycentrics, or instance == RTC_INVALID_GEOMETRY_ID.
struct RayResult {
    unsigned instance = RTC_INVALID_GEOMETRY_ID, primitive = 0;
    float u = 0.0f, v = 0.0f, t = 0.0f;
};

// The mesh of one scene at one level, in object space.
struct MeshScene {
    RTCScene scene = nullptr;
    raycast::SurfaceData surface;  // mesh and the level's indices, for the filter
    bool filtered = false;         // has the intersection filter (some draw of it cuts out or is translucent)
};

// Draws as instances of their mesh scenes, in one top-level scene: a pass's (or a group's of it),
// or a shadow slot's casters. Instance IDs are indices into the list given.
struct InstanceScene {
    RTCScene scene = nullptr;
    std::vector<InstanceSurface> surfaces;
    InstanceScene() = default;
    InstanceScene(const InstanceScene&) = delete;
    InstanceScene& operator=(const InstanceScene&) = delete;
    ~InstanceScene() { if (scene) rtcReleaseScene(scene); }
};

struct RaycastDevice::Rays {
    RTCDevice device = nullptr;
    std::string last_error;
    int threads = 1;
    std::vector<std::vector<std::unique_ptr<MeshScene>>> meshes;  // [mesh][level]
    double mesh_build_ms = 0.0, instance_build_ms = 0.0;           // what building has cost so far
    // drawShadowMap's two slots: the casters as instances in the light's clip space.
    struct ShadowSlot {
        rhi::TextureId texture = 0;  // the handle a scene pass names (ScenePassDesc::shadow_map)
        std::unique_ptr<InstanceScene> casters;
    };
    ShadowSlot shadow_slots[2];

    Rays();
    ~Rays();
    void clearMeshes();
    // The mesh scene of `object` at `level`, built (or rebuilt with the filter) when needed.
    Result<const MeshScene*> meshScene(const Scene& scene, const std::vector<MeshLevels>& levels, int object, int level);
    // The draws as instances, each with `transforms[i]` (object -> the rays' space, column-major 4x4,
    // affine). Null on failure (the message in last_error).
    Result<std::unique_ptr<InstanceScene>> instances(const Scene& scene, const std::vector<MeshLevels>& levels,
                                                     const std::vector<rhi::ObjectDraw>& draws,
                                                     const std::vector<glm::mat4>& transforms);
    // The closest surface that is there (not cut away, not translucent), translucent layers before it
    // (of any t; the caller keeps those nearer) in context.layers.
    static void cast(const InstanceScene& scene, const glm::dvec3& origin, const glm::dvec3& direction, float t_near,
                     float t_far, RayContext& context, RayResult& hit);

    // Calls rows(first, last) over [0, count) in chunks on `threads` threads (the caller's among them).
    void parallelRows(int count, const std::function<void(int first, int last)>& rows);

private:
    struct Pool;
    std::unique_ptr<Pool> pool_;
};

}  // namespace synvis
