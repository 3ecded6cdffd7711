#include "backends/rtt_copy/rtt_copy_device.hpp"

#include <algorithm>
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

bool contains(const rhi::Rect& outer, const rhi::Rect& inner) {
    return inner.x >= outer.x && inner.y >= outer.y && inner.x + inner.width <= outer.x + outer.width &&
           inner.y + inner.height <= outer.y + outer.height;
}

}  // namespace

std::string rttCopyMissing(const Caps& c) {
    std::string missing;
    const auto need = [&](bool have, const char* what) {
        if (!have) missing += std::string(missing.empty() ? "" : ", ") + what;
    };
    need(c.shaders, "GLSL 1.10");
    need(c.depth_texture, "ARB_depth_texture");
    need(c.default_framebuffer,
         "a drawable (pbuffer, OSMesa buffer or window: context egl-pbuffer, glx, osmesa or glfw)");
    if (missing.empty()) return {};
    return "rtt-copy needs " + missing + "; this context has " + c.versionLine() +
           (c.default_framebuffer ? "" : ", no drawable");
}

Result<std::unique_ptr<rhi::Device>> createRttCopyDevice(Context& context, const Caps& caps) {
    if (std::string why = rttCopyMissing(caps); !why.empty()) return unavailable(why);
    auto device = std::make_unique<RttCopyDevice>(context, caps);
    SYNVIS_TRY(device->init());
    return std::unique_ptr<rhi::Device>(std::move(device));
}

RttCopyDevice::RttCopyDevice(Context& context, const Caps& caps) : context_(context), caps_(caps) {
    // Counts travel through the drawable, which is RGBA8: integer and float count targets cannot
    // exist on this path, so the algorithms pack counts as RGBA8 digits.
    caps_.texture_integer = false;
    caps_.texture_float = false;
    caps_.glsl_330 = false;
    caps_.framebuffer_object = false;
    caps_.max_draw_buffers = 1;
    caps_.max_color_attachments = 1;
}

Status RttCopyDevice::init() {
    SYNVIS_TRY(context_.makeCurrent());
    gl_.load(context_);
    gl::ProgramSources scene{"scene (GLSL 1.10)",
                             gl::glslPreamble(GlslDialect::Glsl110, ShaderStage::Vertex, {}),
                             gl::glslPreamble(GlslDialect::Glsl110, ShaderStage::Fragment, {{"vec4", "o_color"}},
                                              {"SV_SINGLE_OUTPUT"}),
                             shaderSource("scene_vertex"), shaderSource("scene_fragment"),
                             {{"a_position", 0}, {"a_normal", 1}, {"a_uv", 2}}, {}};
    auto program = gl::buildProgram(gl_, scene);
    if (!program) return program.error();
    scene_program_ = *program;
    scene_uniforms_ = gl::SceneShaderUniforms::lookUp(gl_, scene_program_);
    if (caps_.core_profile && gl_.GenVertexArrays) {
        gl_.GenVertexArrays(1, &core_vertex_array_);
        gl_.BindVertexArray(core_vertex_array_);
    }
    const GLfloat corners[] = {-1.0f, -1.0f, 3.0f, -1.0f, -1.0f, 3.0f};
    gl_.GenBuffers(1, &fullscreen_buffer_);
    gl_.BindBuffer(GL_ARRAY_BUFFER, fullscreen_buffer_);
    gl_.BufferData(GL_ARRAY_BUFFER, sizeof(corners), corners, GL_STATIC_DRAW);
    gl_.BindBuffer(GL_ARRAY_BUFFER, 0);
    return checkErrors("rtt-copy: creating the device");
}

RttCopyDevice::~RttCopyDevice() {
    if (!context_.makeCurrent()) return;
    releaseScene();
    for (TextureRecord& t : textures_)
        if (t.name) gl_.DeleteTextures(1, &t.name);
    for (GLuint p : programs_)
        if (p) gl_.DeleteProgram(p);
    if (scene_program_) gl_.DeleteProgram(scene_program_);
    timer_.release(gl_);
    sample_counter_.release(gl_);
    gl_.DeleteBuffers(1, &fullscreen_buffer_);
    if (core_vertex_array_) gl_.DeleteVertexArrays(1, &core_vertex_array_);
}

std::string RttCopyDevice::choices() const {
    return std::string("drawing: into the context's drawable, then glCopyTexSubImage2D into textures") +
           (context_.drawableBindsToTexture() ? " (the drawable could bind as a texture; copies are used)" : "") +
           "; MRT: emulated, one pass per attachment; shaders: GLSL 1.10; read-back: glReadPixels of the drawable";
}

