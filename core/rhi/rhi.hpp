// The thin rendering interface every back end implements and every algorithm is written on.
// Resources are small integer handles owned by the device; 0 is "none".
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <synvis/pixel_rect.hpp>
#include <synvis/status.hpp>

#include "core/lod/mesh_levels.hpp"
#include "core/rhi/caps.hpp"
#include "core/rhi/depth_format.hpp"

namespace synvis {
struct Scene;
}

namespace synvis::rhi {

struct DeviceDeclaration;  // core/rhi/device_declaration.hpp

using TextureId = std::uint32_t;
using RenderTargetId = std::uint32_t;
using ProgramId = std::uint32_t;
using BufferId = std::uint32_t;       // a storage buffer (compute)
using ReadBackId = std::uint32_t;     // a read-back started and not yet taken
using SampleQueryId = std::uint32_t;  // an occlusion query issued and not yet answered

using Rect = synvis::PixelRect;  // window coordinates, y = 0 the bottom row

enum class TextureFormat {
    RGBA8,     // unsigned normalised, 4 bytes per pixel
    RGBA32UI,  // unsigned integer, 16 bytes per pixel: exact counts up to 2^32 - 1
    RGBA32F,   // float, 16 bytes per pixel: integers exact up to 2^24
    Depth24,   // a render target's depth: read back as one uint32 per pixel, the 24-bit value in
               // the high bits (GL_UNSIGNED_INT), sampled as a float in [0, 1]
    DepthFloat32  // a render target's depth as 32-bit float (DepthFormat::ReversedFloat32): read back
                  // as one float per pixel (GL_FLOAT), sampled as that float
};
std::size_t bytesPerPixel(TextureFormat format);
inline bool isDepthFormat(TextureFormat format) {
    return format == TextureFormat::Depth24 || format == TextureFormat::DepthFloat32;
}
// The format of the depth attachments a device's scene passes draw into (and read back).
inline TextureFormat depthTextureFormat(DepthFormat format) {
    return format == DepthFormat::ReversedFloat32 ? TextureFormat::DepthFloat32 : TextureFormat::Depth24;
}

// What a scene draw writes into a colour attachment.
enum class AttachmentRole {
    ShadedColor,  // lit, textured colour; alpha = material alpha
    ObjectId,     // ObjectDraw::id as RGB8 (r = low byte), alpha 1; cleared to 0
    ShaderOutput  // written only by full-screen passes (output location = attachment index)
};

struct AttachmentDesc {
    TextureFormat format = TextureFormat::RGBA8;
    AttachmentRole role = AttachmentRole::ShadedColor;
};

// How a multisampled render target holds its samples: a columns x rows block of texels per pixel.
struct MultisampleGrid {
    int columns = 1, rows = 1;
    int samples() const { return columns * rows; }
    bool operator==(const MultisampleGrid& o) const { return columns == o.columns && rows == o.rows; }
    bool operator!=(const MultisampleGrid& o) const { return !(*this == o); }
};

struct RenderTargetDesc {
    std::string label;
    int width = 0, height = 0;
    std::vector<AttachmentDesc> colors;
    bool depth = false;          // a depth buffer for scene passes (LESS; GREATER with reversed float depth)
    bool depth_texture = false;  // ... that passes can also sample and read back (depthAttachment)
    // More than 1x1 (only at a count the device declares, DeviceDeclaration::multisample): scene
    // passes draw multisampled at ceil(width / columns) x ceil(height / rows) pixels of columns*rows
    // samples, and the attachments hold every sample on its own: texel (x, y) is sample
    // (y % rows) * columns + x % columns of pixel (x / columns, y / rows). So whatever reads the
    // attachments (compares, reductions, read-backs) reads samples as it reads pixels. A scene
    // pass's viewports and scissors must then be whole blocks (multiples of the grid).
    MultisampleGrid multisample;
};

// One object of the uploaded scene, drawn with the given matrix and ID.
struct ObjectDraw {
    int object = -1;          // index into Scene::objects
    std::uint32_t id = 0;     // written to ObjectId attachments (24 bits used)
    glm::mat4 mvp{1.0f};      // see modelViewProjection(): identical for every back end
    // The object's model with its observer's eye at the origin (eyeRelativeModel), rounded once:
    // lighting and fog need only the way to the eye, so no world position is formed in float.
    glm::mat4 eye_model{1.0f};
    // With ScenePassDesc::shadow_map: the map's texture space from the object
    // (ShadowProjection::lookupMatrix), through which each fragment finds its shadow-map texel.
    glm::mat4 shadow_lookup{1.0f};
    // A batched frame draws many targets alone, of many observers, in one pass: each draw then
    // carries its own scissor (inside the pass's, which the pass clears) and its observer's
    // viewport (its eye is in eye_model). A pass gives them to every draw or to none.
    std::optional<Rect> scissor;
    std::optional<Rect> viewport;
    // The object's mesh at this level of detail (Device::meshLevels; 0: the mesh itself).
    int level = 0;
};

struct ScenePassDesc {
    std::string label;
    std::optional<Rect> scissor;  // clear and draw only here
    // Where the observer's whole view lies in the target (default: the whole target). A batched
    // frame puts many views in one target at integer offsets, and a target's rectangle of a view
    // into an atlas; the offset may be negative. With the same size, rasterisation is the view's
    // own shifted by whole pixels (tests/test_batched_frame.cpp holds every back end to that).
    std::optional<Rect> viewport;
    glm::vec4 clear_color{0.0f};  // for ShadedColor attachments (ObjectId clears to 0)
    bool fog = true;              // false for a target alone: fog lies between eye and target
    // Non-zero: the map from drawShadowMap gates the shadowing light's term (Lighting::shadow_light)
    // on opaque surfaces; translucent surfaces receive no shadows.
    TextureId shadow_map = 0;
    std::vector<ObjectDraw> draws;
};

// The casters' depths seen from the light (draws' mvp: ShadowProjection::casterMatrix) into a square
// depth texture that compares on lookup (GL_TEXTURE_COMPARE_MODE, LEQUAL, nearest). Cut-away texels
// cast nothing. Two slots, so the whole scene's map and a target's own map can live side by side.
struct ShadowMapPassDesc {
    std::string label;
    int slot = 0;  // 0 or 1
    int size = 0;
    // Clear and draw only these texels (the rest of the slot keeps what it had): for a map whose
    // lookups all fall inside, such as a target's own.
    std::optional<Rect> scissor;
    std::vector<ObjectDraw> casters;
};

struct Uniform {
    std::string name;
    int components = 1;  // 1..4
    bool integer = false;
    std::array<float, 4> f{};
    std::array<int, 4> i{};

