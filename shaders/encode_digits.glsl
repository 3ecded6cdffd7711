// Count encoding: RGBA8 base-256 digits, one class per pass (u_class: 0 covered, 1 visible,
// 2 hazy, 3 colour difference in 1/255 units, at most 255: one digit), so that class's count is
// a 32-bit number in each texel.
uniform int u_class;

void sv_write_classes(bool covered, bool visible, bool hazy, float difference) {
    float value = u_class == 0 ? (covered ? 1.0 : 0.0)
                : u_class == 1 ? (visible ? 1.0 : 0.0)
                : u_class == 2 ? (hazy ? 1.0 : 0.0) : difference;
    o_counts = vec4(value / 255.0, 0.0, 0.0, 0.0);
}
