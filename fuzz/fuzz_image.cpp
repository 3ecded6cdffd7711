// Image file bytes into an RGBA8 Image: exactly width x height x 4 bytes within the limits, or a
// BadInput error; a header's claim is checked before stb decodes the pixels.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/scene/image_io.hpp"
#include "fuzz/fuzz_limits.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const synvis::SceneLimits limits = synvis::fuzzing::smallLimits();
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    synvis::Result<synvis::Image> image = synvis::decodeImageRgba8(bytes, "fuzz.png", limits);
    if (!image) {
        if (image.error().kind != synvis::ErrorKind::BadInput || image.error().message.empty()) std::abort();
        return 0;
    }
    if (image->width <= 0 || image->height <= 0 || image->width > limits.max_texture_side ||
        image->height > limits.max_texture_side)
        std::abort();
    if (image->rgba.size() != std::size_t(image->width) * std::size_t(image->height) * 4) std::abort();
    return 0;
}
