// One triangle that covers the viewport: corners (-1,-1), (3,-1), (-1,3).
SV_ATTRIBUTE vec2 a_corner;

void main() {
    gl_Position = vec4(a_corner, 0.0, 1.0);
}
