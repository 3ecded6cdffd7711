// rtt-copy: the GL 2.1 / pbuffer-era render-to-texture of the 2004 thesis, generalised. Every
// pass draws into the context's own drawable (pbuffer, OSMesa buffer, window) and is copied into
// textures with glCopyTexSubImage2D; reductions copy each quarter-area step back the same way.
// No framebuffer-object call exists on this path; shaders are GLSL 1.10.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "backends/gl/gl_functions.hpp"
#include "backends/gl/gpu_timer.hpp"
#include "backends/gl/sample_counter.hpp"
#include "backends/gl/scene_shader.hpp"
#include "core/rhi/context.hpp"
#include "core/query/lighting.hpp"
#include "core/rhi/rhi.hpp"

namespace synvis {

struct Scene;

std::string rttCopyMissing(const Caps& caps);
Result<std::unique_ptr<rhi::Device>> createRttCopyDevice(Context& context, const Caps& caps);

class RttCopyDevice final : public rhi::Device {
public:
    RttCopyDevice(Context& context, const Caps& caps);
    ~RttCopyDevice() override;
    Status init();

    const char* name() const override { return "rtt-copy"; }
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
    };
    struct TargetRecord {
        int width = 0, height = 0;
        std::vector<rhi::AttachmentDesc> colors;
        std::vector<rhi::TextureId> textures;
        rhi::TextureId depth_texture = 0;  // GL_DEPTH_COMPONENT24, copied from the drawable's depth
        bool depth = false;
        bool live = false;
    };
    struct MeshRecord {
        GLuint buffers[4] = {0, 0, 0, 0};  // positions, normals, uvs, indices
        GLsizei index_count = 0;
    };
    // What the drawable still shows: the last texture copied from it and where, so a read-back
    // of that texture reads the drawable instead (no FBO to read a texture through).
    struct DrawableMirror {
        rhi::TextureId texture = 0;
        rhi::Rect region;
    };

    Status ensureDrawable(int width, int height);
    Result<rhi::TextureId> createTexture(int width, int height, rhi::TextureFormat format);
    void copyDrawableInto(rhi::TextureId texture, const rhi::Rect& region);
    Status drawObjects(const rhi::ScenePassDesc& pass, bool write_id);
    GLuint shadowTextureName(rhi::TextureId id) const;
    void releaseScene();

    Context& context_;
    Caps caps_;
    gl::Functions gl_;
    GLuint scene_program_ = 0;
    gl::SceneShaderUniforms scene_uniforms_{};
    GLuint fullscreen_buffer_ = 0;
    GLuint core_vertex_array_ = 0;  // only on core-profile contexts, which demand one
    int drawable_width_ = 0, drawable_height_ = 0;
    DrawableMirror mirror_;
    std::vector<TextureRecord> textures_{1};
    std::vector<TargetRecord> targets_{1};
    std::vector<GLuint> programs_{0};
    std::vector<MeshRecord> meshes_;
    std::vector<GLuint> scene_textures_;
    struct ShadowSlot {
        rhi::TextureId texture = 0;
        int size = 0;
    } shadow_slots_[2];
    const Scene* scene_ = nullptr;
    Lighting lighting_;
    rhi::Counters counters_;
    gl::GpuTimer timer_;
    gl::SampleCounter sample_counter_;
};

}  // namespace synvis
