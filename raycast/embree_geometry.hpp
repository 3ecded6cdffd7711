// The one piece of Embree scene building that the ray-casting peer (embree_scene.hpp) and the
// raycast back end (backends/raycast/) share: the Embree device, a mesh's triangles as an Embree
// geometry, the scenes' build settings, and the texture sampling rule GL uses (so a cut-out texel
// is cut away, and a textured colour is the same, for rays as for the rasterisers).
#pragma once
#include <embree3/rtcore.h>

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <synvis/scene.hpp>
#include <synvis/status.hpp>

namespace synvis::raycast {

struct Bounds;

// GL_LINEAR sampling of level 0 with GL_REPEAT, texel centres at (i + 0.5) / size; rows as
// glTexImage2D receives them (Image::bottomUpRows), so v = 0 is the image's bottom row.
float sampleAlpha(const Image& image, float u, float v);
glm::vec4 sampleTexture(const Image& image, float u, float v);  // RGBA in [0, 1]

// The material of a surface as an intersection filter needs it.
struct SurfaceData {
    const MeshData* mesh = nullptr;
    const std::uint32_t* indices = nullptr;  // the triangles Embree numbers (a level's, or the mesh's)
    const Image* image = nullptr;            // the cut-out texture
    float alpha = 1.0f;                      // material alpha, multiplied with the texel's
    float cutoff = 0.0f;
    bool cut_out = false;
    bool translucent = false;
};

// Whether the material's texture and cut-off take the point (u, v) of triangle `primitive` away:
// colour alpha * filtered texel alpha < cut-off, exactly the fragment shader's discard.
bool cutAway(const SurfaceData& surface, unsigned primitive, float u, float v);
// The texture coordinates at (u, v) of triangle `primitive` (Embree's barycentrics: p = (1 - u - v)
// p0 + u p1 + v p2, the weights GL interpolates with).
glm::vec2 uvAt(const MeshData& mesh, const std::uint32_t* indices, unsigned primitive, float u, float v);

// An Embree device with `threads` build threads (0: Embree's default, every core); errors land in
// *last_error. Null, with the reason in *failure, when Embree refuses.
RTCDevice newEmbreeDevice(int threads, std::string* last_error, std::string* failure);

// The scene settings every synvis Embree scene is built with: robust (watertight along shared edges,
// as GL's rasterisation rules are) and high build quality.
RTCScene newEmbreeScene(RTCDevice device);

// `triangles` triangles of `indices` over the mesh's vertices, each vertex placed by `transform`
// (in double) and stored relative to `origin` (formed in double, rounded to float once), so a scene
// far from the world's zero keeps float's precision near `origin`. World bounds (of the transformed
// vertices, not relative) go to *box where given. Not yet committed (the caller may add a filter
// first); null on an allocation failure.
RTCGeometry newTriangleGeometry(RTCDevice device, const MeshData& mesh, const std::uint32_t* indices,
                                std::size_t triangles, const glm::dmat4& transform, const glm::dvec3& origin,
                                Bounds* box);

// "3.13.5", from the headers the build used.
std::string embreeVersion();
// The widest native ray packet the device has, as the instruction set it implies ("AVX-512 (16-wide
// packets)", "AVX/AVX2 (8-wide)", "SSE (4-wide)").
std::string embreeIsa(RTCDevice device);

}  // namespace synvis::raycast
