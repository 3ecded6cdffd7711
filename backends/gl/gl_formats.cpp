#include "backends/gl/gl_formats.hpp"

namespace synvis::gl {

GlFormat glFormatOf(rhi::TextureFormat f) {
    switch (f) {
        case rhi::TextureFormat::RGBA8: return {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE};
        case rhi::TextureFormat::RGBA32UI: return {GL_RGBA32UI, GL_RGBA_INTEGER, GL_UNSIGNED_INT};
        case rhi::TextureFormat::RGBA32F: return {GL_RGBA32F, GL_RGBA, GL_FLOAT};  // = GL_RGBA32F_ARB
        case rhi::TextureFormat::Depth24: return {GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT};
        case rhi::TextureFormat::DepthFloat32: return {GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT};
    }
    return {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE};
}

Result<GLuint> createExactTexture(const Functions& gl, int width, int height, rhi::TextureFormat format,
                                  const char* device) {
    const GlFormat f = glFormatOf(format);
    GLuint name = 0;
    gl.GenTextures(1, &name);
    gl.BindTexture(GL_TEXTURE_2D, name);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl.TexImage2D(GL_TEXTURE_2D, 0, f.internal, width, height, 0, f.format, f.type, nullptr);
    if (std::string e = drainErrors(gl); !e.empty()) {
        gl.DeleteTextures(1, &name);
        return glFailure(std::string(device) + ": creating a " + std::to_string(width) + "x" +
                         std::to_string(height) + " texture failed: " + e + " (too large for this driver's memory?)");
    }
    return name;
}

}  // namespace synvis::gl
