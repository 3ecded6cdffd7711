// The compute reduction's main (after shaders/encode_atomic.glsl and a compare shader): one
// invocation per pixel of the target's rectangle classifies it; each 16x16 group (kComputeTile in
// core/counting/compute_counting.cpp) then adds its tally to the target's slot of the histogram.
// A slot is 8 uint32 words: the low words of covered, visible, hazy and the colour-difference sum,
// then their high words. A carry out of a low word goes to its high word, so every count is exact
// to 2^64 - 1 (a group adds at most 256 * 255, far below 2^32, so one carry per add suffices).
#undef main
#undef gl_FragCoord

layout(local_size_x = 16, local_size_y = 16) in;
layout(std430, binding = 0) buffer sv_histogram { uint sv_words[]; };
uniform ivec2 u_rect_size;  // the rectangle's size: invocations past it classify nothing
uniform int u_slot;         // this target's slot

void sv_add64(int channel, uint value) {
    if (value == 0u) return;
    int low = u_slot * 8 + channel;
    uint before = atomicAdd(sv_words[low], value);
    if (before > 0xFFFFFFFFu - value) atomicAdd(sv_words[low + 4], 1u);
}

void main() {
    if (gl_LocalInvocationIndex < 4u) sv_tile_counts[gl_LocalInvocationIndex] = 0u;
    memoryBarrierShared();
    barrier();
    uvec2 q = gl_GlobalInvocationID.xy;
    if (all(lessThan(q, uvec2(u_rect_size)))) {
        sv_frag_coord = vec4(vec2(q) + 0.5, 0.0, 1.0);
        sv_classify_pixel();
    }
    memoryBarrierShared();
    barrier();
    if (gl_LocalInvocationIndex < 4u) sv_add64(int(gl_LocalInvocationIndex), sv_tile_counts[gl_LocalInvocationIndex]);
}
