// One quarter-area reduction step over float counts. fp32 holds integers exactly up to 2^24, so
// the reduction stops where a texel would sum more than 4096 x 4096 pixels (12 steps) and the
// CPU adds the rest in 64 bits.
uniform sampler2D u_source;
uniform ivec2 u_source_size;

void main() {
    ivec2 d = ivec2(gl_FragCoord.xy) * 2;
    bool right = d.x + 1 < u_source_size.x;
    bool up = d.y + 1 < u_source_size.y;
    vec4 s = SV_FETCH(u_source, d);
    if (right) s += SV_FETCH(u_source, d + ivec2(1, 0));
    if (up) s += SV_FETCH(u_source, d + ivec2(0, 1));
    if (right && up) s += SV_FETCH(u_source, d + ivec2(1, 1));
    o_sum = s;
}
