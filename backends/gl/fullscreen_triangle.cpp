#include "backends/gl/fullscreen_triangle.hpp"

namespace synvis::gl {

void FullscreenTriangle::create(const Functions& gl, bool own_vertex_array) {
    const GLfloat corners[] = {-1.0f, -1.0f, 3.0f, -1.0f, -1.0f, 3.0f};
    if (own_vertex_array) {
        gl.GenVertexArrays(1, &vertex_array_);
        gl.BindVertexArray(vertex_array_);
    }
    gl.GenBuffers(1, &buffer_);
    gl.BindBuffer(GL_ARRAY_BUFFER, buffer_);
    gl.BufferData(GL_ARRAY_BUFFER, sizeof(corners), corners, GL_STATIC_DRAW);
    if (own_vertex_array) {
        gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
        gl.EnableVertexAttribArray(0);
        gl.BindVertexArray(0);
    } else {
        gl.BindBuffer(GL_ARRAY_BUFFER, 0);
    }
}

void FullscreenTriangle::draw(const Functions& gl) const {
    if (vertex_array_) {
        gl.BindVertexArray(vertex_array_);
        gl.DrawArrays(GL_TRIANGLES, 0, 3);
        return;
    }
    gl.BindBuffer(GL_ARRAY_BUFFER, buffer_);
    gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    gl.EnableVertexAttribArray(0);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.DisableVertexAttribArray(0);
    gl.BindBuffer(GL_ARRAY_BUFFER, 0);
}

void FullscreenTriangle::release(const Functions& gl) {
    if (buffer_) gl.DeleteBuffers(1, &buffer_);
    if (vertex_array_) gl.DeleteVertexArrays(1, &vertex_array_);
    buffer_ = vertex_array_ = 0;
}

}  // namespace synvis::gl
