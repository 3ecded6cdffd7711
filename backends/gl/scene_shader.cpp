#include "backends/gl/scene_shader.hpp"

#include <glm/gtc/type_ptr.hpp>

#include "backends/gl/gl_formats.hpp"
#include "core/query/shadow_projection.hpp"

namespace synvis::gl {

SceneShaderUniforms SceneShaderUniforms::lookUp(const Functions& gl, GLuint program) {
    const auto loc = [&](const char* n) { return gl.GetUniformLocation(program, n); };
    return {loc("u_mvp"),         loc("u_eye_model"),       loc("u_normal_matrix"), loc("u_color"),
            loc("u_has_texture"), loc("u_texture"),     loc("u_ambient"),       loc("u_light_count"),
            loc("u_to_light"),    loc("u_light_color"), loc("u_fog_color"),
            loc("u_fog_density"), loc("u_id_color"),    loc("u_alpha_cutoff"),  loc("u_write_id"),
            loc("u_shadow_light"), loc("u_shadow_lookup"), loc("u_receives_shadow"), loc("u_shadow_map")};
}

void setPassUniforms(const Functions& gl, const SceneShaderUniforms& u, const Lighting& lighting,
                     const rhi::ScenePassDesc& pass, GLuint shadow_texture) {
    gl.Uniform3fv(u.ambient, 1, glm::value_ptr(lighting.ambient));
    gl.Uniform1i(u.light_count, lighting.directional_count);
    gl.Uniform3fv(u.to_light, kMaxDirectionalLights, glm::value_ptr(lighting.to_light[0]));
    gl.Uniform3fv(u.light_color, kMaxDirectionalLights, glm::value_ptr(lighting.color[0]));
    gl.Uniform3fv(u.fog_color, 1, glm::value_ptr(lighting.fog_color));
    gl.Uniform1f(u.fog_density, pass.fog ? lighting.fog_density : 0.0f);
    gl.Uniform1i(u.shadow_light, shadow_texture ? lighting.shadow_light : -1);
    // Always its own unit: two sampler types on one unit is an error at draw time.
    gl.Uniform1i(u.shadow_map, kShadowMapUnit);
    gl.ActiveTexture(GL_TEXTURE0 + kShadowMapUnit);
    gl.BindTexture(GL_TEXTURE_2D, shadow_texture);
    gl.Uniform1i(u.texture, 0);
    gl.ActiveTexture(GL_TEXTURE0);
}

void setObjectUniforms(const Functions& gl, const SceneShaderUniforms& u, const Scene& scene,
                       const rhi::ObjectDraw& draw, const std::vector<GLuint>& scene_textures, bool shadowed) {
    const Object& object = scene.objects[std::size_t(draw.object)];
    const Material& material = scene.materials[std::size_t(object.material)];
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(draw.eye_model)));
    gl.UniformMatrix4fv(u.mvp, 1, GL_FALSE, glm::value_ptr(draw.mvp));
    gl.UniformMatrix4fv(u.eye_model, 1, GL_FALSE, glm::value_ptr(draw.eye_model));
    gl.UniformMatrix3fv(u.normal_matrix, 1, GL_FALSE, glm::value_ptr(normal_matrix));
    gl.Uniform4f(u.color, material.color.r, material.color.g, material.color.b, material.alpha);
    gl.Uniform1i(u.has_texture, material.texture >= 0 ? 1 : 0);
    gl.Uniform1f(u.alpha_cutoff, material.alpha_cutoff);
    if (material.texture >= 0) gl.BindTexture(GL_TEXTURE_2D, scene_textures[std::size_t(material.texture)]);
    const glm::vec4 id_color = idColor(draw.id);
    gl.Uniform4f(u.id_color, id_color.r, id_color.g, id_color.b, id_color.a);
    gl.UniformMatrix4fv(u.shadow_lookup, 1, GL_FALSE, glm::value_ptr(draw.shadow_lookup));
    gl.Uniform1i(u.receives_shadow, shadowed && material.alpha >= 1.0f ? 1 : 0);
}

Result<GLuint> createShadowMapTexture(const Functions& gl, int size, const char* device) {
    auto name = createExactTexture(gl, size, size, rhi::TextureFormat::Depth24, device);
    if (!name) return name.error();
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    // Beyond the map nothing casts: the border is the far plane, so the comparison says lit.
    const GLfloat far_plane[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    gl.TexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, far_plane);
    if (std::string e = drainErrors(gl); !e.empty()) {
        gl.DeleteTextures(1, &*name);
        return glFailure(std::string(device) + ": setting up a " + std::to_string(size) + "x" + std::to_string(size) +
                         " shadow-map depth texture failed: " + e);
    }
    return *name;
}

void applyDrawOverrides(const Functions& gl, const rhi::ObjectDraw& draw) {
    if (draw.scissor) {
        gl.Enable(GL_SCISSOR_TEST);
        gl.Scissor(draw.scissor->x, draw.scissor->y, draw.scissor->width, draw.scissor->height);
    }
    if (draw.viewport) gl.Viewport(draw.viewport->x, draw.viewport->y, draw.viewport->width, draw.viewport->height);
}

void scissorTo(const Functions& gl, const std::optional<rhi::Rect>& scissor) {
    if (scissor) {
        gl.Enable(GL_SCISSOR_TEST);
        gl.Scissor(scissor->x, scissor->y, scissor->width, scissor->height);
    } else {
        gl.Disable(GL_SCISSOR_TEST);
    }
}

void beginShadowMapPass(const Functions& gl, const rhi::ShadowMapPassDesc& pass) {
    gl.Viewport(0, 0, pass.size, pass.size);
    scissorTo(gl, pass.scissor);
    gl.Disable(GL_BLEND);
    gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_TRUE);
    gl.ClearDepth(1.0);
    gl.Clear(GL_DEPTH_BUFFER_BIT);
    gl.Enable(GL_POLYGON_OFFSET_FILL);
    gl.PolygonOffset(kShadowSlopeOffset, kShadowUnitsOffset);
}

void endShadowMapPass(const Functions& gl) {
    gl.Disable(GL_POLYGON_OFFSET_FILL);
    gl.Disable(GL_SCISSOR_TEST);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

std::vector<GLuint> uploadSceneTextures(const Functions& gl, const Scene& scene) {
    std::vector<GLuint> textures;
    for (const Image& image : scene.images) {
        GLuint t = 0;
        gl.GenTextures(1, &t);
        gl.BindTexture(GL_TEXTURE_2D, t);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
        gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
        const std::vector<std::uint8_t> rows = image.bottomUpRows();
        gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                      rows.data());
        textures.push_back(t);
    }
    return textures;
}

}  // namespace synvis::gl
