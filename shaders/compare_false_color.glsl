// False-colour visibility: a pixel of the target (drawn alone) is visible where the whole
// scene, drawn in ID colours, shows this target's ID.
// sv_write_classes() comes from the count encoding (shaders/encode_*.glsl).
uniform sampler2D u_scene_id;
uniform sampler2D u_target_id;
uniform ivec2 u_offset;
uniform vec4 u_id_color;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy) + u_offset;
    vec3 want = SV_ROUND(u_id_color.rgb * 255.0);
    bool covered = all(equal(SV_ROUND(SV_FETCH(u_target_id, p).rgb * 255.0), want));
    bool seen = all(equal(SV_ROUND(SV_FETCH(u_scene_id, p).rgb * 255.0), want));
    sv_write_classes(covered, covered && seen, false, 0.0);
}
