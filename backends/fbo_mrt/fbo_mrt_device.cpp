#include "backends/fbo_mrt/fbo_mrt_device.hpp"

#include <cstring>

#include "backends/gl/gl_formats.hpp"
#include "backends/gl/gl_program.hpp"
#include "backends/gl/glsl_dialect.hpp"
#include "core/rhi/shader_sources.hpp"

namespace synvis {
namespace {

using gl::GlFormat;
using gl::glFormatOf;
using gl::GlslDialect;
using gl::ShaderStage;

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

std::string fboMrtMissing(const Caps& c) {
    std::string missing;
    const auto need = [&](bool have, const char* what) {
        if (!have) missing += std::string(missing.empty() ? "" : ", ") + what;
    };
    need(c.glsl_330, "GLSL 3.30");
    need(c.framebuffer_object, "framebuffer objects (GL 3.0 / ARB_framebuffer_object)");
    need(c.vertex_array_object, "vertex array objects");
    need(c.max_draw_buffers >= 2, "2 draw buffers (MRT)");
    if (missing.empty()) return {};
    return "fbo-mrt needs " + missing + "; this context has " + c.versionLine();
}

Result<std::unique_ptr<rhi::Device>> createFboMrtDevice(Context& context, const Caps& caps) {
    if (std::string why = fboMrtMissing(caps); !why.empty()) return unavailable(why);
    auto device = std::make_unique<FboMrtDevice>(context, caps);
    SYNVIS_TRY(device->init());
    return std::unique_ptr<rhi::Device>(std::move(device));
}

FboMrtDevice::FboMrtDevice(Context& context, const Caps& caps) : context_(context), caps_(caps) {}

Status FboMrtDevice::init() {
    SYNVIS_TRY(context_.makeCurrent());
    gl_.load(context_);
    gl::ProgramSources scene{"scene",
                             gl::glslPreamble(GlslDialect::Glsl330, ShaderStage::Vertex, {}),
                             gl::glslPreamble(GlslDialect::Glsl330, ShaderStage::Fragment,
                                              {{"vec4", "o_color"}, {"vec4", "o_id"}}),
                             shaderSource("scene_vertex"), shaderSource("scene_fragment"),
                             {{"a_position", 0}, {"a_normal", 1}, {"a_uv", 2}}, {}};
    auto program = gl::buildProgram(gl_, scene);
    if (!program) return program.error();
    scene_program_ = *program;
    scene_uniforms_ = gl::SceneShaderUniforms::lookUp(gl_, scene_program_);
    // The full-screen triangle: one vertex array for every full-screen pass.
    const GLfloat corners[] = {-1.0f, -1.0f, 3.0f, -1.0f, -1.0f, 3.0f};
    gl_.GenVertexArrays(1, &fullscreen_vertex_array_);
    gl_.BindVertexArray(fullscreen_vertex_array_);
    gl_.GenBuffers(1, &fullscreen_buffer_);
    gl_.BindBuffer(GL_ARRAY_BUFFER, fullscreen_buffer_);
    gl_.BufferData(GL_ARRAY_BUFFER, sizeof(corners), corners, GL_STATIC_DRAW);
    gl_.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    gl_.EnableVertexAttribArray(0);
    gl_.BindVertexArray(0);
    gl_.GenFramebuffers(1, &read_framebuffer_);
    return checkErrors("fbo-mrt: creating the device");
}

FboMrtDevice::~FboMrtDevice() {
    if (!context_.makeCurrent()) return;  // the context is gone: so are its objects
    releaseScene();
    releaseShadowSlots();
    for (std::size_t i = 1; i < targets_.size(); ++i) destroyRenderTarget(rhi::RenderTargetId(i));
    for (TextureRecord& t : textures_)
        if (t.name) gl_.DeleteTextures(1, &t.name);
    for (GLuint p : programs_)
        if (p) gl_.DeleteProgram(p);
    if (scene_program_) gl_.DeleteProgram(scene_program_);
    timer_.release(gl_);
    sample_counter_.release(gl_);
    sample_queries_.release(gl_);
    pixel_reads_.release(gl_);
    for (std::size_t i = 1; i < storage_buffers_.size(); ++i) destroyStorageBuffer(rhi::BufferId(i));
    gl_.DeleteVertexArrays(1, &fullscreen_vertex_array_);
    gl_.DeleteBuffers(1, &fullscreen_buffer_);
    gl_.DeleteFramebuffers(1, &read_framebuffer_);
}

std::string FboMrtDevice::choices() const {
    return std::string("MRT: native (colour + ID + depth in one pass); shaders: GLSL 3.30") +
           (caps_.compute_shader ? ", compute in GLSL 4.30" : "") + "; read-back: glReadPixels from a read FBO" +
           (caps_.pixel_buffer_object ? " into pixel buffer objects (mapped when the counts are needed)"
                                      : " straight into memory (no pixel buffer objects)");
}

Result<rhi::TextureId> FboMrtDevice::createTexture(int width, int height, rhi::TextureFormat format) {
    auto name = gl::createExactTexture(gl_, width, height, format, "fbo-mrt");
    if (!name) return name.error();
    textures_.push_back({*name, format, width, height});
    return rhi::TextureId(textures_.size() - 1);
}

Result<rhi::RenderTargetId> FboMrtDevice::createRenderTarget(const rhi::RenderTargetDesc& desc) {
    SYNVIS_TRY(context_.makeCurrent());
    SYNVIS_TRY(checkRenderTargetSize("fbo-mrt", desc, caps_));
    if (int(desc.colors.size()) > caps_.max_color_attachments || int(desc.colors.size()) > caps_.max_draw_buffers)
        return unavailable("fbo-mrt: render target '" + desc.label + "' needs " + std::to_string(desc.colors.size()) +
                           " colour attachments; this context has " + std::to_string(caps_.max_draw_buffers));
    TargetRecord rt;
    rt.width = desc.width;
    rt.height = desc.height;
    rt.colors = desc.colors;
    gl_.GenFramebuffers(1, &rt.framebuffer);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, rt.framebuffer);
    for (std::size_t i = 0; i < desc.colors.size(); ++i) {
        auto texture = createTexture(desc.width, desc.height, desc.colors[i].format);
        if (!texture) return texture.error();
        rt.textures.push_back(*texture);
        gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GLenum(GL_COLOR_ATTACHMENT0 + i), GL_TEXTURE_2D,
                                 textures_[*texture].name, 0);
    }
    if (desc.depth && desc.depth_texture) {
        auto texture = createTexture(desc.width, desc.height, rhi::TextureFormat::Depth24);
        if (!texture) return texture.error();
        rt.depth_texture = *texture;
        gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, textures_[*texture].name, 0);
    } else if (desc.depth) {
        gl_.GenRenderbuffers(1, &rt.depth);
        gl_.BindRenderbuffer(GL_RENDERBUFFER, rt.depth);
        gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, desc.width, desc.height);
        gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rt.depth);
    }
    const GLenum status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    rt.live = true;
    targets_.push_back(rt);
    const auto id = rhi::RenderTargetId(targets_.size() - 1);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        destroyRenderTarget(id);
        return glFailure("fbo-mrt: framebuffer '" + desc.label + "' is " + framebufferStatusName(status));
    }
    SYNVIS_TRY(checkErrors("fbo-mrt: creating a render target"));
    return id;
}

