#include "core/scene/image_io.hpp"

#include "core/scene/image_guards.hpp"
#include "core/scene/input_limits.hpp"

#include <cstring>
#include <limits>
#include <vector>

// Debian's libstb.so already carries the stb_image and stb_image_write implementations, so the
// headers are included for their declarations only (no STB_*_IMPLEMENTATION here).
#include <stb_image.h>
#include <stb_image_write.h>

namespace synvis {
namespace {

Status checkSize(const std::string& path, int width, int height, const void* pixels) {
    if (width <= 0 || height <= 0)
        return badInput(path + ": cannot write PNG of size " + std::to_string(width) + "x" +
                        std::to_string(height) + ": expected positive width and height");
    if (std::size_t(width) * 4 > std::size_t(std::numeric_limits<int>::max()) / std::size_t(height))
        return badInput(path + ": cannot write PNG of size " + std::to_string(width) + "x" +
                        std::to_string(height) + ": too large");
    if (!pixels) return badInput(path + ": cannot write PNG: no pixel data");
    return {};
}

}  // namespace

Result<Image> loadImageRgba8(const std::string& path, const SceneLimits& limits) {
    Result<std::string> read =
        readWholeFile(path, "texture", limits.max_texture_file_bytes, "SceneLimits::max_texture_file_bytes");
    if (!read) return read.error();
    return decodeImageRgba8(*read, path, limits);
}

Result<Image> decodeImageRgba8(const std::string& file, const std::string& path, const SceneLimits& limits) {
    if (file.empty()) return badInput(path + ": image file is empty");
    const auto* bytes = reinterpret_cast<const stbi_uc*>(file.data());
    if (file.size() > std::size_t(std::numeric_limits<int>::max()))
        return badInput(path + ": image file too large for the image decoder (2 GiB at most)");
    const int size = int(file.size());
    if (const std::string why = whyStbCannotDecode(file); !why.empty())
        return badInput(path + ": not a readable image: " + why);

    // The header's size is checked before anything is decoded: a small PNG may claim 65536 x 65536.
    int width = 0, height = 0, channels_in_file = 0;
    if (!stbi_info_from_memory(bytes, size, &width, &height, &channels_in_file)) {
        const char* why = stbi_failure_reason();
        return badInput(path + ": not a readable image: " + (why ? why : "unknown error"));
    }
    // stb's PNM reader accepts a header of 0 x 0 (found by fuzz_image): nothing a texture can be.
    if (width <= 0 || height <= 0)
        return badInput(path + ": the image is " + std::to_string(width) + "x" + std::to_string(height) +
                        "; expected at least 1x1 texels");
    const std::uint64_t decoded = std::uint64_t(width) * std::uint64_t(height) * 4u;
    if (width > limits.max_texture_side || height > limits.max_texture_side)
        return badInput(path + ": the image is " + std::to_string(width) + "x" + std::to_string(height) +
                        "; textures have at most " + std::to_string(limits.max_texture_side) +
                        " texels a side (SceneLimits::max_texture_side)");
    if (decoded > limits.max_texture_bytes)
        return badInput(path + ": the image is " + std::to_string(width) + "x" + std::to_string(height) + ", " +
                        std::to_string(decoded) + " bytes decoded; the limit is " +
                        std::to_string(limits.max_texture_bytes) + " (SceneLimits::max_texture_bytes)");

    // Another part of the program may have asked stb for bottom-up loading; rows here are top-down.
    stbi_set_flip_vertically_on_load_thread(0);
    stbi_uc* pixels = stbi_load_from_memory(bytes, size, &width, &height, &channels_in_file, 4);
    if (!pixels) {
        const char* why = stbi_failure_reason();
        return badInput(path + ": not a readable image: " + (why ? why : "unknown error"));
    }
    Image image;
    image.path = path;
    image.width = width;
    image.height = height;
    image.rgba.assign(pixels, pixels + std::size_t(width) * std::size_t(height) * 4);
    stbi_image_free(pixels);
    return image;
}

Status writePngRgba8TopDown(const std::string& path, int width, int height,
                            const std::uint8_t* rgba_top_down_rows) {
    SYNVIS_TRY(checkSize(path, width, height, rgba_top_down_rows));
    errno = 0;
    if (!stbi_write_png(path.c_str(), width, height, 4, rgba_top_down_rows, width * 4)) {
        const int err = errno;
        return badInput(path + ": cannot write PNG" +
                        (err ? std::string(": ") + std::strerror(err) : std::string()));
    }
    return {};
}

Status writePngRgba8(const std::string& path, int width, int height,
                     const std::uint8_t* rgba_bottom_up_rows) {
    SYNVIS_TRY(checkSize(path, width, height, rgba_bottom_up_rows));
    // Flipped into a copy rather than with stbi_flip_vertically_on_write, a process-wide flag.
    const std::size_t row_bytes = std::size_t(width) * 4;
    std::vector<std::uint8_t> top_down(row_bytes * std::size_t(height));
    for (int row = 0; row < height; ++row)
        std::memcpy(top_down.data() + std::size_t(row) * row_bytes,
                    rgba_bottom_up_rows + std::size_t(height - 1 - row) * row_bytes, row_bytes);
    return writePngRgba8TopDown(path, width, height, top_down.data());
}

}  // namespace synvis
