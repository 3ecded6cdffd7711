// One quarter-area reduction step over uint32 counts (GLSL 3.30 only): each output texel is the
// sum of a 2x2 block of the source. Odd sizes: the last row/column has no partner and passes
// through. Exact up to 2^32 - 1 pixels per class (a 65536 x 65536 view), past fp32's 2^24.
uniform usampler2D u_source;
uniform ivec2 u_source_size;

void main() {
    ivec2 d = ivec2(gl_FragCoord.xy) * 2;
    bool right = d.x + 1 < u_source_size.x;
    bool up = d.y + 1 < u_source_size.y;
    uvec4 s = SV_FETCH(u_source, d);
    if (right) s += SV_FETCH(u_source, d + ivec2(1, 0));
    if (up) s += SV_FETCH(u_source, d + ivec2(0, 1));
    if (right && up) s += SV_FETCH(u_source, d + ivec2(1, 1));
    o_sum = s;
}