Status RttCopyDevice::ensureDrawable(int width, int height) {
    if (width <= drawable_width_ && height <= drawable_height_) return {};
    const int w = std::max(width, drawable_width_), h = std::max(height, drawable_height_);
    SYNVIS_TRY(context_.resizeDefaultFramebuffer(w, h));
    SYNVIS_TRY(context_.makeCurrent());
    drawable_width_ = w;
    drawable_height_ = h;
    mirror_ = {};
    return checkErrors("rtt-copy: resizing the drawable");
}

void RttCopyDevice::copyDrawableInto(rhi::TextureId texture, const rhi::Rect& region) {
    gl_.BindTexture(GL_TEXTURE_2D, textures_[texture].name);
    // Same place in the texture as in the drawable: texel (x, y) is pixel (x, y).
    gl_.CopyTexSubImage2D(GL_TEXTURE_2D, 0, region.x, region.y, region.x, region.y, region.width, region.height);
    mirror_ = {texture, region};
    ++counters_.texture_copies;
}

Result<rhi::TextureId> RttCopyDevice::createTexture(int width, int height, rhi::TextureFormat format) {
    auto name = gl::createExactTexture(gl_, width, height, format, "rtt-copy");
    if (!name) return name.error();
    textures_.push_back({*name, format, width, height});
    return rhi::TextureId(textures_.size() - 1);
}

Result<rhi::RenderTargetId> RttCopyDevice::createRenderTarget(const rhi::RenderTargetDesc& desc) {
    SYNVIS_TRY(context_.makeCurrent());
    SYNVIS_TRY(checkRenderTargetSize("rtt-copy", desc, caps_));
    TargetRecord rt;
    rt.width = desc.width;
    rt.height = desc.height;
    rt.colors = desc.colors;
    rt.depth = desc.depth;
    rt.live = true;
    for (const rhi::AttachmentDesc& a : desc.colors) {
        if (a.format == rhi::TextureFormat::RGBA32UI)
            return unavailable("rtt-copy: integer attachments cannot be copied from an RGBA8 drawable");
        auto texture = createTexture(desc.width, desc.height, a.format);
        if (!texture) return texture.error();
        rt.textures.push_back(*texture);
    }
    if (desc.depth && desc.depth_texture) {
        auto texture = createTexture(desc.width, desc.height, rhi::TextureFormat::Depth24);
        if (!texture) return texture.error();
        rt.depth_texture = *texture;
    }
    targets_.push_back(std::move(rt));
    SYNVIS_TRY(checkErrors("rtt-copy: creating a render target's textures"));
    return rhi::RenderTargetId(targets_.size() - 1);
}

void RttCopyDevice::destroyRenderTarget(rhi::RenderTargetId id) {
    if (id == 0 || id >= targets_.size() || !targets_[id].live) return;
    std::vector<rhi::TextureId> owned = targets_[id].textures;
    if (targets_[id].depth_texture) owned.push_back(targets_[id].depth_texture);
    for (rhi::TextureId t : owned) {
        gl_.DeleteTextures(1, &textures_[t].name);
        textures_[t] = {};
        if (mirror_.texture == t) mirror_ = {};
    }
    targets_[id] = {};
}

rhi::TextureId RttCopyDevice::attachment(rhi::RenderTargetId id, int index) const {
    if (id == 0 || id >= targets_.size() || !targets_[id].live) return 0;
    const auto& t = targets_[id].textures;
    return (index >= 0 && index < int(t.size())) ? t[std::size_t(index)] : 0;
}

rhi::TextureId RttCopyDevice::depthAttachment(rhi::RenderTargetId id) const {
    if (id == 0 || id >= targets_.size() || !targets_[id].live) return 0;
    return targets_[id].depth_texture;
}

Result<rhi::ProgramId> RttCopyDevice::createProgram(const rhi::ProgramDesc& desc) {
    SYNVIS_TRY(context_.makeCurrent());
    if (desc.outputs.size() > 1)
        return unavailable("rtt-copy: program '" + desc.name + "' writes " + std::to_string(desc.outputs.size()) +
                           " outputs; the drawable has one colour buffer");
    for (const rhi::ShaderOutput& o : desc.outputs)
        if (o.type != "vec4")
            return unavailable("rtt-copy: program '" + desc.name + "' writes " + o.type +
                               "; GLSL 1.10 writes only vec4 colour");
    gl::ProgramSources s{desc.name + " (GLSL 1.10)", gl::glslPreamble(GlslDialect::Glsl110, ShaderStage::Vertex, {}),
                         gl::glslPreamble(GlslDialect::Glsl110, ShaderStage::Fragment, desc.outputs),
                         shaderSource("fullscreen_vertex"), desc.fragment_source, {{"a_corner", 0}}, {}};
    auto program = gl::buildProgram(gl_, s);
    if (!program) return program.error();
    programs_.push_back(*program);
    return rhi::ProgramId(programs_.size() - 1);
}

