// GLSL sources from shaders/, embedded at build time (cmake/embed_shaders.cmake).
#pragma once

namespace synvis {

// The source of shaders/<name>.glsl, or nullptr when there is no such file.
const char* shaderSource(const char* name);

}  // namespace synvis