    static Uniform ints(std::string name, int a, int b = 0, int c = 0, int d = 0, int n = 1);
    static Uniform ivec2(std::string name, int a, int b) { return ints(std::move(name), a, b, 0, 0, 2); }
    static Uniform floats(std::string name, float a, float b = 0, float c = 0, float d = 0, int n = 1);
};

struct TextureBinding {
    std::string sampler;  // uniform name in the fragment shader
    TextureId texture = 0;
};

struct ShaderOutput {
    std::string type;  // "vec4", "uvec4"
    std::string name;  // output location = index in ProgramDesc::outputs = attachment index
};

struct ProgramDesc {
    std::string name;             // "compare_color", for messages
    std::string fragment_source;  // from shaders/, without #version: the device adds its dialect
    std::vector<ShaderOutput> outputs;
};

// Draws a full-screen triangle into `viewport` of the target; fragment outputs go to the
// target's attachments in order.
struct FullscreenPassDesc {
    std::string label;
    ProgramId program = 0;
    Rect viewport;
    std::vector<TextureBinding> textures;
    std::vector<Uniform> uniforms;
};

// A compute program: shaders/ sources without #version (the device adds its compute dialect);
// the source declares its own local size.
struct ComputeProgramDesc {
    std::string name;  // for messages
    std::string source;
};

struct StorageBinding {
    int binding = 0;  // layout(std430, binding = N)
    BufferId buffer = 0;
};

// One dispatch of groups_x x groups_y work groups; textures are sampled (texelFetch) as in a
// full-screen pass.
struct ComputePassDesc {
    std::string label;
    ProgramId program = 0;
    int groups_x = 1, groups_y = 1;
    std::vector<TextureBinding> textures;
    std::vector<Uniform> uniforms;
    std::vector<StorageBinding> buffers;
    long long pixels = 0;  // for Counters::pixels_touched
};

// What the device did since the last reset: lets tests assert what was left out.
struct Counters {
    long long passes = 0;
    long long draw_calls = 0;
    long long pixels_read_back = 0;
    long long texture_copies = 0;  // glCopyTexSubImage2D from the drawable (rtt-copy)
    long long pixels_touched = 0;  // area of every pass's viewport or scissor
    long long shadow_maps = 0;     // drawShadowMap passes (also counted in passes)
};

// The GL objects a device holds now, per kind: names generated (or created) minus names deleted.
// A host that runs many frames or many devices checks that this stops growing and ends at zero.
struct GlObjectCounts {
    long long textures = 0;
    long long framebuffers = 0;
    long long renderbuffers = 0;
    long long buffers = 0;
    long long vertex_arrays = 0;
    long long programs = 0;
    long long shaders = 0;  // deleted right after linking, so normally 0
    long long queries = 0;

