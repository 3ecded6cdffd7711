#include "raycast/embree_scene.hpp"

#include <embree3/rtcore.h>

#include "raycast/embree_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace synvis::raycast {

namespace {

// The context every query passes: Embree's own first (the filter receives a pointer to it), then the
// nearest translucent surface passed by each ray of the packet, indexed by the ray's id (its lane).
struct PeerContext {
    RTCIntersectContext base;
    float translucent_t[16];
};

// Cut-away texels are not there; translucent surfaces are remembered and passed through.
void surfaceFilter(const RTCFilterFunctionNArguments* args) {
    const auto* surface = static_cast<const SurfaceData*>(args->geometryUserPtr);
    auto* context = reinterpret_cast<PeerContext*>(args->context);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        if (surface->cut_out &&
            cutAway(*surface, RTCHitN_primID(args->hit, args->N, i), RTCHitN_u(args->hit, args->N, i),
                    RTCHitN_v(args->hit, args->N, i))) {
            args->valid[i] = 0;
            continue;
        }
        if (surface->translucent) {
            // During the filter the ray's tfar holds the candidate hit's distance.
            const float t = RTCRayN_tfar(args->ray, args->N, i);
            float& nearest = context->translucent_t[RTCRayN_id(args->ray, args->N, i) & 15u];
            nearest = std::min(nearest, t);
            args->valid[i] = 0;
        }
    }
}

bool usableObject(const Scene& scene, const Object& object) {
    return object.mesh >= 0 && object.mesh < int(scene.meshes.size()) && scene.meshes[object.mesh].triangleCount() > 0;
}

void initContext(PeerContext& context, bool coherent) {
    rtcInitIntersectContext(&context.base);
    context.base.flags = coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    std::fill(std::begin(context.translucent_t), std::end(context.translucent_t),
              std::numeric_limits<float>::infinity());
}

RayHit hitFrom(unsigned geometry, float t, float translucent_t) {
    RayHit hit;
    if (geometry != RTC_INVALID_GEOMETRY_ID) {
        hit.object = int(geometry);
        hit.t = t;
    }
    hit.through_translucent = translucent_t < (hit.object >= 0 ? t : std::numeric_limits<float>::infinity());
    return hit;
}

void castOne(RTCScene scene, const RaySpec& spec, RayHit& out) {
    PeerContext context;
    initContext(context, false);
    RTCRayHit query{};
    query.ray.org_x = spec.origin.x;
    query.ray.org_y = spec.origin.y;
    query.ray.org_z = spec.origin.z;
    query.ray.dir_x = spec.direction.x;
    query.ray.dir_y = spec.direction.y;
    query.ray.dir_z = spec.direction.z;
    query.ray.tnear = spec.t_near;
    query.ray.tfar = spec.t_far;
    query.ray.mask = 0xFFFFFFFFu;
    query.ray.id = 0;
    query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene, &context.base, &query);
    out = hitFrom(query.hit.geomID, query.ray.tfar, context.translucent_t[0]);
}

void intersectPacket(const int* valid, RTCScene scene, RTCIntersectContext* context, RTCRayHit4* packet) {
    rtcIntersect4(valid, scene, context, packet);
}
void intersectPacket(const int* valid, RTCScene scene, RTCIntersectContext* context, RTCRayHit8* packet) {
    rtcIntersect8(valid, scene, context, packet);
}
void intersectPacket(const int* valid, RTCScene scene, RTCIntersectContext* context, RTCRayHit16* packet) {
    rtcIntersect16(valid, scene, context, packet);
}

