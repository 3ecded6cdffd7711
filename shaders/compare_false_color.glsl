// False-colour visibility: a pixel of the target (drawn alone) is visible where the whole
// scene, drawn in ID colours, shows this target's ID.
uniform sampler2D u_scene_id;
uniform sampler2D u_target_id;
uniform ivec2 u_offset;
uniform vec4 u_id_color;

out uvec4 o_counts;  // (covered, visible, hazy, 0)

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy) + u_offset;
    vec3 want = round(u_id_color.rgb * 255.0);
    bool covered = all(equal(round(texelFetch(u_target_id, p, 0).rgb * 255.0), want));
    bool seen = all(equal(round(texelFetch(u_scene_id, p, 0).rgb * 255.0), want));
    o_counts = uvec4(covered ? 1u : 0u, (covered && seen) ? 1u : 0u, 0u, 0u);
}
