#include "backends/raycast/raycast_device.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <thread>

#include <synvis/scene.hpp>

#include "backends/raycast/raycast_rays.hpp"

namespace synvis {
namespace {

constexpr int kMaxTargetSide = 16384;  // a target's attachments are this many texels across at most

// No shaders and no GL: every pass is cast on the CPU, into memory, and compared and counted there.
rhi::DeviceDeclaration raycastDeclaration() {
    rhi::DeviceDeclaration d;
    d.targets = rhi::TargetStorage::CpuMemory;
    d.compares_on_cpu = true;
    d.reductions = {Reduction::Kind::Cpu};
    d.needs_drawable = false;
    d.mrt = rhi::MrtSupport::Native;  // one ray per pixel writes every attachment
    d.max_target_width = d.max_target_height = kMaxTargetSide;
    d.scene_depth = DepthFormat::Fixed24;
    return d;
}

struct EmbreeProbe {
    std::string isa = "unknown instruction set";
    bool ok = false;
};

EmbreeProbe probeEmbree() {
    std::string last, failure;
    RTCDevice device = raycast::newEmbreeDevice(1, &last, &failure);
    EmbreeProbe probe;
    if (!device) return probe;
    probe.isa = raycast::embreeIsa(device);
    probe.ok = true;
    rtcReleaseDevice(device);
    return probe;
}

}  // namespace

int raycastThreads() {
    if (const char* text = std::getenv("SYNVIS_RAYCAST_THREADS")) {
        char* end = nullptr;
        const long n = std::strtol(text, &end, 10);
        if (end != text && *end == '\0' && n >= 1 && n <= 256) return int(n);
    }
    return std::max(1u, std::thread::hardware_concurrency());
}

std::string raycastDescription() {
    static const EmbreeProbe probe = probeEmbree();
    const int threads = raycastThreads();
    return "Embree " + raycast::embreeVersion() + ", " + probe.isa + ", " + std::to_string(threads) +
           (threads == 1 ? " thread" : " threads");
}

Caps raycastCaps() {
    Caps c;
    c.vendor = "Embree";
    c.renderer = raycastDescription();
    c.version = "none (no GL context)";
    c.depth_texture = true;  // its depth attachments read back, and shadows are cast
    c.max_texture_size = c.max_renderbuffer_size = kMaxTargetSide;
    c.max_viewport_width = c.max_viewport_height = kMaxTargetSide;
    return c;
}

std::string RaycastDevice::missing(const Caps&) { return {}; }

RaycastDevice::RaycastDevice(const Caps& caps, int threads)
    : caps_(caps), declaration_(raycastDeclaration()), rays_(std::make_unique<Rays>()) {
    rays_->threads = threads;
}

RaycastDevice::~RaycastDevice() = default;

Result<std::unique_ptr<rhi::Device>> RaycastDevice::create(Context&, const Caps& caps) {
    const int threads = raycastThreads();
    std::unique_ptr<RaycastDevice> device(new RaycastDevice(caps, threads));
    std::string failure;
    device->rays_->device = raycast::newEmbreeDevice(threads, &device->rays_->last_error, &failure);
    if (!device->rays_->device) return unavailable("raycast: " + failure);
    device->choices_ = "rays: Embree " + raycast::embreeVersion() + " " + raycast::embreeIsa(device->rays_->device) +
                       ", one ray per pixel centre (per sample of the regular grid), " + std::to_string(threads) +
                       (threads == 1 ? " thread" : " threads") +
                       " (SYNVIS_RAYCAST_THREADS); meshes: one object-space BVH per mesh and level, each draw an "
                       "instance; shadows: shadow rays; compare and count: on the CPU";
    return std::unique_ptr<rhi::Device>(std::move(device));
}

Status RaycastDevice::uploadScene(const Scene& scene, const std::vector<MeshLevels>& levels) {
    if (!levels.empty() && levels.size() != scene.meshes.size())
        return internalError("raycast: uploading the scene: levels of detail for " + std::to_string(levels.size()) +
                             " meshes, the scene has " + std::to_string(scene.meshes.size()));
    for (const Object& o : scene.objects)
        if (o.mesh < 0 || o.mesh >= int(scene.meshes.size()) || o.material < 0 ||
            o.material >= int(scene.materials.size()))
            return badInput("raycast: object '" + o.name + "' names a mesh or material that does not exist");
    for (Rays::ShadowSlot& slot : rays_->shadow_slots) slot.casters.reset();
    rays_->clearMeshes();
    scene_ = &scene;
    levels_ = levels;
    lighting_ = lightingOf(scene);
    return {};
}

rhi::TextureId RaycastDevice::keepTexture(Texture texture) {
    texture.live = true;
    textures_.push_back(std::move(texture));
    return rhi::TextureId(textures_.size() - 1);
}

Result<rhi::RenderTargetId> RaycastDevice::createRenderTarget(const rhi::RenderTargetDesc& desc) {
    SYNVIS_TRY(rhi::checkRenderTargetSize("raycast", desc, declaration_));
    if (desc.multisample.samples() != 1)
        return unavailable("raycast: multisampled render targets are not made here; the regular sample grid "
                           "casts a ray per sample instead");
    for (const rhi::AttachmentDesc& a : desc.colors)
        if (a.format != rhi::TextureFormat::RGBA8)
            return unavailable("raycast: only RGBA8 attachments exist here (it compares and counts on the CPU)");
    Target t;
    t.width = desc.width;
    t.height = desc.height;
    t.colors = desc.colors;
    t.has_depth = desc.depth || desc.depth_texture;
    const std::size_t pixels = std::size_t(desc.width) * std::size_t(desc.height);
    for (const rhi::AttachmentDesc& a : desc.colors) {
        Texture texture;
        texture.format = a.format;
        texture.width = desc.width;
        texture.height = desc.height;
        texture.bytes.assign(pixels * 4, 0);
        t.textures.push_back(keepTexture(std::move(texture)));
    }
    if (desc.depth_texture) {
        Texture texture;
        texture.format = rhi::TextureFormat::Depth24;
        texture.width = desc.width;
        texture.height = desc.height;
        texture.bytes.assign(pixels * 4, 0xFF);
        t.depth_texture = keepTexture(std::move(texture));
    } else if (t.has_depth) {
        t.depth.assign(pixels, 0xFFFFFFFFu);
    }
    t.live = true;
    targets_.push_back(std::move(t));
    return rhi::RenderTargetId(targets_.size() - 1);
}

void RaycastDevice::destroyRenderTarget(rhi::RenderTargetId id) {
    if (id == 0 || id >= targets_.size() || !targets_[id].live) return;
    Target& t = targets_[id];
    for (rhi::TextureId texture : t.textures) textures_[texture] = {};
    if (t.depth_texture) textures_[t.depth_texture] = {};
    t = {};
}

rhi::TextureId RaycastDevice::attachment(rhi::RenderTargetId id, int index) const {
    if (id == 0 || id >= targets_.size() || !targets_[id].live) return 0;
    const Target& t = targets_[id];
    return index >= 0 && index < int(t.textures.size()) ? t.textures[std::size_t(index)] : 0;
}

rhi::TextureId RaycastDevice::depthAttachment(rhi::RenderTargetId id) const {
    if (id == 0 || id >= targets_.size() || !targets_[id].live) return 0;
    return targets_[id].depth_texture;
}

std::uint32_t* RaycastDevice::depthOf(Target& target) {
    if (target.depth_texture) return reinterpret_cast<std::uint32_t*>(textures_[target.depth_texture].bytes.data());
    return target.depth.empty() ? nullptr : target.depth.data();
}

Result<rhi::ProgramId> RaycastDevice::createProgram(const rhi::ProgramDesc& desc) {
    return unavailable("raycast runs no shaders (program '" + desc.name + "'): it compares and counts on the CPU");
}

Status RaycastDevice::drawFullscreen(rhi::RenderTargetId, const rhi::FullscreenPassDesc& pass) {
    return unavailable("raycast runs no shaders (pass '" + pass.label + "'): it compares and counts on the CPU");
}

Status RaycastDevice::readTexture(rhi::TextureId id, rhi::Rect rect, void* dst, std::size_t dst_bytes) {
    if (id == 0 || id >= textures_.size() || !textures_[id].live)
        return internalError("raycast: read-back of a texture that does not exist");
    const Texture& t = textures_[id];
    if (t.shadow_slot >= 0)
        return internalError("raycast: read-back of a shadow slot, which holds casters, not texels");
    SYNVIS_TRY(rhi::checkReadBack("raycast", rect, t.width, t.height, 4, dst_bytes));
    auto* out = static_cast<std::uint8_t*>(dst);
    const std::size_t row_bytes = std::size_t(rect.width) * 4;
    for (int row = 0; row < rect.height; ++row)
        std::memcpy(out + std::size_t(row) * row_bytes,
                    &t.bytes[(std::size_t(rect.y + row) * std::size_t(t.width) + std::size_t(rect.x)) * 4], row_bytes);
    return {};
}

Status RaycastDevice::checkErrors(const char* where) {
    if (rays_->device && rtcGetDeviceError(rays_->device) != RTC_ERROR_NONE)
        return internalError(std::string("raycast: ") + where + ": Embree " + rays_->last_error);
    return {};
}

}  // namespace synvis
