// The GL formats behind each RHI texture format, shared by the GL back ends.
#pragma once
#include "backends/gl/gl_functions.hpp"
#include "core/rhi.hpp"

namespace synvis::gl {

struct GlFormat {
    GLint internal;
    GLenum format, type;
};

// RGBA32UI maps to integer formats, which only GL 3.0 back ends may ask for.
GlFormat glFormatOf(rhi::TextureFormat format);

}  // namespace synvis::gl
