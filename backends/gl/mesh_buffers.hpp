// A scene mesh in GL buffers, at the attribute locations the scene shaders bind (0 positions,
// 1 normals, 2 texture coordinates), drawn as indexed triangles.
#pragma once
#include <synvis/scene.hpp>

#include "backends/gl/gl_functions.hpp"

namespace synvis::gl {

struct MeshBuffers {
    GLuint vertex_array = 0;           // where the mesh is kept in a vertex array (GL 3.0)
    GLuint buffers[4] = {0, 0, 0, 0};  // positions, normals, texture coordinates, indices
    GLsizei index_count = 0;
};

// Uploads the mesh (zeros for texture coordinates it lacks, so one layout serves every mesh); with
// `vertex_array` its attribute bindings are recorded in a vertex array of its own.
MeshBuffers uploadMesh(const Functions& gl, const MeshData& mesh, bool vertex_array);
// Points attributes 0..2 and the index buffer at the mesh: what its vertex array, where it has one,
// remembers. The attributes' arrays are enabled by the caller.
void bindMeshBuffers(const Functions& gl, const MeshBuffers& mesh);
// Draws every triangle of the mesh, through its vertex array where it has one.
void drawMesh(const Functions& gl, const MeshBuffers& mesh);
void releaseMesh(const Functions& gl, MeshBuffers& mesh);

}  // namespace synvis::gl
