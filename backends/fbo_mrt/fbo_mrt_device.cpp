#include "backends/fbo_mrt/fbo_mrt_device.hpp"

#include "backends/gl/gl_formats.hpp"
#include "backends/gl/missing_list.hpp"

namespace synvis {
namespace {

// Everything runs on the GPU here (the declaration's defaults: framebuffer objects, native MRT):
// the compare in GLSL 3.30 into integer, float or RGBA8 class buffers, and every reduction there is.
rhi::DeviceDeclaration fboMrtDeclaration(const Caps& caps) {
    using Kind = Reduction::Kind;
    rhi::DeviceDeclaration d;
    d.reductions = {Kind::PingPong, Kind::Occlusion, Kind::Compute, Kind::Mipmap, Kind::Cpu};
    d.count_encodings = {CountEncoding::Uint32, CountEncoding::Float32, CountEncoding::Rgba8Digits};
    d.scene_depth = FboMrtDevice::sceneDepth(caps);
    return d;
}

const char* framebufferStatusName(GLenum status) {
    switch (status) {
        case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
        case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
        case GL_FRAMEBUFFER_UNSUPPORTED: return "GL_FRAMEBUFFER_UNSUPPORTED";
        case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE: return "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE";
        default: return "incomplete";
    }
}

}  // namespace

std::string FboMrtDevice::missing(const Caps& c) {
    gl::MissingList lacks;
    lacks.need(c.glsl_330, "GLSL 3.30");
    lacks.need(c.framebuffer_object, "framebuffer objects (GL 3.0 / ARB_framebuffer_object)");
    lacks.need(c.vertex_array_object, "vertex array objects");
    lacks.need(c.max_draw_buffers >= 2, "2 draw buffers (MRT)");
    if (lacks.empty()) return {};
    return "fbo-mrt needs " + lacks.text() + "; this context has " + c.versionLine();
}

DepthFormat FboMrtDevice::sceneDepth(const Caps& c) {
    return c.clip_control && c.depth_buffer_float ? DepthFormat::ReversedFloat32 : DepthFormat::Fixed24;
}

FboMrtDevice::FboMrtDevice(Context& context, const Caps& caps)
    : DeviceBase("fbo-mrt", context, caps, fboMrtDeclaration(caps), gl::MeshStorage::VertexArrays) {}

Status FboMrtDevice::init() {
    SYNVIS_TRY(loadFunctions());
    SYNVIS_TRY(buildSceneProgram("scene", gl::GlslDialect::Glsl330, {{"vec4", "o_color"}, {"vec4", "o_id"}}));
    fullscreen_.create(gl_, true);
    gl_.GenFramebuffers(1, &read_framebuffer_);
    declaration_.multisample = probeMultisamplePatterns();
    std::string multisampled;
    for (const rhi::MultisamplePattern& p : declaration_.multisample)
        multisampled += (multisampled.empty() ? "" : ", ") + std::to_string(p.samples);
    choices_ = std::string("MRT: native (colour + ID + depth in one pass); depth: ") +
               (declaration_.scene_depth == DepthFormat::ReversedFloat32 ? "32-bit float, reversed (glClipControl [0, 1], GREATER)"
                                           : "24-bit fixed") +
               "; samples: " +
               (multisampled.empty() ? std::string("supersampled (no multisampled textures here)")
                                     : "multisampled at " + multisampled + " per pixel, supersampled otherwise") +
               "; shaders: GLSL 3.30" +
               (caps_.compute_shader ? ", compute in GLSL 4.30" : "") + "; read-back: glReadPixels from a read FBO" +
               (caps_.pixel_buffer_object ? " into pixel buffer objects (mapped when the counts are needed)"
                                          : " straight into memory (no pixel buffer objects)");
    return checkErrors("fbo-mrt: creating the device");
}

FboMrtDevice::~FboMrtDevice() {
    if (!context_.makeCurrent()) return;  // the context is gone: so are its objects
    sample_queries_.release(gl_);
    for (std::size_t i = 1; i < storage_buffers_.size(); ++i) destroyStorageBuffer(rhi::BufferId(i));
    gl_.DeleteFramebuffers(1, &read_framebuffer_);
}

Result<rhi::RenderTargetId> FboMrtDevice::createRenderTarget(const rhi::RenderTargetDesc& desc) {
    SYNVIS_TRY(context_.makeCurrent());
    if (int(desc.colors.size()) > caps_.max_color_attachments || int(desc.colors.size()) > caps_.max_draw_buffers)
        return unavailable("fbo-mrt: render target '" + desc.label + "' needs " + std::to_string(desc.colors.size()) +
                           " colour attachments; this context has " + std::to_string(caps_.max_draw_buffers));
    auto id = keepRenderTarget(desc, [&](int w, int h, rhi::TextureFormat f) { return createTexture(w, h, f); });
    if (!id) return id.error();
    gl::TargetRecord& rt = *target(*id);
    gl_.GenFramebuffers(1, &rt.framebuffer);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, rt.framebuffer);
    for (std::size_t i = 0; i < rt.textures.size(); ++i)
        gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GLenum(GL_COLOR_ATTACHMENT0 + i), GL_TEXTURE_2D,
                                 texture(rt.textures[i])->name, 0);
    if (rt.depth_texture) {
        gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, texture(rt.depth_texture)->name, 0);
    } else if (rt.depth) {
        gl_.GenRenderbuffers(1, &rt.depth_buffer);
        gl_.BindRenderbuffer(GL_RENDERBUFFER, rt.depth_buffer);
        gl_.RenderbufferStorage(GL_RENDERBUFFER, gl::glFormatOf(rhi::depthTextureFormat(declaration_.scene_depth)).internal, desc.width,
                                desc.height);
        gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rt.depth_buffer);
    }
    const GLenum status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        destroyRenderTarget(*id);
        return glFailure("fbo-mrt: framebuffer '" + desc.label + "' is " + framebufferStatusName(status));
    }
    if (desc.multisample.samples() > 1) {
        if (Status twin = createMultisampledTwin(rt, desc); !twin) {
            destroyRenderTarget(*id);
            return twin.error();
        }
    }
    SYNVIS_TRY(checkErrors("fbo-mrt: creating a render target"));
    return *id;
}

Result<rhi::ProgramId> FboMrtDevice::createProgram(const rhi::ProgramDesc& desc) {
    // Passes that read scene depth (the hazy compare) read it as this device draws it.
    std::vector<std::string> defines;
    if (declaration_.scene_depth == DepthFormat::ReversedFloat32) defines.push_back("SV_FLOAT_DEPTH 1");
    return buildFullscreenProgram(desc, gl::GlslDialect::Glsl330, desc.name, defines);
}

Status FboMrtDevice::drawFullscreen(rhi::RenderTargetId id, const rhi::FullscreenPassDesc& pass) {
    const gl::TargetRecord* rt = target(id);
    if (!rt) return internalError("fbo-mrt: full-screen pass '" + pass.label + "' names no live target");
    gl_.BindFramebuffer(GL_FRAMEBUFFER, rt->framebuffer);
    std::vector<GLenum> buffers;
    for (std::size_t i = 0; i < rt->textures.size(); ++i) buffers.push_back(GLenum(GL_COLOR_ATTACHMENT0 + i));
    gl_.DrawBuffers(GLsizei(buffers.size()), buffers.data());
    auto program = beginFullscreenPass(pass);
    if (!program) return program.error();
    fullscreen_.draw(gl_);
    return endFullscreenPass(pass);
}

}  // namespace synvis
