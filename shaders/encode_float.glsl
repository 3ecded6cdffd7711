// Count encoding: one float per class (covered, visible, hazy) in an RGBA32F target.
void sv_write_classes(bool covered, bool visible, bool hazy) {
    o_counts = vec4(covered ? 1.0 : 0.0, visible ? 1.0 : 0.0, hazy ? 1.0 : 0.0, 0.0);
}
