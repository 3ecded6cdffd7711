#include "tests/truth/embree_truth.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <memory>
#include <thread>
#include <vector>

#include "tests/truth/pinhole_camera.hpp"

namespace synvis::truth {

namespace {

struct DeviceDeleter {
    void operator()(RTCDeviceTy* device) const { rtcReleaseDevice(device); }
};
struct SceneDeleter {
    void operator()(RTCSceneTy* scene) const { rtcReleaseScene(scene); }
};
using DevicePtr = std::unique_ptr<RTCDeviceTy, DeviceDeleter>;
using ScenePtr = std::unique_ptr<RTCSceneTy, SceneDeleter>;

// Adds the object's mesh, moved to world space (transformed in double, stored in float as GL gets
// it), under geometry ID = object index.
void addObject(RTCDevice device, RTCScene scene, const Scene& source, int object_index) {
    const Object& object = source.objects[object_index];
    const MeshData& mesh = source.meshes[object.mesh];
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.positions.size()));
    const glm::dmat4 model(object.model);
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::dvec4 world = model * glm::dvec4(glm::dvec3(mesh.positions[i]), 1.0);
        vertices[3 * i + 0] = float(world.x / world.w);
        vertices[3 * i + 1] = float(world.y / world.w);
        vertices[3 * i + 2] = float(world.z / world.w);
    }
    auto* indices = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(std::uint32_t), mesh.triangleCount()));
    std::copy(mesh.indices.begin(), mesh.indices.begin() + 3 * mesh.triangleCount(), indices);
    rtcCommitGeometry(geometry);
    rtcAttachGeometryByID(scene, geometry, unsigned(object_index));
    rtcReleaseGeometry(geometry);
}

bool validObject(const Scene& scene, const Object& object) {
    return object.mesh >= 0 && object.mesh < int(scene.meshes.size()) &&
           scene.meshes[object.mesh].triangleCount() > 0;
}

// Robust traversal: watertight along shared edges, as GL's rasterisation rules are.
ScenePtr newScene(RTCDevice device) {
    ScenePtr scene(rtcNewScene(device));
    rtcSetSceneFlags(scene.get(), RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene.get(), RTC_BUILD_QUALITY_HIGH);
    return scene;
}

// Geometry ID of the first hit, RTC_INVALID_GEOMETRY_ID when none.
unsigned firstHit(RTCScene scene, const Ray& ray, float t_near, float t_far) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit query{};
    query.ray.org_x = float(ray.origin.x);
    query.ray.org_y = float(ray.origin.y);
    query.ray.org_z = float(ray.origin.z);
    query.ray.dir_x = float(ray.direction.x);
    query.ray.dir_y = float(ray.direction.y);
    query.ray.dir_z = float(ray.direction.z);
    query.ray.tnear = t_near;
    query.ray.tfar = t_far;
    query.ray.mask = 0xFFFFFFFFu;
    query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene, &context, &query);
    return query.hit.geomID;
}

struct PartialCounts {
    std::vector<TargetTruth> targets;
};

}  // namespace

Result<TruthCounts> embreeTruth(const Scene& scene, const Observer& observer, const EmbreeTruthOptions& options) {
    DevicePtr device(rtcNewDevice("threads=2"));
    if (!device) return internalError("embree: rtcNewDevice failed: " + std::to_string(int(rtcGetDeviceError(nullptr))));

    const std::vector<int> target_objects = scene.targetIndices();
    ScenePtr whole = newScene(device.get());
    std::vector<ScenePtr> alone;  // one scene per target, holding only that target
    for (int i = 0; i < int(scene.objects.size()); ++i)
        if (validObject(scene, scene.objects[i])) addObject(device.get(), whole.get(), scene, i);
    rtcCommitScene(whole.get());
    for (int object_index : target_objects) {
        alone.push_back(newScene(device.get()));
        if (validObject(scene, scene.objects[object_index]))
            addObject(device.get(), alone.back().get(), scene, object_index);
        rtcCommitScene(alone.back().get());
    }
    if (rtcGetDeviceError(device.get()) != RTC_ERROR_NONE)
        return internalError("embree: building the scene failed: error " +
                             std::to_string(int(rtcGetDeviceError(device.get()))));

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
                unsigned front[5];
                for (int s = 0; s < 5; ++s)
                    front[s] = firstHit(whole.get(), camera.rayThrough(x + 0.5 + offsets[s][0], y + 0.5 + offsets[s][1]),
                                        t_near, t_far);
                for (std::size_t k = 0; k < target_count; ++k) {
                    const unsigned id = unsigned(target_objects[k]);
                    bool covered[5], visible[5];
                    for (int s = 0; s < 5; ++s) {
                        visible[s] = front[s] == id;
                        // Where the target is front-most in the whole scene, it surely covers alone.
                        covered[s] = visible[s] ||
                                     firstHit(alone[k].get(), camera.rayThrough(x + 0.5 + offsets[s][0],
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
