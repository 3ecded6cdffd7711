// What the shader back ends share about drawing a scene with shaders/scene_*.glsl: its uniforms,
// set per pass and per object, the scene's textures and the shadow-map pass (meshes: mesh_buffers.hpp).
#pragma once
#include <optional>
#include <vector>

#include <synvis/scene.hpp>

#include "backends/gl/gl_functions.hpp"
#include "core/query/lighting.hpp"
#include "core/rhi/rhi.hpp"

namespace synvis::gl {

struct SceneShaderUniforms {
    GLint mvp, eye_model, normal_matrix, color, has_texture, texture, ambient, light_count, to_light, light_color,
        fog_color, fog_density, id_color, alpha_cutoff, write_id, shadow_light, shadow_lookup,
        receives_shadow, shadow_map;

    static SceneShaderUniforms lookUp(const Functions& gl, GLuint program);
};

// The texture unit a scene pass's shadow map is bound to; material textures use unit 0.
constexpr int kShadowMapUnit = 1;

// Lights and fog (none for a target alone); the material texture goes to unit 0, the shadow
// map (`shadow_texture`, 0 when the pass has none) to kShadowMapUnit.
void setPassUniforms(const Functions& gl, const SceneShaderUniforms& u, const Lighting& lighting,
                     const rhi::ScenePassDesc& pass, GLuint shadow_texture);

// Matrices, material and ID of one draw; binds the material's texture. `shadowed`: the pass has a
// shadow map (opaque materials receive its shadows, translucent ones do not).
void setObjectUniforms(const Functions& gl, const SceneShaderUniforms& u, const Scene& scene,
                       const rhi::ObjectDraw& draw, const std::vector<GLuint>& scene_textures, bool shadowed);

// A square depth texture that compares on lookup (LEQUAL, nearest) and is lit beyond its edges.
Result<GLuint> createShadowMapTexture(const Functions& gl, int size, const char* device);

// The scissor test on, limited to `scissor`, or off where there is none.
// A draw's own scissor and viewport (ObjectDraw::scissor, ::viewport), where it carries them.
void applyDrawOverrides(const Functions& gl, const rhi::ObjectDraw& draw);

void scissorTo(const Functions& gl, const std::optional<rhi::Rect>& scissor);

// Depth-only drawing state of a shadow-map pass (colour writes off, slope-scaled offset), and back.
void beginShadowMapPass(const Functions& gl, const rhi::ShadowMapPassDesc& pass);
void endShadowMapPass(const Functions& gl);

// The scene's images as RGBA8 textures (linear, repeating, rows bottom-up as OBJ's v expects).
std::vector<GLuint> uploadSceneTextures(const Functions& gl, const Scene& scene);

}  // namespace synvis::gl