    long long total() const {
        return textures + framebuffers + renderbuffers + buffers + vertex_arrays + programs + shaders + queries;
    }
    bool operator==(const GlObjectCounts& o) const {
        return textures == o.textures && framebuffers == o.framebuffers && renderbuffers == o.renderbuffers &&
               buffers == o.buffers && vertex_arrays == o.vertex_arrays && programs == o.programs &&
               shaders == o.shaders && queries == o.queries;
    }
    bool operator!=(const GlObjectCounts& o) const { return !(*this == o); }
};

// Bad input (with the limits) when the target is empty or larger than the device makes
// (DeviceDeclaration::max_target_width / max_target_height).
Status checkRenderTargetSize(const char* device, const RenderTargetDesc& desc, const DeviceDeclaration& declaration);

// Misuse (an internal error) when `rect` leaves a width x height texture or dst is too small.
Status checkReadBack(const char* device, Rect rect, int width, int height, std::size_t bytes_per_pixel,
                     std::size_t dst_bytes);

class Device {
public:
    virtual ~Device() = default;

    virtual const char* name() const = 0;  // "fbo-mrt", "cpu-readback", ...
    // The context's capabilities, after the capability mask, as the device was given them: a
    // device never edits them. What it does with them is its declaration.
    virtual const Caps& caps() const = 0;
    // What it runs (reductions, count encodings), where it compares, how it renders: filled once
    // at creation; core reads this, never the back end's name.
    virtual const DeviceDeclaration& declaration() const = 0;
    // Implementation choices made at creation ("MRT: native; read-back: glReadPixels").
    virtual std::string choices() const = 0;

    // Meshes, textures and materials of the scene go to the device; later draws name objects by index.
    // `levels`: empty, or one per mesh, the coarser index lists ObjectDraw::level draws.
    virtual Status uploadScene(const Scene& scene, const std::vector<MeshLevels>& levels = {}) = 0;
    // What the last uploadScene was given (empty: every mesh at full detail only).
    virtual const std::vector<MeshLevels>& meshLevels() const = 0;

    virtual Result<RenderTargetId> createRenderTarget(const RenderTargetDesc& desc) = 0;
    virtual void destroyRenderTarget(RenderTargetId target) = 0;
    virtual TextureId attachment(RenderTargetId target, int index) const = 0;
    virtual TextureId depthAttachment(RenderTargetId target) const = 0;  // 0 unless depth_texture

    // Scene draws write every colour attachment according to its role: in one pass where the
    // device has MRT, emulated by one pass per attachment where not. Objects whose material has
    // alpha < 1 are blended over what is behind them in ShadedColor attachments and write no
    // depth; in ObjectId attachments they write their ID like any other surface. Materials with
    // an alpha cut-off discard the texels below it in every attachment.
    virtual Status drawScene(RenderTargetId target, const ScenePassDesc& pass) = 0;

    // Renders a shadow map into `pass.slot` and returns it for ScenePassDesc::shadow_map; valid until
    // the slot is drawn again. Needs caps().depth_texture.
    virtual Result<TextureId> drawShadowMap(const ShadowMapPassDesc& pass) = 0;

    // Full-screen passes need shaders: none where declaration().compares_on_cpu.
    virtual Result<ProgramId> createProgram(const ProgramDesc& desc) = 0;
    virtual Status drawFullscreen(RenderTargetId target, const FullscreenPassDesc& pass) = 0;

    // The full-screen pass inside a GL_SAMPLES_PASSED query: how many fragments survived (were
    // not discarded). Needs caps().occlusion_query. Waits for the answer.
    virtual Result<std::uint64_t> countSamples(RenderTargetId target, const FullscreenPassDesc& pass) {
        (void)target;
        return unavailable(std::string(name()) + " has no occlusion queries (pass '" + pass.label + "')");
    }

