#include "core/scene/heightfield.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/scene/image_guards.hpp"
#include "core/scene/input_limits.hpp"

// Debian's libstb.so carries the implementation (see image_io.cpp): declarations only here.
#include <stb_image.h>

namespace synvis {

MeshData makeHeightfield(const std::vector<std::uint16_t>& samples, int width, int height, double max_value,
                         const HeightfieldShape& shape) {
    MeshData mesh;
    mesh.name = "heightfield";
    const auto w = std::size_t(width), h = std::size_t(height);
    auto x = [&](std::size_t i) { return -0.5 * shape.size_x + double(i) * shape.size_x / double(width - 1); };
    auto z = [&](std::size_t j) { return -0.5 * shape.size_z + double(j) * shape.size_z / double(height - 1); };
    auto y = [&](std::size_t i, std::size_t j) {
        return shape.low + (shape.high - shape.low) * double(samples[j * w + i]) / max_value;
    };
    mesh.positions.reserve(w * h);
    mesh.normals.reserve(w * h);
    mesh.uvs.reserve(w * h);
    for (std::size_t j = 0; j < h; ++j) {
        for (std::size_t i = 0; i < w; ++i) {
            mesh.positions.push_back(glm::vec3(float(x(i)), float(y(i, j)), float(z(j))));
            // Central differences, one-sided at the edges.
            const std::size_t i0 = i > 0 ? i - 1 : i, i1 = i + 1 < w ? i + 1 : i;
            const std::size_t j0 = j > 0 ? j - 1 : j, j1 = j + 1 < h ? j + 1 : j;
            const double dydx = (y(i1, j) - y(i0, j)) / (x(i1) - x(i0));
            const double dydz = (y(i, j1) - y(i, j0)) / (z(j1) - z(j0));
            mesh.normals.push_back(glm::vec3(glm::normalize(glm::dvec3(-dydx, 1.0, -dydz))));
            mesh.uvs.push_back(glm::vec2(float(double(i) / double(width - 1)), float(1.0 - double(j) / double(height - 1))));
        }
    }
    mesh.indices.reserve((w - 1) * (h - 1) * 6);
    for (std::size_t j = 0; j + 1 < h; ++j) {
        for (std::size_t i = 0; i + 1 < w; ++i) {
            const auto a = std::uint32_t(j * w + i);  // (i, j)
            const auto b = a + 1;                      // (i + 1, j)
            const auto c = std::uint32_t(a + w);       // (i, j + 1)
            const auto d = c + 1;                      // (i + 1, j + 1)
            // Split along b-c; (a, c, b) and (b, c, d) are counter-clockwise seen from +y.
            mesh.indices.insert(mesh.indices.end(), {a, c, b, b, c, d});
        }
    }
    return mesh;
}

Result<MeshData> loadHeightfield(const std::string& path, const HeightfieldShape& shape, const SceneLimits& limits,
                                 const std::function<Status(std::uint64_t, std::uint64_t)>& spend) {
    Result<std::string> file = readWholeFile(path, "heightfield image", limits.max_texture_file_bytes,
                                             "SceneLimits::max_texture_file_bytes");
    if (!file) return file.error();
    if (file->empty()) return badInput(path + ": the heightfield image is empty");
    if (file->size() > std::size_t(std::numeric_limits<int>::max()))
        return badInput(path + ": the heightfield image is too large for the image decoder (2 GiB at most)");
    if (const std::string why = whyStbCannotDecode(*file); !why.empty())
        return badInput(path + ": not a readable image: " + why);
    const auto* bytes = reinterpret_cast<const stbi_uc*>(file->data());
    const int size = int(file->size());
    int width = 0, height = 0, channels = 0;
    if (!stbi_info_from_memory(bytes, size, &width, &height, &channels)) {
        const char* why = stbi_failure_reason();
        return badInput(path + ": not a readable image: " + (why ? why : "unknown error"));
    }
    if (channels != 1)
        return badInput(path + ": expected a greyscale PNG (one channel of 8 or 16 bits), got " + std::to_string(channels) +
                        " channels" + (channels == 2 ? " (grey and alpha)" : " (colour)"));
    if (width < 2 || height < 2)
        return badInput(path + ": the heightfield image is " + std::to_string(width) + "x" + std::to_string(height) +
                        "; expected at least 2x2 samples");
    if (width > limits.max_texture_side || height > limits.max_texture_side)
        return badInput(path + ": the heightfield image is " + std::to_string(width) + "x" + std::to_string(height) +
                        "; heightfields have at most " + std::to_string(limits.max_texture_side) +
                        " samples a side (SceneLimits::max_texture_side)");
    const std::uint64_t vertices = std::uint64_t(width) * std::uint64_t(height);
    SYNVIS_TRY(spend(vertices, 2 * std::uint64_t(width - 1) * std::uint64_t(height - 1)));

    const bool sixteen = stbi_is_16_bit_from_memory(bytes, size) != 0;
    stbi_set_flip_vertically_on_load_thread(0);  // rows top-down: row 0 is the first in the file
    int w = 0, h = 0, c = 0;
    std::vector<std::uint16_t> samples;
    if (sixteen) {
        stbi_us* pixels = stbi_load_16_from_memory(bytes, size, &w, &h, &c, 1);
        if (!pixels) {
            const char* why = stbi_failure_reason();
            return badInput(path + ": not a readable image: " + (why ? why : "unknown error"));
        }
        samples.assign(pixels, pixels + std::size_t(w) * std::size_t(h));
        stbi_image_free(pixels);
    } else {
        stbi_uc* pixels = stbi_load_from_memory(bytes, size, &w, &h, &c, 1);
        if (!pixels) {
            const char* why = stbi_failure_reason();
            return badInput(path + ": not a readable image: " + (why ? why : "unknown error"));
        }
        samples.assign(pixels, pixels + std::size_t(w) * std::size_t(h));
        stbi_image_free(pixels);
    }
    if (w != width || h != height)
        return badInput(path + ": the heightfield image decoded to " + std::to_string(w) + "x" + std::to_string(h) +
                        ", not the " + std::to_string(width) + "x" + std::to_string(height) + " its header says");
    MeshData mesh = makeHeightfield(samples, width, height, sixteen ? 65535.0 : 255.0, shape);
    for (const glm::vec3& p : mesh.positions)
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            return badInput(path + ": the heightfield's vertices leave float's range (size and height too large)");
    return mesh;
}

}  // namespace synvis
