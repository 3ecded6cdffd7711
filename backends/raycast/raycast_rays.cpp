#include "backends/raycast/raycast_rays.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <limits>

#include "raycast/embree_scene.hpp"

namespace synvis {

namespace {

double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// Cut-away texels are not there; translucent surfaces are kept as layers and passed through, so the
// closest hit is the first opaque surface. A ray may meet a triangle more than once (spatial splits
// put it in several leaves): a layer is kept once.
void surfaceFilter(const RTCFilterFunctionNArguments* args) {
    const auto* mesh = static_cast<const MeshScene*>(args->geometryUserPtr);
    auto* context = reinterpret_cast<RayContext*>(args->context);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const unsigned instance = RTCHitN_instID(args->hit, args->N, i, 0);
        const InstanceSurface& surface = context->instances[instance];
        const unsigned primitive = RTCHitN_primID(args->hit, args->N, i);
        const float u = RTCHitN_u(args->hit, args->N, i), v = RTCHitN_v(args->hit, args->N, i);
        if (surface.cut_out) {
            raycast::SurfaceData cut = mesh->surface;
            cut.image = surface.cut_out;
            cut.alpha = surface.alpha;
            cut.cutoff = surface.cutoff;
            if (raycast::cutAway(cut, primitive, u, v)) {
                args->valid[i] = 0;
                continue;
            }
        }
        if (!surface.translucent) continue;
        args->valid[i] = 0;
        // During the filter the ray's tfar holds the candidate hit's distance.
        const RayLayer layer{RTCRayN_tfar(args->ray, args->N, i), instance, primitive, u, v};
        bool seen = false;
        for (int k = 0; k < context->layer_count && !seen; ++k)
            seen = context->layers[k].instance == instance && context->layers[k].primitive == primitive;
        if (seen) continue;
        if (context->layer_count < kMaxRayLayers) {
            context->layers[context->layer_count++] = layer;
            continue;
        }
        int farthest = 0;  // full: the nearest kMaxRayLayers are kept
        for (int k = 1; k < kMaxRayLayers; ++k)
            if (context->layers[k].t > context->layers[farthest].t) farthest = k;
        if (layer.t < context->layers[farthest].t) context->layers[farthest] = layer;
    }
}

bool cutsOut(const Scene& scene, const Object& object) {
    const Material& m = scene.materials[std::size_t(object.material)];
    const MeshData& mesh = scene.meshes[std::size_t(object.mesh)];
    return m.alpha_cutoff > 0.0f && m.texture >= 0 && m.texture < int(scene.images.size()) &&
           !scene.images[std::size_t(m.texture)].rgba.empty() && mesh.uvs.size() == mesh.positions.size();
}

InstanceSurface surfaceOf(const Scene& scene, const Object& object) {
    const Material& m = scene.materials[std::size_t(object.material)];
    InstanceSurface s;
    s.alpha = m.alpha;
    s.cutoff = m.alpha_cutoff;
    s.translucent = m.alpha < 1.0f;
    if (cutsOut(scene, object)) s.cut_out = &scene.images[std::size_t(m.texture)];
    return s;
}

}  // namespace

struct RaycastDevice::Rays::Pool {
    std::vector<std::thread> workers;
    std::mutex mutex;
    std::condition_variable wake, done;
    const std::function<void(int, int)>* job = nullptr;
    int count = 0, chunk = 1;
    std::atomic<int> next{0};
    int busy = 0;
    long generation = 0;
    bool stop = false;

    void runChunks() {
        for (;;) {
            const int first = next.fetch_add(chunk);
            if (first >= count) return;
            (*job)(first, std::min(count, first + chunk));
        }
    }

    void work() {
        long seen = 0;
        for (;;) {
            {
                std::unique_lock<std::mutex> lock(mutex);
                wake.wait(lock, [&] { return stop || generation != seen; });
                if (stop) return;
                seen = generation;
            }
            runChunks();
            std::lock_guard<std::mutex> lock(mutex);
            if (--busy == 0) done.notify_all();
        }
    }

    ~Pool() {
        {
            std::lock_guard<std::mutex> lock(mutex);
            stop = true;
        }
        wake.notify_all();
        for (std::thread& t : workers) t.join();
    }
};

RaycastDevice::Rays::Rays() = default;

RaycastDevice::Rays::~Rays() {
    pool_.reset();
    for (ShadowSlot& slot : shadow_slots) slot.casters.reset();
    clearMeshes();
    if (device) rtcReleaseDevice(device);
}

void RaycastDevice::Rays::clearMeshes() {
    for (auto& levels : meshes)
        for (auto& m : levels)
            if (m && m->scene) rtcReleaseScene(m->scene);
    meshes.clear();
}

void RaycastDevice::Rays::parallelRows(int count, const std::function<void(int, int)>& rows) {
    if (count <= 0) return;
    if (threads <= 1 || count < 4) {
        rows(0, count);
        return;
    }
    if (!pool_) {
        pool_ = std::make_unique<Pool>();
        for (int i = 1; i < threads; ++i) pool_->workers.emplace_back([p = pool_.get()] { p->work(); });
    }
    Pool& p = *pool_;
    {
        std::lock_guard<std::mutex> lock(p.mutex);
        p.job = &rows;
        p.count = count;
        p.chunk = std::max(1, count / (threads * 8));
        p.next = 0;
        p.busy = int(p.workers.size());
        ++p.generation;
    }
    p.wake.notify_all();
    p.runChunks();
    std::unique_lock<std::mutex> lock(p.mutex);
    p.done.wait(lock, [&] { return p.busy == 0; });
    p.job = nullptr;
}

