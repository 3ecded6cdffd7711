// One quarter-area reduction step over counts packed in RGBA8 as base-256 digits (r lowest):
// 32 bits per texel, exact up to 2^32 - 1 with no float or integer texture at all. Each digit
// sum is at most 4 * 255 + carry, far inside the range floats hold exactly.
uniform sampler2D u_source;
uniform ivec2 u_source_size;

vec4 digits(ivec2 p) { return SV_ROUND(SV_FETCH(u_source, p) * 255.0); }

void main() {
    ivec2 d = ivec2(gl_FragCoord.xy) * 2;
    bool right = d.x + 1 < u_source_size.x;
    bool up = d.y + 1 < u_source_size.y;
    vec4 s = digits(d);
    if (right) s += digits(d + ivec2(1, 0));
    if (up) s += digits(d + ivec2(0, 1));
    if (right && up) s += digits(d + ivec2(1, 1));
    vec4 out_digits;
    float carry = 0.0;
    for (int i = 0; i < 4; ++i) {
        float v = (i == 0 ? s.r : i == 1 ? s.g : i == 2 ? s.b : s.a) + carry;
        carry = floor(v / 256.0);
        float digit = v - carry * 256.0;
        if (i == 0) out_digits.r = digit;
        else if (i == 1) out_digits.g = digit;
        else if (i == 2) out_digits.b = digit;
        else out_digits.a = digit;
    }
    o_sum = out_digits / 255.0;
}
