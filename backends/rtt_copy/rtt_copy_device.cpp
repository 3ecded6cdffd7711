#include "backends/rtt_copy/rtt_copy_device.hpp"

#include <algorithm>
#include <vector>

#include "backends/gl/gl_formats.hpp"
#include "backends/gl/missing_list.hpp"
#include "backends/gl/pixel_rows.hpp"

namespace synvis {
namespace {

bool contains(const rhi::Rect& outer, const rhi::Rect& inner) {
    return inner.x >= outer.x && inner.y >= outer.y && inner.x + inner.width <= outer.x + outer.width &&
           inner.y + inner.height <= outer.y + outer.height;
}

// Counts travel through the drawable, which is RGBA8: integer and float count targets cannot exist
// on this path, so the compare packs counts as RGBA8 digits; its GPU steps are copy-reduce's.
rhi::DeviceDeclaration rttCopyDeclaration() {
    rhi::DeviceDeclaration d;
    d.targets = rhi::TargetStorage::DrawableCopies;
    d.reductions = {Reduction::Kind::CopyReduce, Reduction::Kind::Occlusion, Reduction::Kind::Cpu};
    d.count_encodings = {CountEncoding::Rgba8Digits};
    d.needs_drawable = true;
    d.mrt = rhi::MrtSupport::Emulated;
    return d;
}

}  // namespace

std::string RttCopyDevice::missing(const Caps& c) {
    gl::MissingList lacks;
    lacks.need(c.shaders, "GLSL 1.10");
    lacks.need(c.depth_texture, "ARB_depth_texture");
    lacks.need(c.default_framebuffer,
              "a drawable (pbuffer, OSMesa buffer or window: context egl-pbuffer, glx, osmesa or glfw)");
    if (lacks.empty()) return {};
    return "rtt-copy needs " + lacks.text() + "; this context has " + c.versionLine() +
           (c.default_framebuffer ? "" : ", no drawable");
}

RttCopyDevice::RttCopyDevice(Context& context, const Caps& caps)
    : DeviceBase("rtt-copy", context, caps, rttCopyDeclaration(), gl::MeshStorage::VertexBuffers) {}

Status RttCopyDevice::init() {
    SYNVIS_TRY(loadFunctions());
    SYNVIS_TRY(buildSceneProgram("scene (GLSL 1.10)", gl::GlslDialect::Glsl110, {{"vec4", "o_color"}},
                                 {"SV_SINGLE_OUTPUT"}));
    fullscreen_.create(gl_, false);  // GL 2.x: no vertex array of its own
    choices_ = std::string("drawing: into the context's drawable, then glCopyTexSubImage2D into textures") +
               (context_.drawableBindsToTexture() ? " (the drawable could bind as a texture; copies are used)" : "") +
               "; MRT: emulated, one pass per attachment; shaders: GLSL 1.10; read-back: glReadPixels of the drawable";
    return checkErrors("rtt-copy: creating the device");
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

void RttCopyDevice::copyDrawableInto(rhi::TextureId texture_id, const rhi::Rect& region) {
    gl_.BindTexture(GL_TEXTURE_2D, texture(texture_id)->name);
    // Same place in the texture as in the drawable: texel (x, y) is pixel (x, y).
    gl_.CopyTexSubImage2D(GL_TEXTURE_2D, 0, region.x, region.y, region.x, region.y, region.width, region.height);
    mirror_ = {texture_id, region};
    ++counters_.texture_copies;
}

Result<rhi::RenderTargetId> RttCopyDevice::createRenderTarget(const rhi::RenderTargetDesc& desc) {
    SYNVIS_TRY(context_.makeCurrent());
    for (const rhi::AttachmentDesc& a : desc.colors)
        if (a.format == rhi::TextureFormat::RGBA32UI)
            return unavailable("rtt-copy: integer attachments cannot be copied from an RGBA8 drawable");
    auto id = keepRenderTarget(desc, [&](int w, int h, rhi::TextureFormat f) { return createTexture(w, h, f); });
    if (!id) return id.error();
    SYNVIS_TRY(checkErrors("rtt-copy: creating a render target's textures"));
    return *id;
}

Result<rhi::ProgramId> RttCopyDevice::createProgram(const rhi::ProgramDesc& desc) {
    if (desc.outputs.size() > 1)
        return unavailable("rtt-copy: program '" + desc.name + "' writes " + std::to_string(desc.outputs.size()) +
                           " outputs; the drawable has one colour buffer");
    for (const rhi::ShaderOutput& o : desc.outputs)
        if (o.type != "vec4")
            return unavailable("rtt-copy: program '" + desc.name + "' writes " + o.type +
                               "; GLSL 1.10 writes only vec4 colour");
    return buildFullscreenProgram(desc, gl::GlslDialect::Glsl110, desc.name + " (GLSL 1.10)");
}

Status RttCopyDevice::drawFullscreen(rhi::RenderTargetId id, const rhi::FullscreenPassDesc& pass) {
    const gl::TargetRecord* rt = target(id);
    if (!rt) return internalError("rtt-copy: full-screen pass '" + pass.label + "' names no live target");
    if (rt->textures.empty()) return internalError("rtt-copy: full-screen pass '" + pass.label + "' has no output");
    SYNVIS_TRY(ensureDrawable(rt->width, rt->height));
    auto program = beginFullscreenPass(pass);
    if (!program) return program.error();
    // GLSL 1.10's SV_FETCH addresses texels through one size for every sampler.
    int sampled_w = 0, sampled_h = 0;
    for (std::size_t unit = 0; unit < pass.textures.size(); ++unit) {
        const gl::TextureRecord& t = *texture(pass.textures[unit].texture);
        if (unit == 0) sampled_w = t.width, sampled_h = t.height;
        if (t.width != sampled_w || t.height != sampled_h)
            return internalError("rtt-copy: pass '" + pass.label + "' samples textures of different sizes, "
                                 "which GLSL 1.10's SV_FETCH cannot address");
    }
    gl_.Uniform2f(gl_.GetUniformLocation(*program, "sv_texture_size"), float(sampled_w), float(sampled_h));
    fullscreen_.draw(gl_);
    copyDrawableInto(rt->textures[0], pass.viewport);
    return endFullscreenPass(pass);
}

Status RttCopyDevice::readTexture(rhi::TextureId id, rhi::Rect rect, void* dst, std::size_t dst_bytes) {
    auto found = textureToRead(id, rect, dst_bytes);
    if (!found) return found.error();
    const gl::TextureRecord& t = **found;
    if (rect.empty()) return {};
    const gl::GlFormat f = gl::glFormatOf(t.format);
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
    if (mirror_.texture == id && contains(mirror_.region, rect)) {
        // The drawable still shows what was just copied: read the few pixels from there.
        gl_.ReadPixels(rect.x, rect.y, rect.width, rect.height, f.format, f.type, dst);
        counters_.pixels_read_back += rect.area();
        return checkErrors("rtt-copy: glReadPixels");
    }
    // Without FBOs a texture is read whole; then the rectangle is cut out.
    const std::size_t texel = rhi::bytesPerPixel(t.format);
    std::vector<std::uint8_t> whole(std::size_t(t.width) * std::size_t(t.height) * texel);
    gl_.BindTexture(GL_TEXTURE_2D, t.name);
    gl_.GetTexImage(GL_TEXTURE_2D, 0, f.format, f.type, whole.data());
    gl::copyRectOut(whole.data(), t.width, rect, texel, static_cast<std::uint8_t*>(dst));
    counters_.pixels_read_back += (long long)t.width * t.height;
    return checkErrors("rtt-copy: glGetTexImage");
}

}  // namespace synvis
