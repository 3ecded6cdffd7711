// Count encoding for the compute reduction: sv_write_classes() adds one pixel's classes into its
// work group's tally in shared memory; shaders/count_compute.glsl adds each group's tally into
// the target's histogram slot, so there is one global atomic per group and channel, not per pixel.
// The compare shader that follows (shaders/compare_*.glsl, unchanged) becomes a function of one
// pixel: its main() is renamed sv_classify_pixel() and gl_FragCoord is the pixel's centre.
shared uint sv_tile_counts[4];
vec4 sv_frag_coord;

void sv_write_classes(bool covered, bool visible, bool hazy, float difference) {
    if (covered) atomicAdd(sv_tile_counts[0], 1u);
    if (visible) atomicAdd(sv_tile_counts[1], 1u);
    if (hazy) atomicAdd(sv_tile_counts[2], 1u);
    if (difference > 0.0) atomicAdd(sv_tile_counts[3], uint(difference));
}

#define main sv_classify_pixel
#define gl_FragCoord sv_frag_coord