Status RttCopyDevice::drawFullscreen(rhi::RenderTargetId id, const rhi::FullscreenPassDesc& pass) {
    if (id == 0 || id >= targets_.size() || !targets_[id].live || pass.program == 0 || pass.program >= programs_.size())
        return internalError("rtt-copy: full-screen pass '" + pass.label + "' names no live target/program");
    const TargetRecord& rt = targets_[id];
    if (rt.textures.empty()) return internalError("rtt-copy: full-screen pass '" + pass.label + "' has no output");
    SYNVIS_TRY(ensureDrawable(rt.width, rt.height));
    const GLuint program = programs_[pass.program];
    gl_.Disable(GL_DEPTH_TEST);
    gl_.Disable(GL_BLEND);
    gl_.Disable(GL_SCISSOR_TEST);
    gl_.Viewport(pass.viewport.x, pass.viewport.y, pass.viewport.width, pass.viewport.height);
    gl_.UseProgram(program);
    int sampled_w = 0, sampled_h = 0;
    for (std::size_t unit = 0; unit < pass.textures.size(); ++unit) {
        const rhi::TextureId t = pass.textures[unit].texture;
        if (t == 0 || t >= textures_.size() || !textures_[t].name)
            return internalError("rtt-copy: pass '" + pass.label + "' binds a dead texture to " +
                                 pass.textures[unit].sampler);
        if (unit == 0) sampled_w = textures_[t].width, sampled_h = textures_[t].height;
        if (textures_[t].width != sampled_w || textures_[t].height != sampled_h)
            return internalError("rtt-copy: pass '" + pass.label + "' samples textures of different sizes, "
                                 "which GLSL 1.10's SV_FETCH cannot address");
        gl_.ActiveTexture(GLenum(GL_TEXTURE0 + unit));
        gl_.BindTexture(GL_TEXTURE_2D, textures_[t].name);
        gl_.Uniform1i(gl_.GetUniformLocation(program, pass.textures[unit].sampler.c_str()), GLint(unit));
    }
    gl_.Uniform2f(gl_.GetUniformLocation(program, "sv_texture_size"), float(sampled_w), float(sampled_h));
    for (const rhi::Uniform& u : pass.uniforms) gl::setUniform(gl_, program, u);
    gl_.BindBuffer(GL_ARRAY_BUFFER, fullscreen_buffer_);
    gl_.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    gl_.EnableVertexAttribArray(0);
    gl_.DrawArrays(GL_TRIANGLES, 0, 3);
    gl_.DisableVertexAttribArray(0);
    gl_.BindBuffer(GL_ARRAY_BUFFER, 0);
    gl_.ActiveTexture(GL_TEXTURE0);
    copyDrawableInto(rt.textures[0], pass.viewport);
    counters_.pixels_touched += pass.viewport.area();
    ++counters_.passes;
    ++counters_.draw_calls;
    return checkErrors(pass.label.c_str());
}

Status RttCopyDevice::readTexture(rhi::TextureId id, rhi::Rect rect, void* dst, std::size_t dst_bytes) {
    if (id == 0 || id >= textures_.size() || !textures_[id].name)
        return internalError("rtt-copy: read-back of a dead texture");
    const TextureRecord& t = textures_[id];
    const std::size_t texel = rhi::bytesPerPixel(t.format);
    SYNVIS_TRY(rhi::checkReadBack("rtt-copy", rect, t.width, t.height, texel, dst_bytes));
    if (rect.empty()) return {};
    const GlFormat f = glFormatOf(t.format);
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
    if (mirror_.texture == id && contains(mirror_.region, rect)) {
        // The drawable still shows what was just copied: read the few pixels from there.
        gl_.ReadPixels(rect.x, rect.y, rect.width, rect.height, f.format, f.type, dst);
        counters_.pixels_read_back += rect.area();
        return checkErrors("rtt-copy: glReadPixels");
    }
    // Without FBOs a texture is read whole; then the rectangle is cut out.
    std::vector<std::uint8_t> whole(std::size_t(t.width) * std::size_t(t.height) * texel);
    gl_.BindTexture(GL_TEXTURE_2D, t.name);
    gl_.GetTexImage(GL_TEXTURE_2D, 0, f.format, f.type, whole.data());
    auto* out = static_cast<std::uint8_t*>(dst);
    const std::size_t row = std::size_t(rect.width) * texel;
    for (int y = 0; y < rect.height; ++y)
        std::memcpy(out + std::size_t(y) * row,
                    &whole[(std::size_t(rect.y + y) * std::size_t(t.width) + std::size_t(rect.x)) * texel], row);
    counters_.pixels_read_back += (long long)t.width * t.height;
    return checkErrors("rtt-copy: glGetTexImage");
}

void RttCopyDevice::finish() { gl_.Finish(); }

Status RttCopyDevice::checkErrors(const char* where) { return gl::errorStatus(gl_, where); }

}  // namespace synvis
