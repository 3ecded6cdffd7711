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

MeshBuffers uploadMesh(const Functions& gl, const MeshData& mesh, const MeshLevels& levels, bool vertex_array) {
    MeshBuffers m;
    if (vertex_array) {
        gl.GenVertexArrays(1, &m.vertex_array);
        gl.BindVertexArray(m.vertex_array);
    }
    m.buffers[0] = uploadBuffer(gl, GL_ARRAY_BUFFER, mesh.positions);
    m.buffers[1] = uploadBuffer(gl, GL_ARRAY_BUFFER, mesh.normals);
    m.buffers[2] = uploadBuffer(gl, GL_ARRAY_BUFFER, uvsOrZeros(mesh));
    std::vector<std::uint32_t> indices = mesh.indices;
    m.levels.push_back({0, GLsizei(mesh.indices.size())});
    for (const MeshLevel& level : levels.coarser) {
        m.levels.push_back({GLsizei(indices.size()), GLsizei(level.indices.size())});
        indices.insert(indices.end(), level.indices.begin(), level.indices.end());
    }
    m.buffers[3] = uploadBuffer(gl, GL_ELEMENT_ARRAY_BUFFER, indices);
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

void drawMesh(const Functions& gl, const MeshBuffers& mesh, int level) {
    if (mesh.vertex_array)
        gl.BindVertexArray(mesh.vertex_array);
    else
        bindMeshBuffers(gl, mesh);
    const IndexRange range = mesh.levels[std::size_t(level > 0 && level < int(mesh.levels.size()) ? level : 0)];
    gl.DrawElements(GL_TRIANGLES, range.count, GL_UNSIGNED_INT,
                    reinterpret_cast<const void*>(std::uintptr_t(range.first) * sizeof(std::uint32_t)));
}

void releaseMesh(const Functions& gl, MeshBuffers& mesh) {
    gl.DeleteBuffers(4, mesh.buffers);
    if (mesh.vertex_array) gl.DeleteVertexArrays(1, &mesh.vertex_array);
    mesh = {};
}

}  // namespace synvis::gl
