// Count "encoding" for occlusion queries: the pixel survives only where the class u_class holds
// (0 covered, 1 visible, 2 hazy; 3..10 bit u_class - 3 of the colour difference in 1/255 units),
// and GL_SAMPLES_PASSED counts the survivors. The colour difference sum is then
// sum over bits b of 2^b * count(bit b set): exact, and no pixel is read back.
uniform int u_class;

void sv_write_classes(bool covered, bool visible, bool hazy, float difference) {
    bool keep;
    if (u_class == 0) keep = covered;
    else if (u_class == 1) keep = visible;
    else if (u_class == 2) keep = hazy;
    else keep = hazy && mod(floor(difference / exp2(float(u_class - 3))), 2.0) == 1.0;
    if (!keep) discard;
    o_counts = vec4(1.0);
}
