// fbo-mrt's read-backs (through a read framebuffer, and pixel buffer objects for deferred ones),
// occlusion queries answered at the end of a frame, and mip levels (generated and read) for the
// mipmap reduction.
#include "backends/fbo_mrt/fbo_mrt_device.hpp"

#include <algorithm>

#include "backends/gl/gl_formats.hpp"

namespace synvis {

Result<rhi::SampleQueryId> FboMrtDevice::beginCountSamples(rhi::RenderTargetId target,
                                                           const rhi::FullscreenPassDesc& pass) {
    return sample_queries_.begin(gl_, caps_.occlusion_query, name(), [&] { return drawFullscreen(target, pass); });
}

Result<std::uint64_t> FboMrtDevice::sampleCount(rhi::SampleQueryId query) {
    return sample_queries_.answer(gl_, caps_.timer_query, name(), query);
}

Status FboMrtDevice::generateMipmaps(rhi::TextureId id) {
    gl::TextureRecord* t = texture(id);
    if (!t) return internalError("fbo-mrt: generateMipmaps of a dead texture");
    if (!gl_.GenerateMipmap) return unavailable("fbo-mrt: this context has no glGenerateMipmap (GL 3.0)");
    gl_.BindTexture(GL_TEXTURE_2D, t->name);
    if (!t->mip_levels) {
        // Every level is allocated before the first glGenerateMipmap: where the driver allocates
        // them itself it may move the texture to new storage, and Mesa's llvmpipe then keeps
        // rendering into the old one through the framebuffer it is attached to (later compares
        // would not reach the mipmaps). The attachment is renewed for the same reason.
        const gl::GlFormat f = gl::glFormatOf(t->format);
        for (int level = 1; (t->width >> level) > 0 || (t->height >> level) > 0; ++level)
            gl_.TexImage2D(GL_TEXTURE_2D, level, f.internal, std::max(1, t->width >> level),
                           std::max(1, t->height >> level), 0, f.format, f.type, nullptr);
        for (const gl::TargetRecord& rt : targets_)
            for (std::size_t i = 0; rt.live && i < rt.textures.size(); ++i)
                if (rt.textures[i] == id) {
                    gl_.BindFramebuffer(GL_FRAMEBUFFER, rt.framebuffer);
                    gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GLenum(GL_COLOR_ATTACHMENT0 + i), GL_TEXTURE_2D, 0, 0);
                    gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GLenum(GL_COLOR_ATTACHMENT0 + i), GL_TEXTURE_2D, t->name, 0);
                    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
                }
        t->mip_levels = true;
    }
    gl_.GenerateMipmap(GL_TEXTURE_2D);
    gl_.BindTexture(GL_TEXTURE_2D, 0);
    ++counters_.passes;
    counters_.pixels_touched += (long long)t->width * t->height / 3;  // 1/4 + 1/16 + ...
    return checkErrors("fbo-mrt: glGenerateMipmap");
}

Result<rhi::Rect> FboMrtDevice::bindForReading(rhi::TextureId id, int level, const char* what) {
    const gl::TextureRecord* t = texture(id);
    if (!t) return internalError(std::string("fbo-mrt: ") + what + " of a dead texture");
    if (level < 0 || (level > 0 && (t->width >> level) == 0 && (t->height >> level) == 0))
        return internalError(std::string("fbo-mrt: ") + what + " of mip level " + std::to_string(level) +
                             ", which a " + std::to_string(t->width) + "x" + std::to_string(t->height) +
                             " texture does not have");
    const bool depth = rhi::isDepthFormat(t->format);
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, read_framebuffer_);
    gl_.FramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, depth ? 0 : t->name, level);
    gl_.FramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth ? t->name : 0, level);
    gl_.ReadBuffer(depth ? GL_NONE : GL_COLOR_ATTACHMENT0);
    return rhi::Rect{0, 0, std::max(1, t->width >> level), std::max(1, t->height >> level)};
}

Status FboMrtDevice::readTexture(rhi::TextureId id, rhi::Rect rect, void* dst, std::size_t dst_bytes) {
    return readTextureLevel(id, 0, rect, dst, dst_bytes);
}

Status FboMrtDevice::readTextureLevel(rhi::TextureId id, int level, rhi::Rect rect, void* dst, std::size_t dst_bytes) {
    auto size = bindForReading(id, level, "read-back");
    if (!size) return size.error();
    const rhi::TextureFormat format = texture(id)->format;
    const Status fits = rhi::checkReadBack("fbo-mrt", rect, size->width, size->height, rhi::bytesPerPixel(format), dst_bytes);
    if (fits && !rect.empty()) {
        const gl::GlFormat f = gl::glFormatOf(format);
        gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
        gl_.ReadPixels(rect.x, rect.y, rect.width, rect.height, f.format, f.type, dst);
    }
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    SYNVIS_TRY(fits);
    counters_.pixels_read_back += rect.area();
    return checkErrors(level == 0 ? "fbo-mrt: glReadPixels" : "fbo-mrt: glReadPixels of a mip level");
}

Result<rhi::ReadBackId> FboMrtDevice::beginReadTexture(rhi::TextureId id, int level, rhi::Rect rect,
                                                       rhi::TextureFormat format) {
    auto size = bindForReading(id, level, "read-back");
    if (!size) return size.error();
    if (texture(id)->format != format)
        return internalError("fbo-mrt: read-back asked for another format than the texture's");
    const std::size_t texel = rhi::bytesPerPixel(format);
    SYNVIS_TRY(rhi::checkReadBack("fbo-mrt", rect, size->width, size->height, texel, std::size_t(rect.area()) * texel));
    const gl::GlFormat f = gl::glFormatOf(format);
    auto read = pixel_reads_.begin(gl_, caps_.pixel_buffer_object, name(), rect.x, rect.y, rect.width, rect.height,
                                   f.format, f.type, std::size_t(rect.area()) * texel);
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    if (!read) return read.error();
    counters_.pixels_read_back += rect.area();
    return rhi::ReadBackId(*read);
}

Status FboMrtDevice::takeReadBack(rhi::ReadBackId read,
                                  const std::function<void(const std::uint8_t*, std::size_t)>& use) {
    return pixel_reads_.take(gl_, name(), read, use);
}

}  // namespace synvis
