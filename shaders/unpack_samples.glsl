// fbo-mrt's multisampled scene passes, each sample written into its own texel: texel (x, y) of
// the target is sample (y % rows) * columns + x % columns of pixel (x / columns, y / rows) of the
// multisampled twin. What the pass drew is kept bit for bit: RGBA8 colour and IDs come back as the
// same bytes, and depth is written as the very float it was (a 24-bit depth's float is within half
// a step of it, so it is stored back as the same integer).
#ifdef SV_UNPACK_COLOR
uniform sampler2DMS u_color;
#endif
#ifdef SV_UNPACK_ID
uniform sampler2DMS u_id;
#endif
#ifdef SV_UNPACK_DEPTH
uniform sampler2DMS u_depth;
#endif
uniform ivec2 u_grid;  // columns, rows

void main() {
    ivec2 texel = ivec2(gl_FragCoord.xy);
    ivec2 pixel = texel / u_grid;
    ivec2 within = texel - pixel * u_grid;
    int sample_index = within.y * u_grid.x + within.x;
#ifdef SV_UNPACK_COLOR
    o_color = texelFetch(u_color, pixel, sample_index);
#endif
#ifdef SV_UNPACK_ID
    o_id = texelFetch(u_id, pixel, sample_index);
#endif
#ifdef SV_UNPACK_DEPTH
    gl_FragDepth = texelFetch(u_depth, pixel, sample_index).r;
#endif
}