    // The same, answered later: the query is issued now and its answer taken with sampleCount,
    // so that many queries are in flight at once (one wait per frame, not per query). The
    // default answers at once through countSamples and keeps the answer.
    virtual Result<SampleQueryId> beginCountSamples(RenderTargetId target, const FullscreenPassDesc& pass);
    // Waits for the answer; the id is free afterwards.
    virtual Result<std::uint64_t> sampleCount(SampleQueryId query);

    // Compute (caps().compute_shader; GL 4.3). The defaults say the back end has none.
    virtual Result<ProgramId> createComputeProgram(const ComputeProgramDesc& desc) {
        return unavailable(std::string(name()) + " runs no compute shaders (compute program '" + desc.name +
                           "'); back end fbo-mrt has them on a GL 4.3 context");
    }
    // A storage buffer of `bytes`, zeroed.
    virtual Result<BufferId> createStorageBuffer(std::size_t bytes) {
        return unavailable(std::string(name()) + " has no storage buffers (" + std::to_string(bytes) + " bytes asked)");
    }
    virtual void destroyStorageBuffer(BufferId buffer) { (void)buffer; }
    virtual Status clearStorageBuffer(BufferId buffer) {
        (void)buffer;
        return unavailable(std::string(name()) + " has no storage buffers");
    }
    virtual Status dispatchCompute(const ComputePassDesc& pass) {
        return unavailable(std::string(name()) + " runs no compute shaders (pass '" + pass.label + "')");
    }
    // Waits for every dispatch that wrote the buffer, then copies `bytes` from `offset` into dst.
    virtual Status readStorageBuffer(BufferId buffer, std::size_t offset, void* dst, std::size_t bytes) {
        (void)buffer, (void)offset, (void)dst, (void)bytes;
        return unavailable(std::string(name()) + " has no storage buffers");
    }

    // Mipmaps of a texture from its level 0 (glGenerateMipmap). Level L is max(1, W >> L) x
    // max(1, H >> L); how exact the averages are is the driver's business (see core/mipmap_counting).
    virtual Status generateMipmaps(TextureId texture) {
        (void)texture;
        return unavailable(std::string(name()) + " does not generate mipmaps of its render targets; "
                           "back end fbo-mrt has them");
    }

    // Reads `rect` of a texture into dst: rows bottom-up (y = 0 first), tightly packed,
    // bytesPerPixel(format) per pixel. Synchronous: the data is in dst when this returns.
    virtual Status readTexture(TextureId texture, Rect rect, void* dst, std::size_t dst_bytes) = 0;
    // The same for one mip level (rect in that level's texels). The default reads level 0 only.
    virtual Status readTextureLevel(TextureId texture, int level, Rect rect, void* dst, std::size_t dst_bytes) {
        if (level == 0) return readTexture(texture, rect, dst, dst_bytes);
        return unavailable(std::string(name()) + " reads no mip levels");
    }
    // A read-back in two halves: begin starts it (into a pixel buffer object where the device has
    // them, so the copy runs while the CPU goes on and later passes may overwrite the texture),
    // take waits for it and hands the bytes (layout as readTexture) to `use`, then frees the id.
    // Without PBOs (and in the default) begin reads at once and take hands over what it kept.
    // `format` is the texture's (what core created it with).
    virtual Result<ReadBackId> beginReadTexture(TextureId texture, int level, Rect rect, TextureFormat format);
    virtual Status takeReadBack(ReadBackId read,
                                const std::function<void(const std::uint8_t* bytes, std::size_t size)>& use);

    virtual void finish() = 0;

    // GPU time of the work between the two calls (GL_TIME_ELAPSED), where caps().timer_query;
    // endGpuTimer waits for the result and returns milliseconds, or -1 where there is no timer.
    // Timers do not nest.
    virtual void beginGpuTimer() {}
    virtual double endGpuTimer() { return -1.0; }
    // GL errors are checked at pass boundaries; this reports and clears any pending one.
    virtual Status checkErrors(const char* where) = 0;

    virtual const Counters& counters() const = 0;
    virtual void resetCounters() = 0;

    // The GL objects this device holds now (all zero for a device that makes none).
    virtual GlObjectCounts liveGlObjects() const { return {}; }

protected:
    // Kept by the default (synchronous) beginCountSamples / beginReadTexture until taken.
    std::vector<std::optional<std::uint64_t>> settled_samples_;
    std::vector<std::optional<std::vector<std::uint8_t>>> settled_reads_;
};

}  // namespace synvis::rhi
