// Whole-scene and target-only passes share this exact vertex code, so a target's pixels and
// depths agree bit for bit between the two renders.
SV_ATTRIBUTE vec3 a_position;
SV_ATTRIBUTE vec3 a_normal;
SV_ATTRIBUTE vec2 a_uv;

uniform mat4 u_mvp;            // proj * view * model, rounded once on the CPU
uniform mat4 u_model;
uniform mat3 u_normal_matrix;  // inverse transpose of the model's upper 3x3

SV_VARYING vec3 v_world_position;
SV_VARYING vec3 v_world_normal;
SV_VARYING vec2 v_uv;

SV_INVARIANT_POSITION

void main() {
    gl_Position = u_mvp * vec4(a_position, 1.0);
    v_world_position = (u_model * vec4(a_position, 1.0)).xyz;
    v_world_normal = u_normal_matrix * a_normal;
    v_uv = a_uv;
}
