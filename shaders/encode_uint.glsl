// Count encoding: uint32 channels (covered, visible, hazy, colour difference in 1/255 units) in
// an RGBA32UI target.
void sv_write_classes(bool covered, bool visible, bool hazy, float difference) {
    o_counts = uvec4(covered ? 1u : 0u, visible ? 1u : 0u, hazy ? 1u : 0u, uint(difference));
}
