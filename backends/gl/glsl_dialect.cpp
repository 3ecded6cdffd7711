#include "backends/gl/glsl_dialect.hpp"

namespace synvis::gl {

const char* dialectName(GlslDialect d) {
    switch (d) {
        case GlslDialect::Glsl110: return "GLSL 1.10";
        case GlslDialect::Glsl330: return "GLSL 3.30";
        case GlslDialect::Glsl430: return "GLSL 4.30";
    }
    return "?";
}

std::string glslPreamble(GlslDialect dialect, ShaderStage stage, const std::vector<rhi::ShaderOutput>& outputs,
                         const std::vector<std::string>& defines) {
    if (stage == ShaderStage::Compute || dialect == GlslDialect::Glsl430) {
        // Compute has no implicit derivatives: SV_TEXTURE samples level 0 explicitly.
        std::string p = "#version 430 core\n";
        for (const std::string& d : defines) p += "#define " + d + "\n";
        return p + "#define SV_ROUND(x) floor((x) + 0.5)\n#define SV_TEXTURE(s, uv) textureLod(s, uv, 0.0)\n"
                   "#define SV_FETCH(s, p) texelFetch(s, p, 0)\n";
    }
    const bool modern = dialect == GlslDialect::Glsl330;
    const bool vertex = stage == ShaderStage::Vertex;
    std::string p = modern ? "#version 330 core\n" : "#version 110\n";
    for (const std::string& d : defines) p += "#define " + d + "\n";
    p += "#define SV_ROUND(x) floor((x) + 0.5)\n";
    if (vertex) {
        // Centroid: a multisampled pixel that a triangle covers only in part is shaded at a sample
        // the triangle covers, never extrapolated past its edge (where a shadow-map lookup could
        // leave the region that was drawn). Without multisampling the centroid is the pixel centre.
        p += modern ? "#define SV_ATTRIBUTE in\n#define SV_VARYING centroid out\n#define SV_INVARIANT_POSITION invariant gl_Position;\n"
                    : "#define SV_ATTRIBUTE attribute\n#define SV_VARYING varying\n#define SV_INVARIANT_POSITION\n";
        return p;
    }
    if (modern) {
        p += "#define SV_VARYING centroid in\n#define SV_TEXTURE(s, uv) texture(s, uv)\n"
             "#define SV_FETCH(s, p) texelFetch(s, p, 0)\n"
             "#define SV_SHADOW_PROJ(s, c) textureProj(s, c)\n";
        for (std::size_t i = 0; i < outputs.size(); ++i)
            p += "layout(location = " + std::to_string(i) + ") out " + outputs[i].type + " " + outputs[i].name + ";\n";
    } else {
        // Every texture a 1.10 pass samples has the frame's size, so one uniform serves all.
        p += "#define SV_VARYING varying\n#define SV_TEXTURE(s, uv) texture2D(s, uv)\n"
             "uniform vec2 sv_texture_size;\n"
             "#define SV_FETCH(s, p) texture2D(s, (vec2(p) + 0.5) / sv_texture_size)\n"
             "#define SV_SHADOW_PROJ(s, c) shadow2DProj(s, c).r\n";
        for (std::size_t i = 0; i < outputs.size(); ++i)
            p += "#define " + outputs[i].name + " gl_FragData[" + std::to_string(i) + "]\n";
    }
    return p;
}

}  // namespace synvis::gl
