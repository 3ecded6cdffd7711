// cpu-readback: GL 1.x fixed function draws each pass, glReadPixels brings it to the CPU, and
// the comparison and counting happen there. No shader, no MRT (emulated: one pass per
// attachment), an FBO only where one exists (else the context's own drawable).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "backends/gl/gl_functions.hpp"
#include "backends/gl/gpu_timer.hpp"
#include "backends/gl/pixel_pack_reads.hpp"
#include "core/rhi/context.hpp"
#include "core/query/lighting.hpp"
#include "core/rhi/rhi.hpp"

namespace synvis {

struct Scene;

std::string cpuReadbackMissing(const Caps& caps);
Result<std::unique_ptr<rhi::Device>> createCpuReadbackDevice(Context& context, const Caps& caps);

class CpuReadbackDevice final : public rhi::Device {
public:
    CpuReadbackDevice(Context& context, const Caps& caps);
    ~CpuReadbackDevice() override;
    Status init();

    const char* name() const override { return "cpu-readback"; }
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
    Status readTexture(rhi::TextureId texture, rhi::Rect rect, void* dst, std::size_t dst_bytes) override;
    void finish() override;
    void beginGpuTimer() override { timer_.begin(gl_, caps_.timer_query); }
    double endGpuTimer() override { return timer_.end(gl_); }
    Status checkErrors(const char* where) override;
    const rhi::Counters& counters() const override { return counters_; }
    void resetCounters() override { counters_ = {}; }

private:
    // Render-target attachments live in CPU memory: that is where this back end compares.
    struct CpuTexture {
        int width = 0, height = 0;
        std::vector<std::uint8_t> rgba;  // bottom-up rows; 4 bytes per pixel (RGBA8, or uint32 depth)
        GLuint shadow_map = 0;           // instead: a GL depth texture the fixed-function lookup compares with
    };
    struct TargetRecord {
        int width = 0, height = 0;
        std::vector<rhi::AttachmentDesc> colors;
        std::vector<rhi::TextureId> textures;
        rhi::TextureId depth_texture = 0;
        bool depth = false;
        bool live = false;
    };

    Status bindSurface(int width, int height);
    void drawObjects(const rhi::ScenePassDesc& pass, rhi::AttachmentRole role, const Lighting& lighting);
    // The shaded colour of a pass with a shadow map: lit and in-shadow renders, picked per pixel by
    // the shadow-map lookup of the front-most opaque surface.
    Status drawShadowedColor(const rhi::ScenePassDesc& pass, rhi::TextureId texture, const rhi::Rect& region,
                             bool keep_depth, rhi::TextureId depth_texture);
    void drawLitMask(const rhi::ScenePassDesc& pass, GLuint shadow_map);
    void clearSurface(const glm::vec4& color);
    rhi::TextureId newCpuTexture(int width, int height);
    void readRegionInto(rhi::TextureId texture, const rhi::Rect& region, GLenum format, GLenum type);
    void releaseSurface();

    Context& context_;
    Caps caps_;
    gl::Functions gl_;
    bool use_fbo_ = false;
    GLuint framebuffer_ = 0, color_buffer_ = 0, depth_buffer_ = 0;
    int surface_width_ = 0, surface_height_ = 0;
    std::vector<CpuTexture> textures_{1};
    std::vector<TargetRecord> targets_{1};
    std::vector<GLuint> scene_textures_;
    std::vector<float> vertex_colors_;         // scratch, reused per draw
    std::vector<std::uint8_t> read_scratch_;   // scratch, reused per read-back
    std::vector<std::uint8_t> shadowed_scratch_, mask_scratch_;  // scratch of drawShadowedColor
    rhi::TextureId shadow_slots_[2] = {0, 0};
    const Scene* scene_ = nullptr;
    Lighting lighting_;
    rhi::Counters counters_;
    gl::GpuTimer timer_;
    gl::PixelPackReads pixel_reads_;
};

}  // namespace synvis
