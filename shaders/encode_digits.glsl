// Count encoding: RGBA8 base-256 digits, one class per pass (u_class: 0 covered, 1 visible,
// 2 hazy), so the count of that class is a 32-bit number in each texel.
uniform int u_class;

void sv_write_classes(bool covered, bool visible, bool hazy) {
    bool flag = u_class == 0 ? covered : (u_class == 1 ? visible : hazy);
    o_counts = vec4(flag ? 1.0 / 255.0 : 0.0, 0.0, 0.0, 0.0);
}
