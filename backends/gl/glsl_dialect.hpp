// One set of shader sources, two GLSL dialects: 3.30 core (fbo-mrt) and 1.10 (rtt-copy, GL 2.x),
// plus 4.30 core for compute shaders (fbo-mrt's compute reduction; the Compute stage only).
// Sources in shaders/ carry no #version line and use these macros where the dialects differ:
//   SV_ATTRIBUTE, SV_VARYING, SV_INVARIANT_POSITION  in / attribute, out / varying, invariance
//   SV_TEXTURE(s, uv)                                texture / texture2D
//   SV_FETCH(s, ivec2 p)                             texelFetch; in 1.10 a NEAREST lookup at the texel
//                                                    centre, using uniform vec2 sv_texture_size
//   SV_ROUND(x)                                      floor(x + 0.5) (round() is GLSL 1.30)
// Fragment outputs are declared by the preamble from the program's output list.
#pragma once
#include <string>
#include <vector>

#include "core/rhi/rhi.hpp"

namespace synvis::gl {

enum class GlslDialect { Glsl110, Glsl330, Glsl430 };
enum class ShaderStage { Vertex, Fragment, Compute };

std::string glslPreamble(GlslDialect dialect, ShaderStage stage, const std::vector<rhi::ShaderOutput>& outputs,
                         const std::vector<std::string>& defines = {});

const char* dialectName(GlslDialect dialect);  // "GLSL 1.10"

}  // namespace synvis::gl
