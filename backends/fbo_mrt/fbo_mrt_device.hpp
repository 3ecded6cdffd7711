// fbo-mrt: GL 3.3 framebuffer objects with multiple render targets. One scene pass writes
// shaded colour, object ID and depth together; reductions ping-pong between FBOs.
#pragma once
#include "backends/gl/gl_device_base.hpp"
#include "backends/gl/sample_query_pool.hpp"

namespace synvis {

class FboMrtDevice final : public gl::DeviceBase {
public:
    FboMrtDevice(Context& context, const Caps& caps);
    ~FboMrtDevice() override;

    // fbo_mrt_device.cpp: a framebuffer object per target (depth a texture or a renderbuffer), and
    // GLSL 3.30 full-screen programs with any number of vec4 / uvec4 outputs.
    Result<rhi::RenderTargetId> createRenderTarget(const rhi::RenderTargetDesc& desc) override;
    Result<rhi::ProgramId> createProgram(const rhi::ProgramDesc& desc) override;
    Status drawFullscreen(rhi::RenderTargetId target, const rhi::FullscreenPassDesc& pass) override;
    // fbo_mrt_scene.cpp: every attachment in one pass (MRT).
    Status drawScene(rhi::RenderTargetId target, const rhi::ScenePassDesc& pass) override;
    // fbo_mrt_shadow.cpp: the casters' depths through a depth-only framebuffer object.
    Result<rhi::TextureId> drawShadowMap(const rhi::ShadowMapPassDesc& pass) override;

    // fbo_mrt_readback.cpp: read-backs through a read FBO (and PBOs), deferred occlusion queries, mipmaps.
    Status readTexture(rhi::TextureId texture, rhi::Rect rect, void* dst, std::size_t dst_bytes) override;
    Status readTextureLevel(rhi::TextureId texture, int level, rhi::Rect rect, void* dst, std::size_t dst_bytes) override;
    Result<rhi::ReadBackId> beginReadTexture(rhi::TextureId texture, int level, rhi::Rect rect,
                                             rhi::TextureFormat format) override;
    Status takeReadBack(rhi::ReadBackId read,
                        const std::function<void(const std::uint8_t*, std::size_t)>& use) override;
    Result<rhi::SampleQueryId> beginCountSamples(rhi::RenderTargetId target, const rhi::FullscreenPassDesc& pass) override;
    Result<std::uint64_t> sampleCount(rhi::SampleQueryId query) override;
    Status generateMipmaps(rhi::TextureId texture) override;

    // fbo_mrt_compute.cpp: compute programs, storage buffers and dispatches (GL 4.3).
    Result<rhi::ProgramId> createComputeProgram(const rhi::ComputeProgramDesc& desc) override;
    Result<rhi::BufferId> createStorageBuffer(std::size_t bytes) override;
    void destroyStorageBuffer(rhi::BufferId buffer) override;
    Status clearStorageBuffer(rhi::BufferId buffer) override;
    Status dispatchCompute(const rhi::ComputePassDesc& pass) override;
    Status readStorageBuffer(rhi::BufferId buffer, std::size_t offset, void* dst, std::size_t bytes) override;

    // For the creator table: what fbo-mrt lacks here of GL 3.3 (GLSL 3.30, FBOs, vertex arrays,
    // 2 draw buffers); empty if nothing.
    static std::string missing(const Caps& caps);
    // How this device's scene passes hold depth with these caps, as it declares them: reversed Z into
    // 32-bit float depth where glClipControl (GL 4.5 / ARB_clip_control) and float depth (GL 3.0 /
    // ARB_depth_buffer_float) both are, else 24-bit fixed.
    static DepthFormat sceneDepth(const Caps& caps);

private:
    // fbo_mrt_multisample.cpp: the counts this context draws multisampled, with their positions
    // (for the declaration); a target's multisampled twin; a scene pass's rectangles in the twin's
    // pixels; and the pass that writes each sample of the twin into its texel of the target.
    std::vector<rhi::MultisamplePattern> probeMultisamplePatterns();
    Status createMultisampledTwin(gl::TargetRecord& rt, const rhi::RenderTargetDesc& desc);
    Result<rhi::ScenePassDesc> inTwinPixels(const rhi::ScenePassDesc& pass, const gl::TargetRecord& rt) const;
    Result<GLuint> unpackProgram(bool color, bool id, bool depth);
    Status unpackSamples(const gl::TargetRecord& rt, const rhi::ScenePassDesc& pass);
    // The scene pass itself, into whichever framebuffer `framebuffer` is (the target's or its twin's).
    Status drawScenePass(const gl::TargetRecord& rt, GLuint framebuffer, const rhi::ScenePassDesc& pass);

    struct StorageRecord {
        GLuint name = 0;
        std::size_t bytes = 0;
    };

    // The scene program, the full-screen triangle and the read framebuffer.
    Status init() override;
    // Binds level `level` of a texture to the read framebuffer; the level's size, or an error.
    Result<rhi::Rect> bindForReading(rhi::TextureId texture, int level, const char* what);
    const StorageRecord* storageBuffer(rhi::BufferId id) const;

    GLuint read_framebuffer_ = 0;
    gl::SampleQueryPool sample_queries_;
    std::vector<StorageRecord> storage_buffers_{1};
    rhi::ProgramId unpack_programs_[8] = {};  // by which of colour (1), ID (2), depth (4) it writes
};

}  // namespace synvis
