// fbo-mrt: GL 3.3 framebuffer objects with multiple render targets. One scene pass writes
// shaded colour, object ID and depth together; reductions ping-pong between FBOs.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "backends/gl/gl_functions.hpp"
#include "backends/gl/gpu_timer.hpp"
#include "backends/gl/pixel_pack_reads.hpp"
#include "backends/gl/sample_counter.hpp"
#include "backends/gl/sample_query_pool.hpp"
#include "backends/gl/scene_shader.hpp"
#include "core/rhi/context.hpp"
#include "core/query/lighting.hpp"
#include "core/rhi/rhi.hpp"

namespace synvis {

struct Scene;

// Empty when fbo-mrt can run with these caps; else what it lacks.
std::string fboMrtMissing(const Caps& caps);
Result<std::unique_ptr<rhi::Device>> createFboMrtDevice(Context& context, const Caps& caps);

class FboMrtDevice final : public rhi::Device {
public:
    FboMrtDevice(Context& context, const Caps& caps);
    ~FboMrtDevice() override;
    Status init();

    const char* name() const override { return "fbo-mrt"; }
    const Caps& caps() const override { return caps_; }
    std::string choices() const override;

    Status uploadScene(const Scene& scene) override;
    Result<rhi::RenderTargetId> createRenderTarget(const rhi::RenderTargetDesc& desc) override;
    void destroyRenderTarget(rhi::RenderTargetId target) override;
    rhi::TextureId attachment(rhi::RenderTargetId target, int index) const override;
    rhi::TextureId depthAttachment(rhi::RenderTargetId target) const override;
    Status drawScene(rhi::RenderTargetId target, const rhi::ScenePassDesc& pass) override;
    Result<rhi::TextureId> drawShadowMap(const rhi::ShadowMapPassDesc& pass) override;
    Result<rhi::ProgramId> createProgram(const rhi::ProgramDesc& desc) override;
    Status drawFullscreen(rhi::RenderTargetId target, const rhi::FullscreenPassDesc& pass) override;
    Result<std::uint64_t> countSamples(rhi::RenderTargetId target, const rhi::FullscreenPassDesc& pass) override {
        return sample_counter_.count(gl_, caps_.occlusion_query, caps_.timer_query, name(),
                                     [&] { return drawFullscreen(target, pass); });
    }
    // Deferred occlusion queries, PBO read-backs and mipmaps: fbo_mrt_readback.cpp.
    Result<rhi::SampleQueryId> beginCountSamples(rhi::RenderTargetId target, const rhi::FullscreenPassDesc& pass) override;
    Result<std::uint64_t> sampleCount(rhi::SampleQueryId query) override;
    Status generateMipmaps(rhi::TextureId texture) override;
    Status readTextureLevel(rhi::TextureId texture, int level, rhi::Rect rect, void* dst, std::size_t dst_bytes) override;
    Result<rhi::ReadBackId> beginReadTexture(rhi::TextureId texture, int level, rhi::Rect rect,
                                             rhi::TextureFormat format) override;
    Status takeReadBack(rhi::ReadBackId read,
                        const std::function<void(const std::uint8_t*, std::size_t)>& use) override;
    // Compute programs, storage buffers and dispatches: fbo_mrt_compute.cpp.
    Result<rhi::ProgramId> createComputeProgram(const rhi::ComputeProgramDesc& desc) override;
    Result<rhi::BufferId> createStorageBuffer(std::size_t bytes) override;
    void destroyStorageBuffer(rhi::BufferId buffer) override;
    Status clearStorageBuffer(rhi::BufferId buffer) override;
    Status dispatchCompute(const rhi::ComputePassDesc& pass) override;
    Status readStorageBuffer(rhi::BufferId buffer, std::size_t offset, void* dst, std::size_t bytes) override;
    Status readTexture(rhi::TextureId texture, rhi::Rect rect, void* dst, std::size_t dst_bytes) override;
    void finish() override;
    void beginGpuTimer() override { timer_.begin(gl_, caps_.timer_query); }
    double endGpuTimer() override { return timer_.end(gl_); }
    Status checkErrors(const char* where) override;
    const rhi::Counters& counters() const override { return counters_; }
    void resetCounters() override { counters_ = {}; }

private:
    struct TextureRecord {
        GLuint name = 0;
        rhi::TextureFormat format = rhi::TextureFormat::RGBA8;
        int width = 0, height = 0;
        bool mip_levels = false;  // levels 1.. allocated (generateMipmaps)
    };
    struct TargetRecord {
        GLuint framebuffer = 0;
        GLuint depth = 0;                  // a renderbuffer, or 0 when the depth is a texture
        rhi::TextureId depth_texture = 0;  // when the depth can be sampled and read back
        int width = 0, height = 0;
        std::vector<rhi::AttachmentDesc> colors;
        std::vector<rhi::TextureId> textures;
        bool live = false;
    };
    struct MeshRecord {
        GLuint vertex_array = 0;
        GLuint buffers[4] = {0, 0, 0, 0};  // positions, normals, uvs, indices
        GLsizei index_count = 0;
    };

    struct ShadowSlot {
        GLuint framebuffer = 0;
        rhi::TextureId texture = 0;
        int size = 0;
    };

    Result<rhi::TextureId> createTexture(int width, int height, rhi::TextureFormat format);
    // Binds level `level` of a texture to the read framebuffer; the level's size, or an error.
    Result<rhi::Rect> bindForReading(rhi::TextureId texture, int level, const char* what);
    Status bindTextures(GLuint program, const std::string& label, const std::vector<rhi::TextureBinding>& textures);
    GLuint shadowTextureName(rhi::TextureId id) const;
    void releaseShadowSlots();
    void releaseScene();
    const TargetRecord* target(rhi::RenderTargetId id) const;


    Context& context_;
    Caps caps_;
    gl::Functions gl_;
    GLuint scene_program_ = 0;
    gl::SceneShaderUniforms scene_uniforms_{};
    GLuint fullscreen_vertex_array_ = 0, fullscreen_buffer_ = 0;
    GLuint read_framebuffer_ = 0;
    std::vector<TextureRecord> textures_{1};  // index 0 is "none"
    std::vector<TargetRecord> targets_{1};
    std::vector<GLuint> programs_{0};
    std::vector<MeshRecord> meshes_;
    std::vector<GLuint> scene_textures_;
    ShadowSlot shadow_slots_[2];
    const Scene* scene_ = nullptr;
    Lighting lighting_;
    rhi::Counters counters_;
    gl::GpuTimer timer_;
    gl::SampleCounter sample_counter_;
    gl::SampleQueryPool sample_queries_;
    gl::PixelPackReads pixel_reads_;
    struct StorageRecord {
        GLuint name = 0;
        std::size_t bytes = 0;
    };
    std::vector<StorageRecord> storage_buffers_{1};
};

}  // namespace synvis
