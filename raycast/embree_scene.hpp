// A synvis Scene as an Embree scene, built once, for the ray-casting peer (line of sight, rays per
// pixel). Knows nothing of GL: it shares only the scene data (MeshData, Object::model, Material).
//
// How materials are treated, so that rays see what the renderers draw:
// - Geometry ID = object index, so a hit names its object.
// - Alpha cut-outs (alpha_cutoff > 0 with a texture and uvs): an intersection filter samples the
//   texture as GL does (bilinear, level 0, REPEAT, v = 0 at the image's bottom row) and lets the ray
//   through where colour alpha * texel alpha < alpha_cutoff, exactly the fragment shader's discard.
// - Translucent surfaces (alpha < 1, not targets): a ray passes through them, and the nearest one it
//   passed is remembered, so a hit can say "seen through something translucent" (the hazy class).
//   They never stop a ray: the first hit a query reports is always the first *opaque* surface.
// - Targets are opaque to themselves even when their material is translucent (a target is what is
//   looked for, not something looked through).
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <synvis/scene.hpp>
#include <synvis/status.hpp>

namespace synvis::raycast {

// What one ray found: the first opaque surface and whether a translucent one lay before it.
struct RayHit {
    int object = -1;                 // index into Scene::objects, -1 when nothing opaque was hit
    float t = 0.0f;                  // ray parameter of that hit
    bool through_translucent = false;  // a translucent surface lies between the origin and the hit
};

// A world-space axis-aligned box.
struct Bounds {
    glm::dvec3 low{0.0}, high{0.0};
    bool empty = true;
    glm::dvec3 centre() const { return 0.5 * (low + high); }
};

// An Embree ray in plain terms: the parameter range [t_near, t_far] along origin + t * direction.
struct RaySpec {
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};
    float t_near = 0.0f, t_far = 1e30f;
};

struct EmbreeSceneOptions {
    int build_threads = 2;  // Embree's own threads, for building the BVH
    // false: plain geometry, every surface opaque and whole (no cut-outs, no translucency), for
    // truths that are about geometry alone.
    bool honour_materials = true;
    // Where the float geometry's zero lies in the world: every vertex is stored as (world - origin),
    // formed in double, so a scene moved by a geocentric offset keeps float's precision where it
    // matters. Unset: the first observer's eye (the world's zero for a scene without observers).
    std::optional<glm::dvec3> origin;
};

class EmbreeScene {
public:
    // Errors: no Embree device, a scene with no triangle to hit, a texture that is missing.
    // The scene must outlive the EmbreeScene (the filter reads its meshes and textures).
    static Result<std::unique_ptr<EmbreeScene>> build(const Scene& scene, const EmbreeSceneOptions& options = {});
    ~EmbreeScene();
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    const Scene& scene() const { return scene_; }
    const std::vector<int>& targets() const { return targets_; }  // Scene::targetIndices()
    int targetSlot(int object_index) const;                       // index into targets(), -1 if none
    const Bounds& bounds(int object_index) const { return bounds_[std::size_t(object_index)]; }  // world, double
    // The world point the geometry is stored relative to (EmbreeSceneOptions::origin): a ray from a
    // world point p starts at float(p - origin()).
    const glm::dvec3& origin() const { return origin_; }
    bool hasTranslucency() const { return has_translucency_; }
    bool packetsSupported(int width) const;  // Embree's native 4-/8-/16-wide packets

    // First opaque hit in the whole scene; through_translucent as described above.
    RayHit intersect(const RaySpec& ray) const;
    // `count` rays (1..16) as one packet of `width` (1, 4, 8 or 16; 1 casts them one by one).
    void intersect(const RaySpec* rays, RayHit* hits, int count, int width) const;
    // The same against the target alone (coverage when drawn alone); target_slot indexes targets().
    void intersectTargetAlone(int target_slot, const RaySpec* rays, RayHit* hits, int count, int width) const;

    struct Impl;

private:
    explicit EmbreeScene(const Scene& scene);
    const Scene& scene_;
    std::vector<int> targets_;
    std::vector<int> target_slot_of_object_;
    std::vector<Bounds> bounds_;
    glm::dvec3 origin_{0.0};
    bool has_translucency_ = false;
    std::unique_ptr<Impl> impl_;
};

}  // namespace synvis::raycast
