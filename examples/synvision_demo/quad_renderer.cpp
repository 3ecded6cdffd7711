#include "quad_renderer.hpp"

#include <vector>

namespace synvis_demo {

namespace {

const char* const kVertexCore = R"(#version 330 core
layout(location = 0) in vec2 a_position;
layout(location = 1) in vec2 a_uv;
out vec2 v_uv;
void main() { v_uv = a_uv; gl_Position = vec4(a_position, 0.0, 1.0); }
)";
const char* const kFragmentCore = R"(#version 330 core
in vec2 v_uv;
uniform sampler2D u_texture;
uniform vec4 u_tint;
out vec4 o_color;
void main() { o_color = texture(u_texture, v_uv) * u_tint; }
)";
const char* const kVertex120 = R"(#version 120
attribute vec2 a_position;
attribute vec2 a_uv;
varying vec2 v_uv;
void main() { v_uv = a_uv; gl_Position = vec4(a_position, 0.0, 1.0); }
)";
const char* const kFragment120 = R"(#version 120
varying vec2 v_uv;
uniform sampler2D u_texture;
uniform vec4 u_tint;
void main() { gl_FragColor = texture2D(u_texture, v_uv) * u_tint; }
)";

std::string compile(GLenum stage, const char* source, GLuint& shader) {
    shader = gl::CreateShader(stage);
    gl::ShaderSource(shader, 1, &source, nullptr);
    gl::CompileShader(shader);
    GLint ok = GL_FALSE;
    gl::GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok == GL_TRUE) return {};
    char log[1024] = {};
    gl::GetShaderInfoLog(shader, sizeof log, nullptr, log);
    return std::string("the demo's shader does not compile: ") + log;
}

}  // namespace

Texture::~Texture() {
    if (id_ != 0) gl::DeleteTextures(1, &id_);
}

void Texture::upload(int width, int height, const std::uint8_t* rgba) {
    if (id_ == 0) {
        gl::GenTextures(1, &id_);
        gl::BindTexture(GL_TEXTURE_2D, id_);
        gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
    gl::BindTexture(GL_TEXTURE_2D, id_);
    gl::PixelStorei(GL_UNPACK_ALIGNMENT, 4);  // RGBA8 rows are always 4-byte aligned
    gl::TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    width_ = width;
    height_ = height;
}

QuadRenderer::~QuadRenderer() {
    if (vbo_ != 0) gl::DeleteBuffers(1, &vbo_);
    if (vao_ != 0) gl::DeleteVertexArrays(1, &vao_);
    if (program_ != 0) gl::DeleteProgram(program_);
}

std::string QuadRenderer::init(bool core_profile) {
    GLuint vertex = 0, fragment = 0;
    std::string error = compile(GL_VERTEX_SHADER, core_profile ? kVertexCore : kVertex120, vertex);
    if (error.empty()) error = compile(GL_FRAGMENT_SHADER, core_profile ? kFragmentCore : kFragment120, fragment);
    if (!error.empty()) return error;
    program_ = gl::CreateProgram();
    gl::AttachShader(program_, vertex);
    gl::AttachShader(program_, fragment);
    gl::BindAttribLocation(program_, 0, "a_position");
    gl::BindAttribLocation(program_, 1, "a_uv");
    gl::LinkProgram(program_);
    gl::DeleteShader(vertex);
    gl::DeleteShader(fragment);
    GLint ok = GL_FALSE;
    gl::GetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        char log[1024] = {};
        gl::GetProgramInfoLog(program_, sizeof log, nullptr, log);
        return std::string("the demo's shaders do not link: ") + log;
    }
    gl::UseProgram(program_);
    gl::Uniform1i(gl::GetUniformLocation(program_, "u_texture"), 0);
    tint_location_ = gl::GetUniformLocation(program_, "u_tint");
    if (core_profile) {  // a core profile draws nothing without a vertex array object
        gl::GenVertexArrays(1, &vao_);
        gl::BindVertexArray(vao_);
    }
    gl::GenBuffers(1, &vbo_);
    gl::BindBuffer(GL_ARRAY_BUFFER, vbo_);
    gl::VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float), nullptr);
    gl::VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float),
                            reinterpret_cast<const void*>(2 * sizeof(float)));
    gl::EnableVertexAttribArray(0);
    gl::EnableVertexAttribArray(1);
    const std::uint8_t white[4] = {255, 255, 255, 255};
    white_.upload(1, 1, white);
    return {};
}

void QuadRenderer::beginFrame(int window_width, int window_height, std::array<float, 3> clear) {
    window_width_ = window_width;
    window_height_ = window_height;
    // Another context's work may have left nothing of ours bound: a GL context keeps its own state,
    // but say it again so the frame does not depend on that.
    gl::UseProgram(program_);
    if (vao_ != 0) gl::BindVertexArray(vao_);
    gl::BindBuffer(GL_ARRAY_BUFFER, vbo_);
    gl::ActiveTexture(GL_TEXTURE0);
    gl::Viewport(0, 0, window_width, window_height);
    gl::Disable(GL_DEPTH_TEST);
    gl::Disable(GL_BLEND);
    gl::ClearColor(clear[0], clear[1], clear[2], 1.0f);
    gl::Clear(GL_COLOR_BUFFER_BIT);
}

void QuadRenderer::draw(GLuint texture, Rect rect, bool flip_rows, std::array<float, 4> tint) {
    const float x0 = 2.0f * float(rect.x) / float(window_width_) - 1.0f;
    const float x1 = 2.0f * float(rect.x + rect.width) / float(window_width_) - 1.0f;
    const float y0 = 2.0f * float(rect.y) / float(window_height_) - 1.0f;
    const float y1 = 2.0f * float(rect.y + rect.height) / float(window_height_) - 1.0f;
    const float v0 = flip_rows ? 1.0f : 0.0f, v1 = flip_rows ? 0.0f : 1.0f;
    const float vertices[] = {x0, y0, 0.0f, v0, x1, y0, 1.0f, v0, x0, y1, 0.0f, v1, x1, y1, 1.0f, v1};
    gl::BufferData(GL_ARRAY_BUFFER, sizeof vertices, vertices, GL_STREAM_DRAW);
    gl::BindTexture(GL_TEXTURE_2D, texture);
    gl::Uniform4f(tint_location_, tint[0], tint[1], tint[2], tint[3]);
    gl::DrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

void QuadRenderer::drawTexture(const Texture& texture, Rect rect, bool flip_rows, bool blend) {
    if (texture.empty()) return;
    if (blend) {
        gl::Enable(GL_BLEND);
        gl::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    }
    draw(texture.id(), rect, flip_rows, {1.0f, 1.0f, 1.0f, 1.0f});
    if (blend) gl::Disable(GL_BLEND);
}

void QuadRenderer::drawSolid(Rect rect, std::array<float, 4> color) { draw(white_.id(), rect, false, color); }

}  // namespace synvis_demo
