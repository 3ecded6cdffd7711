// Count encoding: one uint32 per class (covered, visible, hazy) in an RGBA32UI target.
void sv_write_classes(bool covered, bool visible, bool hazy) {
    o_counts = uvec4(covered ? 1u : 0u, visible ? 1u : 0u, hazy ? 1u : 0u, 0u);
}
