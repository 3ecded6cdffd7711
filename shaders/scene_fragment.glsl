// Lambert shading (ambient + directional lights) and exponential fog; the object's ID goes to
// the second output (outputs o_color, o_id). Surfaces are two-sided: the normal is turned toward
// the eye. With SV_SINGLE_OUTPUT (MRT emulated by one pass per attachment) u_write_id says which
// of the two this pass writes.
SV_VARYING vec3 v_world_position;
SV_VARYING vec3 v_world_normal;
SV_VARYING vec2 v_uv;

uniform vec4 u_color;        // material colour and alpha
uniform int u_has_texture;
uniform sampler2D u_texture;
uniform vec3 u_ambient;
uniform int u_light_count;
uniform vec3 u_to_light[4];  // unit vectors toward each directional light
uniform vec3 u_light_color[4];
uniform vec3 u_eye;
uniform vec3 u_fog_color;
uniform float u_fog_density;
uniform vec4 u_id_color;     // the 24-bit ID as bytes / 255: exact in RGBA8
#ifdef SV_SINGLE_OUTPUT
uniform int u_write_id;
#endif

void main() {
    vec3 to_eye = u_eye - v_world_position;
    vec3 n = normalize(v_world_normal);
    if (dot(n, to_eye) < 0.0) n = -n;
    vec3 light = u_ambient;
    for (int i = 0; i < 4; ++i) {
        if (i >= u_light_count) break;
        light += u_light_color[i] * max(dot(n, u_to_light[i]), 0.0);
    }
    vec4 base = u_color;
    if (u_has_texture != 0) base *= SV_TEXTURE(u_texture, v_uv);
    vec3 shaded = base.rgb * light;
    float fog = exp(-u_fog_density * length(to_eye));
    vec4 color = vec4(mix(u_fog_color, shaded, fog), base.a);
#ifdef SV_SINGLE_OUTPUT
    o_color = (u_write_id != 0) ? u_id_color : color;
#else
    o_color = color;
    o_id = u_id_color;
#endif
}
