// The mipmap self-test's known pattern, inside a u_rect_size rectangle of a padded power-of-two
// texture (zero outside). core/counting/mipmap_counting.cpp computes the same sums exactly on the CPU;
// channel 3 takes every value 0..255, as the colour difference may.
uniform ivec2 u_rect_size;
uniform float u_with_difference;  // 0: channel 3 stays 0, as for algorithms without a colour difference

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    bool inside = all(lessThan(p, u_rect_size));
    vec4 v = vec4(1.0, (p.x * 7 + p.y * 3) % 5 != 0 ? 1.0 : 0.0, (p.x + 2 * p.y) % 3 == 0 ? 1.0 : 0.0,
                  float((p.x * 13 + p.y * 29) % 256) * u_with_difference);
    o_counts = inside ? v : vec4(0.0);
}
