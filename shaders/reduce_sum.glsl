// One quarter-area reduction step: each output texel is the sum of a 2x2 block of the source.
// Odd sizes: the last row/column has no partner and is passed through. uint32 channels keep
// the sums exact up to 2^32 - 1 pixels (a 65536 x 65536 view), far past fp32's 2^24.
uniform usampler2D u_source;
uniform ivec2 u_source_size;

out uvec4 o_sum;

void main() {
    ivec2 d = ivec2(gl_FragCoord.xy) * 2;
    uvec4 s = texelFetch(u_source, d, 0);
    bool right = d.x + 1 < u_source_size.x;
    bool up = d.y + 1 < u_source_size.y;
    if (right) s += texelFetch(u_source, d + ivec2(1, 0), 0);
    if (up) s += texelFetch(u_source, d + ivec2(0, 1), 0);
    if (right && up) s += texelFetch(u_source, d + ivec2(1, 1), 0);
    o_sum = s;
}
