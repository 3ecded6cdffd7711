// The GL formats behind each RHI texture format, and the textures passes read, for the GL back ends.
#pragma once
#include <synvis/status.hpp>

#include "backends/gl/gl_functions.hpp"
#include "core/rhi/rhi.hpp"

namespace synvis::gl {

struct GlFormat {
    GLint internal;
    GLenum format, type;
};

// RGBA32UI maps to integer formats, which only GL 3.0 back ends may ask for.
GlFormat glFormatOf(rhi::TextureFormat format);

// A texture every lookup of which reads one exact texel: NEAREST, no mipmaps, clamped. `device`
// names the back end in the error (GL's own error, e.g. out of memory for a huge size).
Result<GLuint> createExactTexture(const Functions& gl, int width, int height, rhi::TextureFormat format,
                                  const char* device);

}  // namespace synvis::gl
