// Meshes built in code: the scene file's box, quad and sphere, and the default scene's parts.
#pragma once
#include <glm/glm.hpp>

#include <synvis/scene.hpp>

namespace synvis {

// Centred on the origin with these full extents; 6 faces x 4 vertices so each face keeps its own
// flat normal, 12 triangles wound counter-clockwise seen from outside, uvs 0..1 on every face.
MeshData makeBox(glm::vec3 full_extents);

// In the XY plane, centred, normal +Z, 2 triangles counter-clockwise seen from +Z; uv (0, 0) at
// (-w/2, -h/2) and (1, 1) at (+w/2, +h/2).
MeshData makeQuad(float w, float h);

// UV sphere centred on the origin: `segments` around the Y axis, segments / 2 rings from pole to
// pole (segments below 4 count as 4). (rings + 1) x (segments + 1) vertices: the seam column and
// the pole rows are repeated so that uvs stay continuous; 2 * segments * (rings - 1) triangles
// (none degenerate at the poles). Smooth normals; u runs around, v = 0 at the south pole (-Y).
MeshData makeSphere(float radius, int segments);

// Appends `part` moved by `offset` to `into` (one mesh from several pieces, e.g. a figure of boxes).
void appendTranslated(MeshData& into, const MeshData& part, glm::vec3 offset);

}  // namespace synvis
