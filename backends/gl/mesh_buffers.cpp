#include "backends/gl/mesh_buffers.hpp"

#include <vector>

namespace synvis::gl {
namespace {

template <class T>
GLuint uploadBuffer(const Functions& gl, GLenum target, const std::vector<T>& data) {
    GLuint buffer = 0;
    gl.GenBuffers(1, &buffer);
    gl.BindBuffer(target, buffer);
    gl.BufferData(target, GLsizeiptr(data.size() * sizeof(T)), data.data(), GL_STATIC_DRAW);
    return buffer;
}

std::vector<glm::vec2> uvsOrZeros(const MeshData& mesh) {
    return mesh.uvs.size() == mesh.positions.size() ? mesh.uvs : std::vector<glm::vec2>(mesh.positions.size());
}

}  // namespace

MeshBuffers uploadMesh(const Functions& gl, const MeshData& mesh, bool vertex_array) {
    MeshBuffers m;
    if (vertex_array) {
        gl.GenVertexArrays(1, &m.vertex_array);
        gl.BindVertexArray(m.vertex_array);
    }
    m.buffers[0] = uploadBuffer(gl, GL_ARRAY_BUFFER, mesh.positions);
    m.buffers[1] = uploadBuffer(gl, GL_ARRAY_BUFFER, mesh.normals);
    m.buffers[2] = uploadBuffer(gl, GL_ARRAY_BUFFER, uvsOrZeros(mesh));
    m.buffers[3] = uploadBuffer(gl, GL_ELEMENT_ARRAY_BUFFER, mesh.indices);
    m.index_count = GLsizei(mesh.indices.size());
    if (vertex_array) {
        bindMeshBuffers(gl, m);
        for (GLuint a = 0; a < 3; ++a) gl.EnableVertexAttribArray(a);
        gl.BindVertexArray(0);  // the index buffer stays bound in the vertex array
    } else {
        gl.BindBuffer(GL_ARRAY_BUFFER, 0);
        gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    }
    return m;
}

void bindMeshBuffers(const Functions& gl, const MeshBuffers& mesh) {
    const GLint components[3] = {3, 3, 2};
    for (GLuint a = 0; a < 3; ++a) {
        gl.BindBuffer(GL_ARRAY_BUFFER, mesh.buffers[a]);
        gl.VertexAttribPointer(a, components[a], GL_FLOAT, GL_FALSE, 0, nullptr);
    }
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.buffers[3]);
}

void drawMesh(const Functions& gl, const MeshBuffers& mesh) {
    if (mesh.vertex_array)
        gl.BindVertexArray(mesh.vertex_array);
    else
        bindMeshBuffers(gl, mesh);
    gl.DrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
}

void releaseMesh(const Functions& gl, MeshBuffers& mesh) {
    gl.DeleteBuffers(4, mesh.buffers);
    if (mesh.vertex_array) gl.DeleteVertexArrays(1, &mesh.vertex_array);
    mesh = {};
}

}  // namespace synvis::gl
