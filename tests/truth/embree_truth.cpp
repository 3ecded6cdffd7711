#include "tests/truth/embree_truth.hpp"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <memory>
#include <thread>
#include <vector>

#include "raycast/embree_scene.hpp"
#include "tests/truth/pinhole_camera.hpp"

namespace synvis::truth {

namespace {

// Geometry ID of the first hit (an object index), -1 when none.
int firstHit(const raycast::EmbreeScene& rays, int target_slot, const Ray& ray, float t_near, float t_far) {
    raycast::RaySpec spec;
    spec.origin = glm::vec3(glm::dvec3(ray.origin) - rays.origin());  // the scene's float space
    spec.direction = glm::vec3(ray.direction);
    spec.t_near = t_near;
    spec.t_far = t_far;
    if (target_slot < 0) return rays.intersect(spec).object;
    raycast::RayHit hit;
    rays.intersectTargetAlone(target_slot, &spec, &hit, 1, 1);
    return hit.object;
}

struct PartialCounts {
    std::vector<TargetTruth> targets;
};

}  // namespace

Result<TruthCounts> embreeTruth(const Scene& scene, const Observer& observer, const EmbreeTruthOptions& options) {
    // The library's Embree scene (raycast/, no GL) with every surface plain and opaque: this truth is
    // about geometry; materials are the hazy truth's business.
    raycast::EmbreeSceneOptions scene_options;
    scene_options.honour_materials = false;
    Result<std::unique_ptr<raycast::EmbreeScene>> built = raycast::EmbreeScene::build(scene, scene_options);
    if (!built) return built.error();
    const raycast::EmbreeScene& rays = **built;
    const std::vector<int>& target_objects = rays.targets();

    const PinholeCamera camera(observer);
    // The ray's view-axis component is 1, so its parameter is the depth GL clips at near and far.
    const float t_near = float(camera.nearDepth()), t_far = float(camera.farDepth());
    const double o = options.edge_offset_px;
    const double offsets[5][2] = {{0, 0}, {o, 0}, {-o, 0}, {0, o}, {0, -o}};
    const std::size_t target_count = target_objects.size();

    const auto countRows = [&](int first_row, int row_step, PartialCounts& out) {
        out.targets.assign(target_count, TargetTruth{});
        for (int y = first_row; y < camera.height(); y += row_step) {
            for (int x = 0; x < camera.width(); ++x) {
                int front[5];
                for (int s = 0; s < 5; ++s)
                    front[s] = firstHit(rays, -1, camera.rayThrough(x + 0.5 + offsets[s][0], y + 0.5 + offsets[s][1]),
                                        t_near, t_far);
                for (std::size_t k = 0; k < target_count; ++k) {
                    const int id = target_objects[k];
                    bool covered[5], visible[5];
                    for (int s = 0; s < 5; ++s) {
                        visible[s] = front[s] == id;
                        // Where the target is front-most in the whole scene, it surely covers alone.
                        covered[s] = visible[s] ||
                                     firstHit(rays, int(k), camera.rayThrough(x + 0.5 + offsets[s][0],
                                                                              y + 0.5 + offsets[s][1]),
                                              t_near, t_far) == id;
                    }
                    TargetTruth& t = out.targets[k];
                    t.total += covered[0] ? 1 : 0;
                    t.visible += visible[0] ? 1 : 0;
                    t.total_ambiguous += std::count(covered, covered + 5, covered[0]) != 5 ? 1 : 0;
                    t.visible_ambiguous += std::count(visible, visible + 5, visible[0]) != 5 ? 1 : 0;
                }
            }
        }
    };

    const int thread_count = std::clamp(options.threads, 1, 2);
    std::vector<PartialCounts> partial(static_cast<std::size_t>(thread_count));
    std::vector<std::thread> workers;
    for (int i = 1; i < thread_count; ++i) workers.emplace_back(countRows, i, thread_count, std::ref(partial[i]));
    countRows(0, thread_count, partial[0]);
    for (std::thread& w : workers) w.join();

    TruthCounts counts;
    counts.width = camera.width();
    counts.height = camera.height();
    for (std::size_t k = 0; k < target_count; ++k) {
        TargetTruth t;
        t.name = scene.objects[target_objects[k]].name;
        for (const PartialCounts& p : partial) {
            t.total += p.targets[k].total;
            t.visible += p.targets[k].visible;
            t.total_ambiguous += p.targets[k].total_ambiguous;
            t.visible_ambiguous += p.targets[k].visible_ambiguous;
        }
        counts.targets.push_back(t);
    }
    return counts;
}

}  // namespace synvis::truth
