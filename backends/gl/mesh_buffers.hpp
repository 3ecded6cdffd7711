// A scene mesh in GL buffers, at the attribute locations the scene shaders bind (0 positions,
// 1 normals, 2 texture coordinates), drawn as indexed triangles.
#pragma once
#include <vector>

#include <synvis/scene.hpp>

#include "core/lod/mesh_levels.hpp"

#include "backends/gl/gl_functions.hpp"

namespace synvis::gl {

struct IndexRange {
    GLsizei first = 0, count = 0;
};

struct MeshBuffers {
    GLuint vertex_array = 0;           // where the mesh is kept in a vertex array (GL 3.0)
    GLuint buffers[4] = {0, 0, 0, 0};  // positions, normals, texture coordinates, indices
    // Per level of detail, its triangles in the one index buffer (level 0: the mesh's own): levels
    // share the vertices, so a level costs only its indices and no vertex array of its own.
    std::vector<IndexRange> levels;
};

// Uploads the mesh (zeros for texture coordinates it lacks, so one layout serves every mesh) and
// its coarser levels' indices after its own; with `vertex_array` its attribute bindings are
// recorded in a vertex array of its own.
MeshBuffers uploadMesh(const Functions& gl, const MeshData& mesh, const MeshLevels& levels, bool vertex_array);
// Points attributes 0..2 and the index buffer at the mesh: what its vertex array, where it has one,
// remembers. The attributes' arrays are enabled by the caller.
void bindMeshBuffers(const Functions& gl, const MeshBuffers& mesh);
// Draws the triangles of a level (0: the mesh's own), through its vertex array where it has one.
void drawMesh(const Functions& gl, const MeshBuffers& mesh, int level = 0);
void releaseMesh(const Functions& gl, MeshBuffers& mesh);

}  // namespace synvis::gl
