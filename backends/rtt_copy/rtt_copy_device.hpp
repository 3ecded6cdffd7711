// rtt-copy: the GL 2.1 / pbuffer-era render-to-texture of the 2004 thesis, generalised. Every
// pass draws into the context's own drawable (pbuffer, OSMesa buffer, window) and is copied into
// textures with glCopyTexSubImage2D; reductions copy each quarter-area step back the same way.
// No framebuffer-object call exists on this path; shaders are GLSL 1.10.
#pragma once
#include "backends/gl/gl_device_base.hpp"

namespace synvis {

class RttCopyDevice final : public gl::DeviceBase {
public:
    RttCopyDevice(Context& context, const Caps& caps);

    // rtt_copy_device.cpp: textures only (no FBO to attach them to); GLSL 1.10 programs with one
    // vec4 output, the drawable having one colour buffer; read-backs from the drawable where it
    // still shows the texture, else of the whole texture, cut.
    Result<rhi::RenderTargetId> createRenderTarget(const rhi::RenderTargetDesc& desc) override;
    Result<rhi::ProgramId> createProgram(const rhi::ProgramDesc& desc) override;
    Status drawFullscreen(rhi::RenderTargetId target, const rhi::FullscreenPassDesc& pass) override;
    Status readTexture(rhi::TextureId texture, rhi::Rect rect, void* dst, std::size_t dst_bytes) override;
    // rtt_copy_scene.cpp: MRT emulated, the same draws once per attachment, each copied into its
    // texture; shadow maps drawn depth only and copied into the slot's depth texture.
    Status drawScene(rhi::RenderTargetId target, const rhi::ScenePassDesc& pass) override;
    Result<rhi::TextureId> drawShadowMap(const rhi::ShadowMapPassDesc& pass) override;

    // For the creator table: why rtt-copy cannot run here (no GLSL 1.10, depth textures or
    // drawable), or empty.
    static std::string missing(const Caps& caps);

private:
    // What the drawable still shows: the last texture copied from it and where, so a read-back
    // of that texture reads the drawable instead (no FBO to read a texture through).
    struct DrawableMirror {
        rhi::TextureId texture = 0;
        rhi::Rect region;
    };

    // The GLSL 1.10 scene program and the full-screen triangle.
    Status init() override;
    Status ensureDrawable(int width, int height);
    void copyDrawableInto(rhi::TextureId texture, const rhi::Rect& region);
    Status drawObjects(const rhi::ScenePassDesc& pass, bool write_id);

    int drawable_width_ = 0, drawable_height_ = 0;
    DrawableMirror mirror_;
};

}  // namespace synvis
