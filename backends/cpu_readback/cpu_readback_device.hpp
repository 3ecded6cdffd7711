// cpu-readback: GL 1.x fixed function draws each pass, glReadPixels brings it to the CPU, and
// the comparison and counting happen there. No shader, no MRT (emulated: one pass per
// attachment), an FBO only where one exists (else the context's own drawable).
#pragma once
#include "backends/gl/gl_device_base.hpp"

namespace synvis {

class CpuReadbackDevice final : public gl::DeviceBase {
public:
    CpuReadbackDevice(Context& context, const Caps& caps);
    ~CpuReadbackDevice() override;

    // Fixed-function draws into one surface, once per attachment, each read back into memory.
    Status drawScene(rhi::RenderTargetId target, const rhi::ScenePassDesc& pass) override;
    // Attachments live in memory (RGBA8; depth as one uint32 per pixel): there this back end
    // compares, and read-backs copy out of it.
    Result<rhi::RenderTargetId> createRenderTarget(const rhi::RenderTargetDesc& desc) override;
    Status readTexture(rhi::TextureId texture, rhi::Rect rect, void* dst, std::size_t dst_bytes) override;
    // cpu_readback_shadow.cpp: fixed-function shadow maps (depth textures, ARB_shadow, texgen).
    Result<rhi::TextureId> drawShadowMap(const rhi::ShadowMapPassDesc& pass) override;

    // For the creator table: says so where the context has no fixed function, or neither FBOs
    // nor a drawable; else empty.
    static std::string missing(const Caps& caps);

private:
    // Decides the drawing surface: an FBO where there is one, else the drawable.
    Status init() override;
    Status bindSurface(int width, int height);
    void releaseSurface();
    void clearSurface(const glm::vec4& color);
    void drawObjects(const rhi::ScenePassDesc& pass, rhi::AttachmentRole role, const Lighting& lighting);
    // The shaded colour of a pass with a shadow map: lit and in-shadow renders, picked per pixel by
    // the shadow-map lookup of the front-most opaque surface.
    Status drawShadowedColor(const rhi::ScenePassDesc& pass, rhi::TextureId color_texture, const rhi::Rect& region,
                             bool keep_depth, rhi::TextureId depth_texture);
    void drawLitMask(const rhi::ScenePassDesc& pass, GLuint shadow_map);
    rhi::TextureId newMemoryTexture(int width, int height, rhi::TextureFormat format);
    void readRegionInto(rhi::TextureId texture, const rhi::Rect& region, GLenum format, GLenum type);

    bool use_fbo_ = false;
    GLuint framebuffer_ = 0, color_buffer_ = 0, depth_buffer_ = 0;
    int surface_width_ = 0, surface_height_ = 0;
    std::vector<float> vertex_colors_;         // scratch, reused per draw
    std::vector<std::uint8_t> read_scratch_;   // scratch, reused per read-back
    std::vector<std::uint8_t> shadowed_scratch_, mask_scratch_;  // scratch of drawShadowedColor
};

}  // namespace synvis
