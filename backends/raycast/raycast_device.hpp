// raycast: the pipeline's passes by Embree rays instead of rasterisation, with no GL context at all.
// A scene pass casts one ray through each pixel centre (each sample of the regular sample grid) of
// its scissor and writes what the shaders would have written there: the object's ID, its lit,
// fogged, textured colour with translucent surfaces blended over it far to near, and its window
// depth. Its render targets live in CPU memory and it compares on the CPU, like cpu-readback: the
// core counts them unchanged. Shadows are shadow rays toward the light, exact where a shadow map is
// not (see drawShadowMap). Embree is the only dependency; the meshes are Embree scenes in object
// space, one per mesh and level of detail, each draw an instance of one (its eye-relative model),
// so World edits move instances and rebuild nothing.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/query/lighting.hpp"
#include "core/rhi/context.hpp"
#include "core/rhi/device_declaration.hpp"
#include "core/rhi/rhi.hpp"

namespace synvis {

// What a session without a GL context reports as its capabilities for raycast: no GL at all
// (gl_major 0, no shaders), depth read-backs (depth_texture), and the target size it makes.
Caps raycastCaps();
// "Embree 3.13.5, AVX/AVX2 (8-wide packets), 2 threads": what `synvis info` and the caps' renderer say.
std::string raycastDescription();
// Threads that cast rays: SYNVIS_RAYCAST_THREADS where set (1..256), else every core.
int raycastThreads();

class RaycastDevice final : public rhi::Device {
public:
    // For the creator table: raycast needs no context, so nothing is ever missing.
    static std::string missing(const Caps& caps);
    static Result<std::unique_ptr<rhi::Device>> create(Context& context, const Caps& caps);
    ~RaycastDevice() override;

    const char* name() const override { return "raycast"; }
    const Caps& caps() const override { return caps_; }
    const rhi::DeviceDeclaration& declaration() const override { return declaration_; }
    std::string choices() const override { return choices_; }

    // Keeps the scene and its levels; the Embree scenes of meshes are built when first drawn.
    Status uploadScene(const Scene& scene, const std::vector<MeshLevels>& levels = {}) override;
    const std::vector<MeshLevels>& meshLevels() const override { return levels_; }

    Result<rhi::RenderTargetId> createRenderTarget(const rhi::RenderTargetDesc& desc) override;
    void destroyRenderTarget(rhi::RenderTargetId target) override;
    rhi::TextureId attachment(rhi::RenderTargetId target, int index) const override;
    rhi::TextureId depthAttachment(rhi::RenderTargetId target) const override;

    // raycast_passes.cpp: rays through the pass's pixels, only inside its scissor (and each draw's).
    Status drawScene(rhi::RenderTargetId target, const rhi::ScenePassDesc& pass) override;
    // No map is drawn: the slot keeps the casters (an Embree scene of them in the light's clip
    // space), and a scene pass that names it casts a shadow ray from each opaque surface point
    // toward the light through that scene. Exact: no texel grid, no polygon offset; only the
    // lookup's depth bias (kShadowDepthBias) is kept, so a lit face does not shadow itself.
    Result<rhi::TextureId> drawShadowMap(const rhi::ShadowMapPassDesc& pass) override;

    Result<rhi::ProgramId> createProgram(const rhi::ProgramDesc& desc) override;
    Status drawFullscreen(rhi::RenderTargetId target, const rhi::FullscreenPassDesc& pass) override;

    Status readTexture(rhi::TextureId texture, rhi::Rect rect, void* dst, std::size_t dst_bytes) override;
    void finish() override {}
    Status checkErrors(const char* where) override;
    const rhi::Counters& counters() const override { return counters_; }
    void resetCounters() override { counters_ = {}; }

    struct Rays;  // raycast_scene.cpp: the Embree device, mesh scenes, instances, the thread pool

private:
    struct Texture {
        rhi::TextureFormat format = rhi::TextureFormat::RGBA8;
        int width = 0, height = 0;
        std::vector<std::uint8_t> bytes;  // bottom-up rows, bytesPerPixel(format) per texel
        int shadow_slot = -1;             // >= 0: a shadow slot's handle, which holds no texels
        bool live = false;
    };
    struct Target {
        int width = 0, height = 0;
        std::vector<rhi::AttachmentDesc> colors;
        std::vector<rhi::TextureId> textures;
        rhi::TextureId depth_texture = 0;  // where depth is a texture
        std::vector<std::uint32_t> depth;  // the depth buffer otherwise (as Depth24 reads back)
        bool has_depth = false;
        bool live = false;
    };

    RaycastDevice(const Caps& caps, int threads);
    rhi::TextureId keepTexture(Texture texture);
    std::uint32_t* depthOf(Target& target);  // null without depth

    Caps caps_;
    rhi::DeviceDeclaration declaration_;
    std::string choices_;
    const Scene* scene_ = nullptr;
    std::vector<MeshLevels> levels_;
    Lighting lighting_;
    std::vector<Texture> textures_{1};
    std::vector<Target> targets_{1};
    rhi::Counters counters_;
    std::unique_ptr<Rays> rays_;
};

}  // namespace synvis
