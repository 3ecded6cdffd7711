#include "backends/gl/gl_formats.hpp"

namespace synvis::gl {

GlFormat glFormatOf(rhi::TextureFormat f) {
    switch (f) {
        case rhi::TextureFormat::RGBA8: return {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE};
        case rhi::TextureFormat::RGBA32UI: return {GL_RGBA32UI, GL_RGBA_INTEGER, GL_UNSIGNED_INT};
        case rhi::TextureFormat::RGBA32F: return {GL_RGBA32F, GL_RGBA, GL_FLOAT};  // = GL_RGBA32F_ARB
        case rhi::TextureFormat::Depth24: return {GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT};
    }
    return {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE};
}

}  // namespace synvis::gl