Result<const MeshScene*> RaycastDevice::Rays::meshScene(const Scene& scene, const std::vector<MeshLevels>& levels,
                                                        int object_index, int level) {
    const Object& object = scene.objects[std::size_t(object_index)];
    const int mesh_index = object.mesh;
    const MeshData& mesh = scene.meshes[std::size_t(mesh_index)];
    if (meshes.size() < scene.meshes.size()) meshes.resize(scene.meshes.size());
    const int level_count = levels.empty() ? 1 : levels[std::size_t(mesh_index)].count();
    level = std::clamp(level, 0, level_count - 1);
    auto& slots = meshes[std::size_t(mesh_index)];
    if (slots.size() < std::size_t(level_count)) slots.resize(std::size_t(level_count));
    std::unique_ptr<MeshScene>& slot = slots[std::size_t(level)];
    const InstanceSurface wanted = surfaceOf(scene, object);
    const bool needs_filter = wanted.cut_out || wanted.translucent;
    if (slot && (slot->filtered || !needs_filter)) return slot.get();

    const auto started = std::chrono::steady_clock::now();
    // Every object drawing this mesh now decides whether it needs the filter: one built without it
    // is rebuilt (once) when a draw turns out to need it (a World edit that changes a material).
    bool filtered = needs_filter;
    for (const Object& o : scene.objects)
        if (o.mesh == mesh_index) {
            const InstanceSurface s = surfaceOf(scene, o);
            filtered = filtered || s.cut_out || s.translucent;
        }
    if (slot && slot->scene) rtcReleaseScene(slot->scene);
    slot = std::make_unique<MeshScene>();
    const std::vector<std::uint32_t>& indices =
        levels.empty() ? mesh.indices : levelIndices(mesh, levels[std::size_t(mesh_index)], level);
    slot->surface.mesh = &mesh;
    slot->surface.indices = indices.data();
    slot->filtered = filtered;
    slot->scene = raycast::newEmbreeScene(device);
    RTCGeometry geometry = raycast::newTriangleGeometry(device, mesh, indices.data(), indices.size() / 3,
                                                        glm::dmat4(1.0), glm::dvec3(0.0), nullptr);
    if (!geometry) return internalError("raycast: allocating the Embree buffers of a mesh failed: " + last_error);
    if (filtered) {
        rtcSetGeometryUserData(geometry, slot.get());
        rtcSetGeometryIntersectFilterFunction(geometry, surfaceFilter);
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometryByID(slot->scene, geometry, 0);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(slot->scene);
    if (rtcGetDeviceError(device) != RTC_ERROR_NONE)
        return internalError("raycast: building the Embree scene of a mesh failed: " + last_error);
    mesh_build_ms += msSince(started);
    return slot.get();
}

Result<std::unique_ptr<InstanceScene>> RaycastDevice::Rays::instances(const Scene& scene,
                                                                       const std::vector<MeshLevels>& levels,
                                                                       const std::vector<rhi::ObjectDraw>& draws,
                                                                       const std::vector<glm::mat4>& transforms) {
    std::vector<const MeshScene*> parts;
    parts.reserve(draws.size());
    for (const rhi::ObjectDraw& draw : draws) {
        auto part = meshScene(scene, levels, draw.object, draw.level);
        if (!part) return part.error();
        parts.push_back(*part);
    }
    const auto started = std::chrono::steady_clock::now();
    auto top = std::make_unique<InstanceScene>();
    top->scene = rtcNewScene(device);
    rtcSetSceneFlags(top->scene, RTC_SCENE_FLAG_ROBUST);
    top->surfaces.reserve(draws.size());
    for (std::size_t i = 0; i < draws.size(); ++i) {
        top->surfaces.push_back(surfaceOf(scene, scene.objects[std::size_t(draws[i].object)]));
        RTCGeometry instance = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
        rtcSetGeometryInstancedScene(instance, parts[i]->scene);
        rtcSetGeometryTransform(instance, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, &transforms[i][0][0]);
        rtcCommitGeometry(instance);
        rtcAttachGeometryByID(top->scene, instance, unsigned(i));
        rtcReleaseGeometry(instance);
    }
    rtcCommitScene(top->scene);
    if (rtcGetDeviceError(device) != RTC_ERROR_NONE)
        return internalError("raycast: building the instances of a pass failed: " + last_error);
    instance_build_ms += msSince(started);
    return top;
}

void RaycastDevice::Rays::cast(const InstanceScene& scene, const glm::dvec3& origin, const glm::dvec3& direction,
                               float t_near, float t_far, RayContext& context, RayResult& hit) {
    rtcInitIntersectContext(&context.base);
    context.instances = scene.surfaces.data();
    context.layer_count = 0;
    RTCRayHit query{};
    query.ray.org_x = float(origin.x);
    query.ray.org_y = float(origin.y);
    query.ray.org_z = float(origin.z);
    query.ray.dir_x = float(direction.x);
    query.ray.dir_y = float(direction.y);
    query.ray.dir_z = float(direction.z);
    query.ray.tnear = t_near;
    query.ray.tfar = t_far;
    query.ray.mask = 0xFFFFFFFFu;
    query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene.scene, &context.base, &query);
    hit = RayResult{};
    if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID) return;
    hit.instance = query.hit.instID[0];
    hit.primitive = query.hit.primID;
    hit.u = query.hit.u;
    hit.v = query.hit.v;
    hit.t = query.ray.tfar;
}

}  // namespace synvis
