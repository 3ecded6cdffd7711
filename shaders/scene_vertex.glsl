// Whole-scene and target-only passes share this exact vertex code, so a target's pixels and
// depths agree bit for bit between the two renders.
in vec3 a_position;
in vec3 a_normal;
in vec2 a_uv;

uniform mat4 u_mvp;            // proj * view * model, rounded once on the CPU
uniform mat4 u_model;
uniform mat3 u_normal_matrix;  // inverse transpose of the model's upper 3x3

out vec3 v_world_position;
out vec3 v_world_normal;
out vec2 v_uv;

invariant gl_Position;

void main() {
    gl_Position = u_mvp * vec4(a_position, 1.0);
    v_world_position = (u_model * vec4(a_position, 1.0)).xyz;
    v_world_normal = u_normal_matrix * a_normal;
    v_uv = a_uv;
}