void FboMrtDevice::destroyRenderTarget(rhi::RenderTargetId id) {
    if (id == 0 || id >= targets_.size() || !targets_[id].live) return;
    TargetRecord& rt = targets_[id];
    for (rhi::TextureId t : rt.textures) {
        gl_.DeleteTextures(1, &textures_[t].name);
        textures_[t] = {};
    }
    if (rt.depth) gl_.DeleteRenderbuffers(1, &rt.depth);
    if (rt.depth_texture) {
        gl_.DeleteTextures(1, &textures_[rt.depth_texture].name);
        textures_[rt.depth_texture] = {};
    }
    gl_.DeleteFramebuffers(1, &rt.framebuffer);
    rt = {};
}

const FboMrtDevice::TargetRecord* FboMrtDevice::target(rhi::RenderTargetId id) const {
    return (id > 0 && id < targets_.size() && targets_[id].live) ? &targets_[id] : nullptr;
}

rhi::TextureId FboMrtDevice::attachment(rhi::RenderTargetId id, int index) const {
    const TargetRecord* rt = target(id);
    return (rt && index >= 0 && index < int(rt->textures.size())) ? rt->textures[std::size_t(index)] : 0;
}

rhi::TextureId FboMrtDevice::depthAttachment(rhi::RenderTargetId id) const {
    const TargetRecord* rt = target(id);
    return rt ? rt->depth_texture : 0;
}

