// Whole-scene and target-only passes share this exact vertex code, so a target's pixels and
// depths agree bit for bit between the two renders. Lighting is per vertex (Gouraud), as in
// fixed-function GL and the CPU model of core/query/lighting.cpp: Lambert from ambient and directional
// lights with the normal turned toward the eye (two-sided surfaces), then exponential fog. The
// shadowing light's term is kept apart, for the fragment's shadow-map lookup to gate.
SV_ATTRIBUTE vec3 a_position;
SV_ATTRIBUTE vec3 a_normal;
SV_ATTRIBUTE vec2 a_uv;

uniform mat4 u_mvp;            // proj * view * model, rounded once on the CPU
uniform mat4 u_eye_model;      // the model with the eye at the origin (no world position in float)
uniform mat3 u_normal_matrix;  // inverse transpose of the model's upper 3x3
uniform vec3 u_ambient;
uniform int u_light_count;
uniform vec3 u_to_light[4];    // unit vectors toward each directional light
uniform vec3 u_light_color[4];
uniform float u_fog_density;
uniform int u_shadow_light;    // index of the light a shadow map gates; -1: none
uniform mat4 u_shadow_lookup;  // the shadow map's texture space from the object

SV_VARYING vec3 v_light;       // what multiplies the material colour, in shadow or not
SV_VARYING vec3 v_shadowed_light;  // ... and what is added where the shadow map says lit
SV_VARYING vec4 v_shadow_coord;
SV_VARYING float v_fog;        // 1: no fog, 0: all fog
SV_VARYING vec2 v_uv;

SV_INVARIANT_POSITION

void main() {
    gl_Position = u_mvp * vec4(a_position, 1.0);
    vec3 to_eye = -(u_eye_model * vec4(a_position, 1.0)).xyz;
    vec3 n = u_normal_matrix * a_normal;
    n = dot(n, n) > 0.0 ? normalize(n) : vec3(0.0, 0.0, 1.0);
    if (dot(n, to_eye) < 0.0) n = -n;
    vec3 light = u_ambient;
    vec3 shadowed = vec3(0.0);
    for (int i = 0; i < 4; ++i) {
        if (i >= u_light_count) break;
        vec3 term = u_light_color[i] * max(dot(n, u_to_light[i]), 0.0);
        if (i == u_shadow_light)
            shadowed += term;
        else
            light += term;
    }
    v_light = light;
    v_shadowed_light = shadowed;
    v_shadow_coord = u_shadow_lookup * vec4(a_position, 1.0);
    v_fog = exp(-u_fog_density * length(to_eye));
    v_uv = a_uv;
}
