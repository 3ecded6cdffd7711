// Colour-based visibility: a pixel of the target (drawn alone) is visible where the whole scene
// shows the same colour there, within u_tolerance 8-bit levels per channel.
// sv_write_classes() comes from the count encoding (shaders/encode_*.glsl).
uniform sampler2D u_scene_color;
uniform sampler2D u_target_color;
uniform sampler2D u_target_id;
uniform ivec2 u_offset;      // the target's screen rectangle origin: output (0,0) reads here
uniform vec4 u_id_color;     // this target's ID as bytes / 255
uniform float u_tolerance;   // in 8-bit levels

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy) + u_offset;
    vec3 id = SV_ROUND(SV_FETCH(u_target_id, p).rgb * 255.0);
    bool covered = all(equal(id, SV_ROUND(u_id_color.rgb * 255.0)));
    vec3 a = SV_ROUND(SV_FETCH(u_scene_color, p).rgb * 255.0);
    vec3 b = SV_ROUND(SV_FETCH(u_target_color, p).rgb * 255.0);
    bool same = all(lessThanEqual(abs(a - b), vec3(u_tolerance)));
    sv_write_classes(covered, covered && same, false, 0.0);
}
