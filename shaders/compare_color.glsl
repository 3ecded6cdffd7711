// Colour-based visibility: a pixel of the target (drawn alone) is visible where the whole scene
// shows the same colour there, within u_tolerance 8-bit levels per channel.
uniform sampler2D u_scene_color;
uniform sampler2D u_target_color;
uniform sampler2D u_target_id;
uniform ivec2 u_offset;      // the target's screen rectangle origin: output (0,0) reads here
uniform vec4 u_id_color;     // this target's ID as bytes / 255
uniform float u_tolerance;   // in 8-bit levels

out uvec4 o_counts;          // (covered, visible, hazy, 0)

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy) + u_offset;
    vec3 id = round(texelFetch(u_target_id, p, 0).rgb * 255.0);
    bool covered = all(equal(id, round(u_id_color.rgb * 255.0)));
    vec3 a = round(texelFetch(u_scene_color, p, 0).rgb * 255.0);
    vec3 b = round(texelFetch(u_target_color, p, 0).rgb * 255.0);
    bool same = all(lessThanEqual(abs(a - b), vec3(u_tolerance)));
    o_counts = uvec4(covered ? 1u : 0u, (covered && same) ? 1u : 0u, 0u, 0u);
}
