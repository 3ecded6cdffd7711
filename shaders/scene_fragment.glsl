// Material colour (times texture) times the interpolated light, then fog; the object's ID goes
// to the second output (outputs o_color, o_id). With SV_SINGLE_OUTPUT (MRT emulated by one pass
// per attachment) u_write_id says which of the two this pass writes.
SV_VARYING vec3 v_light;
SV_VARYING vec3 v_shadowed_light;
SV_VARYING vec4 v_shadow_coord;
SV_VARYING float v_fog;
SV_VARYING vec2 v_uv;

uniform vec4 u_color;        // material colour and alpha
uniform int u_has_texture;
uniform sampler2D u_texture;
uniform float u_alpha_cutoff;  // > 0: cut-out texels (foliage, nets) hide nothing
uniform vec3 u_fog_color;
uniform vec4 u_id_color;     // the 24-bit ID as bytes / 255: exact in RGBA8
uniform int u_receives_shadow;          // this draw looks its fragments up in the shadow map
uniform sampler2DShadow u_shadow_map;   // compares on lookup: 1 lit, 0 in shadow
#ifdef SV_SINGLE_OUTPUT
uniform int u_write_id;
#endif

void main() {
    vec4 base = u_color;
    if (u_has_texture != 0) base *= SV_TEXTURE(u_texture, v_uv);
    if (base.a < u_alpha_cutoff) discard;
    float lit = u_receives_shadow != 0 ? SV_SHADOW_PROJ(u_shadow_map, v_shadow_coord) : 1.0;
    vec3 light = v_light + v_shadowed_light * lit;
    vec4 color = vec4(mix(u_fog_color, clamp(base.rgb * light, 0.0, 1.0), v_fog), base.a);
#ifdef SV_SINGLE_OUTPUT
    o_color = (u_write_id != 0) ? u_id_color : color;
#else
    o_color = color;
    o_id = u_id_color;
#endif
}