// One packet of W lanes (W-aligned, as Embree requires), `count` of them in use.
template <int W, class Packet>
void castPacket(RTCScene scene, const RaySpec* rays, RayHit* hits, int count) {
    alignas(64) Packet packet;
    alignas(64) int valid[W];
    for (int i = 0; i < W; ++i) {
        const bool used = i < count;
        valid[i] = used ? -1 : 0;
        const RaySpec& spec = rays[used ? i : 0];
        packet.ray.org_x[i] = spec.origin.x;
        packet.ray.org_y[i] = spec.origin.y;
        packet.ray.org_z[i] = spec.origin.z;
        packet.ray.dir_x[i] = spec.direction.x;
        packet.ray.dir_y[i] = spec.direction.y;
        packet.ray.dir_z[i] = spec.direction.z;
        packet.ray.tnear[i] = spec.t_near;
        packet.ray.tfar[i] = spec.t_far;
        packet.ray.mask[i] = 0xFFFFFFFFu;
        packet.ray.id[i] = unsigned(i);
        packet.ray.time[i] = 0.0f;
        packet.ray.flags[i] = 0;
        packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
        packet.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    PeerContext context;
    initContext(context, true);
    intersectPacket(valid, scene, &context.base, &packet);
    for (int i = 0; i < count; ++i) hits[i] = hitFrom(packet.hit.geomID[i], packet.ray.tfar[i], context.translucent_t[i]);
}

void cast(RTCScene scene, const RaySpec* rays, RayHit* hits, int count, int width) {
    switch (width) {
        case 4: for (int i = 0; i < count; i += 4) castPacket<4, RTCRayHit4>(scene, rays + i, hits + i, std::min(4, count - i)); return;
        case 8: for (int i = 0; i < count; i += 8) castPacket<8, RTCRayHit8>(scene, rays + i, hits + i, std::min(8, count - i)); return;
        case 16: for (int i = 0; i < count; i += 16) castPacket<16, RTCRayHit16>(scene, rays + i, hits + i, std::min(16, count - i)); return;
        default: for (int i = 0; i < count; ++i) castOne(scene, rays[i], hits[i]); return;
    }
}

}  // namespace

struct EmbreeScene::Impl {
    RTCDevice device = nullptr;
    RTCScene whole = nullptr;
    std::vector<RTCScene> alone;  // per target slot: that target only
    std::vector<SurfaceData> surfaces;  // per object; stable (sized once) as Embree keeps pointers
    std::string last_error;
    bool packets[17] = {};

    ~Impl() {
        for (RTCScene s : alone) rtcReleaseScene(s);
        if (whole) rtcReleaseScene(whole);
        if (device) rtcReleaseDevice(device);
    }

    std::string lastError() const { return last_error.empty() ? std::string("no message") : last_error; }
};

EmbreeScene::EmbreeScene(const Scene& scene) : scene_(scene), impl_(std::make_unique<Impl>()) {}
EmbreeScene::~EmbreeScene() = default;

int EmbreeScene::targetSlot(int object_index) const {
    if (object_index < 0 || object_index >= int(target_slot_of_object_.size())) return -1;
    return target_slot_of_object_[std::size_t(object_index)];
}

bool EmbreeScene::packetsSupported(int width) const {
    return width == 1 || ((width == 4 || width == 8 || width == 16) && impl_->packets[width]);
}

