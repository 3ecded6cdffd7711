// Depth+alpha "hazy" visibility. For a pixel of the target (drawn alone):
//   same depth, same colour            -> visible
//   same depth, other colour           -> hazy (shadow, fog, lighting, a translucent pane: panes
//                                         write no depth, so a target behind one keeps its depth)
//   other depth (something opaque is nearer) -> hidden
// Hazy pixels keep their colour difference: RGB distance / sqrt(3), in 1/255 units.
uniform sampler2D u_scene_color;
uniform sampler2D u_scene_depth;
uniform sampler2D u_target_color;
uniform sampler2D u_target_depth;
uniform sampler2D u_target_id;
uniform ivec2 u_offset;
uniform vec4 u_id_color;
uniform float u_tolerance;        // colour, in 8-bit levels
uniform float u_depth_tolerance;  // depth, in units of 1 / (2^24 - 1), or float ULPs (SV_FLOAT_DEPTH)

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy) + u_offset;
    bool covered = all(equal(SV_ROUND(SV_FETCH(u_target_id, p).rgb * 255.0), SV_ROUND(u_id_color.rgb * 255.0)));
#ifdef SV_FLOAT_DEPTH
    // 32-bit float depths (reversed Z) as their IEEE bit patterns: for depths >= 0 these order as
    // the floats do, one step a ULP. The gap either way: nearer is larger here, farther smaller.
    uint ks = floatBitsToUint(SV_FETCH(u_scene_depth, p).r);
    uint kt = floatBitsToUint(SV_FETCH(u_target_depth, p).r);
    bool same_depth = float(max(ks, kt) - min(ks, kt)) <= u_depth_tolerance;
#else
    // Depths as 24-bit integers: exact in a float, whose mantissa has 24 bits.
    float ds = SV_ROUND(SV_FETCH(u_scene_depth, p).r * 16777215.0);
    float dt = SV_ROUND(SV_FETCH(u_target_depth, p).r * 16777215.0);
    bool same_depth = abs(ds - dt) <= u_depth_tolerance;
#endif
    vec3 a = SV_ROUND(SV_FETCH(u_scene_color, p).rgb * 255.0);
    vec3 b = SV_ROUND(SV_FETCH(u_target_color, p).rgb * 255.0);
    bool same_color = all(lessThanEqual(abs(a - b), vec3(u_tolerance)));
    bool visible = covered && same_depth && same_color;
    bool hazy = covered && same_depth && !same_color;
    vec3 d = a - b;
    float difference = hazy ? SV_ROUND(sqrt(dot(d, d) / 3.0)) : 0.0;
    sv_write_classes(covered, visible, hazy, difference);
}
