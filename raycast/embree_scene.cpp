#include "raycast/embree_scene.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace synvis::raycast {

namespace {

// What the intersection filter needs to know about one object's surface.
struct SurfaceData {
    const MeshData* mesh = nullptr;
    const Image* image = nullptr;  // the cut-out texture
    float alpha = 1.0f;            // material alpha, multiplied with the texel's
    float cutoff = 0.0f;
    bool cut_out = false;
    bool translucent = false;
};

// The context every query passes: Embree's own first (the filter receives a pointer to it), then the
// nearest translucent surface passed by each ray of the packet, indexed by the ray's id (its lane).
struct PeerContext {
    RTCIntersectContext base;
    float translucent_t[16];
};

// GL_LINEAR sampling of level 0 with GL_REPEAT, texel centres at (i + 0.5) / size; rows are uploaded
// bottom-up (Image::bottomUpRows), so v = 0 is the image's bottom row.
float texelAlpha(const Image& image, int column, int row) {
    const int w = image.width, h = image.height;
    column = ((column % w) + w) % w;
    row = ((row % h) + h) % h;
    const std::size_t top_down_row = std::size_t(h - 1 - row);
    return float(image.rgba[(top_down_row * std::size_t(w) + std::size_t(column)) * 4 + 3]) / 255.0f;
}

float filteredAlpha(const Image& image, float u, float v) {
    const float x = u * float(image.width) - 0.5f, y = v * float(image.height) - 0.5f;
    const float x0 = std::floor(x), y0 = std::floor(y);
    const float fx = x - x0, fy = y - y0;
    const int i = int(x0), j = int(y0);
    return (1 - fx) * (1 - fy) * texelAlpha(image, i, j) + fx * (1 - fy) * texelAlpha(image, i + 1, j) +
           (1 - fx) * fy * texelAlpha(image, i, j + 1) + fx * fy * texelAlpha(image, i + 1, j + 1);
}

bool cutAway(const SurfaceData& surface, unsigned primitive, float u, float v) {
    const MeshData& mesh = *surface.mesh;
    const std::uint32_t* corner = &mesh.indices[3 * std::size_t(primitive)];
    // Embree's barycentrics: p = (1 - u - v) p0 + u p1 + v p2, the same weights GL interpolates with.
    const glm::vec2 uv = (1.0f - u - v) * mesh.uvs[corner[0]] + u * mesh.uvs[corner[1]] + v * mesh.uvs[corner[2]];
    return surface.alpha * filteredAlpha(*surface.image, uv.x, uv.y) < surface.cutoff;
}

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

void recordError(void* user, RTCError code, const char* message) {
    auto* last = static_cast<std::string*>(user);
    *last = "error " + std::to_string(int(code)) + (message ? std::string(": ") + message : std::string());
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
    const std::string config = "threads=" + std::to_string(std::max(1, options.build_threads));
    impl.device = rtcNewDevice(config.c_str());
    if (!impl.device)
        return unavailable("embree: rtcNewDevice(\"" + config + "\") failed: error " +
                           std::to_string(int(rtcGetDeviceError(nullptr))));
    rtcSetDeviceErrorFunction(impl.device, recordError, &impl.last_error);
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

    const auto newScene = [&] {
        RTCScene s = rtcNewScene(impl.device);
        // Robust: watertight along shared edges, as GL's rasterisation rules are.
        rtcSetSceneFlags(s, RTC_SCENE_FLAG_ROBUST);
        rtcSetSceneBuildQuality(s, RTC_BUILD_QUALITY_HIGH);
        return s;
    };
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

        RTCGeometry geometry = rtcNewGeometry(impl.device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
            geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.positions.size()));
        auto* indices = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(
            geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(std::uint32_t), mesh.triangleCount()));
        if (!vertices || !indices) {
            rtcReleaseGeometry(geometry);
            return internalError("embree: allocating the buffers of " + object.name + " failed: " + impl.lastError());
        }
        // World space, transformed in double, taken relative to the origin in double, and only then
        // stored in float, as GL receives its eye-relative matrices.
        const glm::dmat4 model(object.model);
        Bounds& box = self->bounds_[std::size_t(i)];
        for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
            const glm::dvec4 world = model * glm::dvec4(glm::dvec3(mesh.positions[v]), 1.0);
            const glm::dvec3 p = glm::dvec3(world) / world.w;
            const glm::dvec3 stored = p - self->origin_;
            vertices[3 * v + 0] = float(stored.x);
            vertices[3 * v + 1] = float(stored.y);
            vertices[3 * v + 2] = float(stored.z);
            box.low = box.empty ? p : glm::min(box.low, p);
            box.high = box.empty ? p : glm::max(box.high, p);
            box.empty = false;
        }
        std::copy(mesh.indices.begin(), mesh.indices.begin() + std::ptrdiff_t(3 * mesh.triangleCount()), indices);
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
