// Limits for the fuzz targets: small enough that each input takes milliseconds, so libFuzzer spends
// its time on shapes of input rather than on one legal but large scene. Hitting one is a clean error.
#pragma once
#include <synvis/scene_file.hpp>

namespace synvis::fuzzing {

inline SceneLimits smallLimits() {
    SceneLimits limits;
    limits.max_file_bytes = 1u << 20;
    limits.max_obj_file_bytes = 1u << 20;
    limits.max_texture_file_bytes = 1u << 20;
    limits.max_texture_side = 1024;
    limits.max_vertices = 1u << 18;
    limits.max_triangles = 1u << 18;
    limits.max_texture_bytes = 16u << 20;
    return limits;
}

}  // namespace synvis::fuzzing
