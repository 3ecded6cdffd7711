#include "raycast/embree_geometry.hpp"

#include <algorithm>
#include <cmath>

#include "raycast/embree_scene.hpp"

namespace synvis::raycast {

namespace {

glm::vec4 texel(const Image& image, int column, int row) {
    const int w = image.width, h = image.height;
    column = ((column % w) + w) % w;
    row = ((row % h) + h) % h;
    const std::size_t top_down_row = std::size_t(h - 1 - row);
    const std::uint8_t* p = &image.rgba[(top_down_row * std::size_t(w) + std::size_t(column)) * 4];
    return glm::vec4(p[0], p[1], p[2], p[3]) / 255.0f;
}

// The four texels and weights of a bilinear lookup.
struct Footprint {
    int i = 0, j = 0;
    float fx = 0.0f, fy = 0.0f;
};

Footprint footprint(const Image& image, float u, float v) {
    const float x = u * float(image.width) - 0.5f, y = v * float(image.height) - 0.5f;
    const float x0 = std::floor(x), y0 = std::floor(y);
    return {int(x0), int(y0), x - x0, y - y0};
}

void recordError(void* user, RTCError code, const char* message) {
    auto* last = static_cast<std::string*>(user);
    *last = "error " + std::to_string(int(code)) + (message ? std::string(": ") + message : std::string());
}

}  // namespace

float sampleAlpha(const Image& image, float u, float v) {
    const Footprint f = footprint(image, u, v);
    return (1 - f.fx) * (1 - f.fy) * texel(image, f.i, f.j).a + f.fx * (1 - f.fy) * texel(image, f.i + 1, f.j).a +
           (1 - f.fx) * f.fy * texel(image, f.i, f.j + 1).a + f.fx * f.fy * texel(image, f.i + 1, f.j + 1).a;
}

glm::vec4 sampleTexture(const Image& image, float u, float v) {
    const Footprint f = footprint(image, u, v);
    return (1 - f.fx) * (1 - f.fy) * texel(image, f.i, f.j) + f.fx * (1 - f.fy) * texel(image, f.i + 1, f.j) +
           (1 - f.fx) * f.fy * texel(image, f.i, f.j + 1) + f.fx * f.fy * texel(image, f.i + 1, f.j + 1);
}

glm::vec2 uvAt(const MeshData& mesh, const std::uint32_t* indices, unsigned primitive, float u, float v) {
    const std::uint32_t* corner = &indices[3 * std::size_t(primitive)];
    return (1.0f - u - v) * mesh.uvs[corner[0]] + u * mesh.uvs[corner[1]] + v * mesh.uvs[corner[2]];
}

bool cutAway(const SurfaceData& surface, unsigned primitive, float u, float v) {
    const glm::vec2 uv = uvAt(*surface.mesh, surface.indices, primitive, u, v);
    return surface.alpha * sampleAlpha(*surface.image, uv.x, uv.y) < surface.cutoff;
}

RTCDevice newEmbreeDevice(int threads, std::string* last_error, std::string* failure) {
    const std::string config = threads > 0 ? "threads=" + std::to_string(threads) : std::string();
    RTCDevice device = rtcNewDevice(config.empty() ? nullptr : config.c_str());
    if (!device) {
        *failure = "embree: rtcNewDevice(\"" + config + "\") failed: error " +
                   std::to_string(int(rtcGetDeviceError(nullptr)));
        return nullptr;
    }
    rtcSetDeviceErrorFunction(device, recordError, last_error);
    return device;
}

RTCScene newEmbreeScene(RTCDevice device) {
    RTCScene s = rtcNewScene(device);
    rtcSetSceneFlags(s, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(s, RTC_BUILD_QUALITY_HIGH);
    return s;
}

RTCGeometry newTriangleGeometry(RTCDevice device, const MeshData& mesh, const std::uint32_t* indices,
                                std::size_t triangles, const glm::dmat4& transform, const glm::dvec3& origin,
                                Bounds* box) {
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                 3 * sizeof(float), mesh.positions.size()));
    auto* stored_indices = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(std::uint32_t), std::max<std::size_t>(triangles, 1)));
    if (!vertices || !stored_indices) {
        rtcReleaseGeometry(geometry);
        return nullptr;
    }
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        const glm::dvec4 placed = transform * glm::dvec4(glm::dvec3(mesh.positions[v]), 1.0);
        const glm::dvec3 p = glm::dvec3(placed) / placed.w;
        const glm::dvec3 stored = p - origin;
        vertices[3 * v + 0] = float(stored.x);
        vertices[3 * v + 1] = float(stored.y);
        vertices[3 * v + 2] = float(stored.z);
        if (box) {
            box->low = box->empty ? p : glm::min(box->low, p);
            box->high = box->empty ? p : glm::max(box->high, p);
            box->empty = false;
        }
    }
    std::copy(indices, indices + std::ptrdiff_t(3 * triangles), stored_indices);
    return geometry;
}

std::string embreeVersion() {
    return std::to_string(RTC_VERSION_MAJOR) + "." + std::to_string(RTC_VERSION_MINOR) + "." +
           std::to_string(RTC_VERSION_PATCH);
}

std::string embreeIsa(RTCDevice device) {
    if (rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED)) return "AVX-512 (16-wide packets)";
    if (rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED)) return "AVX/AVX2 (8-wide packets)";
    if (rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_NATIVE_RAY4_SUPPORTED)) return "SSE (4-wide packets)";
    return "scalar";
}

}  // namespace synvis::raycast
