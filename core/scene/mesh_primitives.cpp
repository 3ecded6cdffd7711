#include "core/scene/mesh_primitives.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace synvis {
namespace {

// One face of a box: its normal and two in-plane axes with cross(u_axis, v_axis) == normal, so the
// corners below come out counter-clockwise seen from outside.
struct BoxFace {
    glm::vec3 normal, u_axis, v_axis;
};

constexpr BoxFace kBoxFaces[6] = {
    {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
    {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
    {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
};

void appendQuadIndices(MeshData& mesh, std::uint32_t first) {
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(first + i);
}

}  // namespace

MeshData makeBox(glm::vec3 full_extents) {
    const glm::vec3 half = 0.5f * full_extents;
    MeshData mesh;
    mesh.name = "box";
    const glm::vec2 corner_uvs[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (const BoxFace& face : kBoxFaces) {
        const auto first = std::uint32_t(mesh.positions.size());
        for (const glm::vec2& uv : corner_uvs) {
            const glm::vec2 s = 2.0f * uv - 1.0f;  // -1 or +1 along each in-plane axis
            // Component-wise products keep the coordinates exactly +-half (no rounding).
            mesh.positions.push_back(half * (face.normal + s.x * face.u_axis + s.y * face.v_axis));
            mesh.normals.push_back(face.normal);
            mesh.uvs.push_back(uv);
        }
        appendQuadIndices(mesh, first);
    }
    return mesh;
}

MeshData makeQuad(float w, float h) {
    MeshData mesh;
    mesh.name = "quad";
    const glm::vec2 corner_uvs[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (const glm::vec2& uv : corner_uvs) {
        mesh.positions.push_back({(uv.x - 0.5f) * w, (uv.y - 0.5f) * h, 0.0f});
        mesh.normals.push_back({0, 0, 1});
        mesh.uvs.push_back(uv);
    }
    appendQuadIndices(mesh, 0);
    return mesh;
}

MeshData makeSphere(float radius, int segments) {
    segments = std::max(segments, 4);
    const int rings = segments / 2;
    const double pi = 3.14159265358979323846;
    MeshData mesh;
    mesh.name = "sphere";
    for (int ring = 0; ring <= rings; ++ring) {
        const double latitude = -0.5 * pi + pi * ring / rings;
        // The pole rows are set exactly: cos(+-pi/2) is not quite 0 in floating point.
        const bool pole = ring == 0 || ring == rings;
        const double y = pole ? (ring == 0 ? -1.0 : 1.0) : std::sin(latitude);
        const double ring_radius = pole ? 0.0 : std::cos(latitude);
        for (int seg = 0; seg <= segments; ++seg) {
            const double longitude = 2.0 * pi * (seg % segments) / segments;
            // x = cos, z = -sin: longitude grows counter-clockwise seen from +Y.
            const glm::vec3 n(float(ring_radius * std::cos(longitude)), float(y),
                              float(-ring_radius * std::sin(longitude)));
            mesh.positions.push_back(radius * n);
            mesh.normals.push_back(n);
            mesh.uvs.push_back({float(seg) / float(segments), float(ring) / float(rings)});
        }
    }
    const auto row = std::uint32_t(segments + 1);
    for (int ring = 0; ring < rings; ++ring) {
        for (int seg = 0; seg < segments; ++seg) {
            const std::uint32_t a = std::uint32_t(ring) * row + std::uint32_t(seg);  // lower left
            const std::uint32_t b = a + 1, c = a + row + 1, d = a + row;
            if (ring != 0) mesh.indices.insert(mesh.indices.end(), {a, b, c});
            if (ring != rings - 1) mesh.indices.insert(mesh.indices.end(), {a, c, d});
        }
    }
    return mesh;
}

void appendTranslated(MeshData& into, const MeshData& part, glm::vec3 offset) {
    const auto first = std::uint32_t(into.positions.size());
    for (const glm::vec3& p : part.positions) into.positions.push_back(p + offset);
    into.normals.insert(into.normals.end(), part.normals.begin(), part.normals.end());
    // uvs are all or nothing per mesh: keep them only while every piece has them.
    if (into.uvs.size() == first && part.uvs.size() == part.positions.size())
        into.uvs.insert(into.uvs.end(), part.uvs.begin(), part.uvs.end());
    else
        into.uvs.clear();
    for (std::uint32_t i : part.indices) into.indices.push_back(first + i);
}

}  // namespace synvis
