// Count encoding: float channels (covered, visible, hazy, colour difference in 1/255 units) in an
// RGBA32F target.
void sv_write_classes(bool covered, bool visible, bool hazy, float difference) {
    o_counts = vec4(covered ? 1.0 : 0.0, visible ? 1.0 : 0.0, hazy ? 1.0 : 0.0, difference);
}