Result<std::unique_ptr<EmbreeScene>> EmbreeScene::build(const Scene& scene, const EmbreeSceneOptions& options) {
    std::unique_ptr<EmbreeScene> self(new EmbreeScene(scene));
    Impl& impl = *self->impl_;
    std::string failure;
    impl.device = newEmbreeDevice(std::max(1, options.build_threads), &impl.last_error, &failure);
    if (!impl.device) return unavailable(failure);
    impl.packets[4] = rtcGetDeviceProperty(impl.device, RTC_DEVICE_PROPERTY_NATIVE_RAY4_SUPPORTED) != 0;
    impl.packets[8] = rtcGetDeviceProperty(impl.device, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED) != 0;
    impl.packets[16] = rtcGetDeviceProperty(impl.device, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED) != 0;
    const bool filters = rtcGetDeviceProperty(impl.device, RTC_DEVICE_PROPERTY_FILTER_FUNCTION_SUPPORTED) != 0;

    self->targets_ = scene.targetIndices();
    self->target_slot_of_object_.assign(scene.objects.size(), -1);
    for (std::size_t k = 0; k < self->targets_.size(); ++k)
        self->target_slot_of_object_[std::size_t(self->targets_[k])] = int(k);
    self->bounds_.assign(scene.objects.size(), Bounds{});
    self->origin_ = options.origin.value_or(scene.observers.empty() ? glm::dvec3(0.0) : scene.observers.front().eye);
    impl.surfaces.assign(scene.objects.size(), SurfaceData{});

    const auto newScene = [&] { return newEmbreeScene(impl.device); };
    impl.whole = newScene();
    for (std::size_t k = 0; k < self->targets_.size(); ++k) impl.alone.push_back(newScene());

    std::size_t triangles = 0;
    for (int i = 0; i < int(scene.objects.size()); ++i) {
        const Object& object = scene.objects[std::size_t(i)];
        if (!usableObject(scene, object)) continue;
        const MeshData& mesh = scene.meshes[std::size_t(object.mesh)];
        const Material* material =
            object.material >= 0 && object.material < int(scene.materials.size()) ? &scene.materials[object.material] : nullptr;
        SurfaceData& surface = impl.surfaces[std::size_t(i)];
        surface.mesh = &mesh;
        surface.indices = mesh.indices.data();
        if (material && options.honour_materials) {
            surface.alpha = material->alpha;
            surface.cutoff = material->alpha_cutoff;
            if (material->alpha_cutoff > 0.0f && material->texture >= 0 && mesh.uvs.size() == mesh.positions.size()) {
                if (material->texture >= int(scene.images.size()) || scene.images[material->texture].rgba.empty())
                    return badInput("raycast: object " + object.name + ": material " + material->name +
                                    " names texture " + std::to_string(material->texture) + ", which the scene lacks");
                surface.cut_out = true;
                surface.image = &scene.images[std::size_t(material->texture)];
            }
            surface.translucent = material->alpha < 1.0f && !object.target;
            if (surface.translucent) self->has_translucency_ = true;
        }
        if ((surface.cut_out || surface.translucent) && !filters)
            return unavailable("raycast: object " + object.name +
                               " is cut out or translucent, and this Embree was built without filter functions");

        // World space, transformed in double, taken relative to the origin in double, and only then
        // stored in float, as GL receives its eye-relative matrices.
        RTCGeometry geometry = newTriangleGeometry(impl.device, mesh, mesh.indices.data(), mesh.triangleCount(),
                                                   glm::dmat4(object.model), self->origin_,
                                                   &self->bounds_[std::size_t(i)]);
        if (!geometry)
            return internalError("embree: allocating the buffers of " + object.name + " failed: " + impl.lastError());
        if (surface.cut_out || surface.translucent) {
            rtcSetGeometryUserData(geometry, &surface);
            rtcSetGeometryIntersectFilterFunction(geometry, surfaceFilter);
        }
        rtcCommitGeometry(geometry);
        rtcAttachGeometryByID(impl.whole, geometry, unsigned(i));
        if (const int slot = self->targetSlot(i); slot >= 0) rtcAttachGeometryByID(impl.alone[std::size_t(slot)], geometry, unsigned(i));
        rtcReleaseGeometry(geometry);
        triangles += mesh.triangleCount();
    }
    if (triangles == 0) return badInput("raycast: " + scene.source + ": the scene has no triangle to cast rays at");

    rtcCommitScene(impl.whole);
    for (RTCScene s : impl.alone) rtcCommitScene(s);
    if (rtcGetDeviceError(impl.device) != RTC_ERROR_NONE)
        return internalError("embree: building the scene of " + scene.source + " failed: " + impl.lastError());
    return self;
}

RayHit EmbreeScene::intersect(const RaySpec& ray) const {
    RayHit hit;
    castOne(impl_->whole, ray, hit);
    return hit;
}

void EmbreeScene::intersect(const RaySpec* rays, RayHit* hits, int count, int width) const {
    cast(impl_->whole, rays, hits, count, packetsSupported(width) ? width : 1);
}

void EmbreeScene::intersectTargetAlone(int target_slot, const RaySpec* rays, RayHit* hits, int count, int width) const {
    cast(impl_->alone[std::size_t(target_slot)], rays, hits, count, packetsSupported(width) ? width : 1);
}

}  // namespace synvis::raycast