Result<rhi::ProgramId> FboMrtDevice::createProgram(const rhi::ProgramDesc& desc) {
    SYNVIS_TRY(context_.makeCurrent());
    gl::ProgramSources s{desc.name, gl::glslPreamble(GlslDialect::Glsl330, ShaderStage::Vertex, {}),
                         gl::glslPreamble(GlslDialect::Glsl330, ShaderStage::Fragment, desc.outputs),
                         shaderSource("fullscreen_vertex"), desc.fragment_source, {{"a_corner", 0}}, {}};
    auto program = gl::buildProgram(gl_, s);
    if (!program) return program.error();
    programs_.push_back(*program);
    return rhi::ProgramId(programs_.size() - 1);
}

Status FboMrtDevice::drawFullscreen(rhi::RenderTargetId id, const rhi::FullscreenPassDesc& pass) {
    const TargetRecord* rt = target(id);
    if (!rt || pass.program == 0 || pass.program >= programs_.size())
        return internalError("fbo-mrt: full-screen pass '" + pass.label + "' names no live target/program");
    const GLuint program = programs_[pass.program];
    gl_.BindFramebuffer(GL_FRAMEBUFFER, rt->framebuffer);
    std::vector<GLenum> buffers;
    for (std::size_t i = 0; i < rt->textures.size(); ++i) buffers.push_back(GLenum(GL_COLOR_ATTACHMENT0 + i));
    gl_.DrawBuffers(GLsizei(buffers.size()), buffers.data());
    gl_.Disable(GL_DEPTH_TEST);
    gl_.Disable(GL_BLEND);
    gl_.Disable(GL_SCISSOR_TEST);
    gl_.Viewport(pass.viewport.x, pass.viewport.y, pass.viewport.width, pass.viewport.height);
    gl_.UseProgram(program);
    for (std::size_t unit = 0; unit < pass.textures.size(); ++unit) {
        const rhi::TextureId t = pass.textures[unit].texture;
        if (t == 0 || t >= textures_.size() || !textures_[t].name)
            return internalError("fbo-mrt: pass '" + pass.label + "' binds a dead texture to " +
                                 pass.textures[unit].sampler);
        gl_.ActiveTexture(GLenum(GL_TEXTURE0 + unit));
        gl_.BindTexture(GL_TEXTURE_2D, textures_[t].name);
        gl_.Uniform1i(gl_.GetUniformLocation(program, pass.textures[unit].sampler.c_str()), GLint(unit));
    }
    for (const rhi::Uniform& u : pass.uniforms) gl::setUniform(gl_, program, u);
    gl_.BindVertexArray(fullscreen_vertex_array_);
    gl_.DrawArrays(GL_TRIANGLES, 0, 3);
    gl_.ActiveTexture(GL_TEXTURE0);
    counters_.pixels_touched += pass.viewport.area();
    ++counters_.passes;
    ++counters_.draw_calls;
    return checkErrors(pass.label.c_str());
}

Status FboMrtDevice::readTexture(rhi::TextureId id, rhi::Rect rect, void* dst, std::size_t dst_bytes) {
    if (id == 0 || id >= textures_.size() || !textures_[id].name)
        return internalError("fbo-mrt: read-back of a dead texture");
    const TextureRecord& t = textures_[id];
    SYNVIS_TRY(rhi::checkReadBack("fbo-mrt", rect, t.width, t.height, rhi::bytesPerPixel(t.format), dst_bytes));
    if (rect.empty()) return {};
    const GlFormat f = glFormatOf(t.format);
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, read_framebuffer_);
    const bool depth = t.format == rhi::TextureFormat::Depth24;
    gl_.FramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, depth ? 0 : t.name, 0);
    gl_.FramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth ? t.name : 0, 0);
    gl_.ReadBuffer(depth ? GL_NONE : GL_COLOR_ATTACHMENT0);
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl_.ReadPixels(rect.x, rect.y, rect.width, rect.height, f.format, f.type, dst);
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    counters_.pixels_read_back += rect.area();
    return checkErrors("fbo-mrt: glReadPixels");
}

void FboMrtDevice::finish() { gl_.Finish(); }

Status FboMrtDevice::checkErrors(const char* where) { return gl::errorStatus(gl_, where); }

}  // namespace synvis
