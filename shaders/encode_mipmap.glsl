// Count encoding for the mipmap reduction: float channels (covered, visible, hazy, colour
// difference in 1/255 units) as in encode_float, and zero outside the target's rectangle, so the
// power-of-two padding of the class texture adds nothing to the averages.
uniform ivec2 u_rect_size;

void sv_write_classes(bool covered, bool visible, bool hazy, float difference) {
    bool inside = all(lessThan(ivec2(gl_FragCoord.xy), u_rect_size));
    o_counts = inside ? vec4(covered ? 1.0 : 0.0, visible ? 1.0 : 0.0, hazy ? 1.0 : 0.0, difference) : vec4(0.0);
}
