#include "backends/gl/glsl_dialect.hpp"

namespace synvis::gl {

const char* dialectName(GlslDialect d) { return d == GlslDialect::Glsl110 ? "GLSL 1.10" : "GLSL 3.30"; }

std::string glslPreamble(GlslDialect dialect, ShaderStage stage, const std::vector<rhi::ShaderOutput>& outputs,
                         const std::vector<std::string>& defines) {
    const bool modern = dialect == GlslDialect::Glsl330;
    const bool vertex = stage == ShaderStage::Vertex;
    std::string p = modern ? "#version 330 core\n" : "#version 110\n";
    for (const std::string& d : defines) p += "#define " + d + "\n";
    p += "#define SV_ROUND(x) floor((x) + 0.5)\n";
    if (vertex) {
        p += modern ? "#define SV_ATTRIBUTE in\n#define SV_VARYING out\n#define SV_INVARIANT_POSITION invariant gl_Position;\n"
                    : "#define SV_ATTRIBUTE attribute\n#define SV_VARYING varying\n#define SV_INVARIANT_POSITION\n";
        return p;
    }
    if (modern) {
        p += "#define SV_VARYING in\n#define SV_TEXTURE(s, uv) texture(s, uv)\n"
             "#define SV_FETCH(s, p) texelFetch(s, p, 0)\n";
        for (std::size_t i = 0; i < outputs.size(); ++i)
            p += "layout(location = " + std::to_string(i) + ") out " + outputs[i].type + " " + outputs[i].name + ";\n";
    } else {
        // Every texture a 1.10 pass samples has the frame's size, so one uniform serves all.
        p += "#define SV_VARYING varying\n#define SV_TEXTURE(s, uv) texture2D(s, uv)\n"
             "uniform vec2 sv_texture_size;\n"
             "#define SV_FETCH(s, p) texture2D(s, (vec2(p) + 0.5) / sv_texture_size)\n";
        for (std::size_t i = 0; i < outputs.size(); ++i)
            p += "#define " + outputs[i].name + " gl_FragData[" + std::to_string(i) + "]\n";
    }
    return p;
}

}  // namespace synvis::gl
