#include "backends/gl/pixel_rows.hpp"

#include <cstring>

namespace synvis::gl {
namespace {

std::size_t offsetOf(int x, int y, int image_width, std::size_t texel_bytes) {
    return (std::size_t(y) * std::size_t(image_width) + std::size_t(x)) * texel_bytes;
}

}  // namespace

void copyRectOut(const std::uint8_t* image, int image_width, rhi::Rect rect, std::size_t texel_bytes,
                 std::uint8_t* packed) {
    const std::size_t row = std::size_t(rect.width) * texel_bytes;
    for (int y = 0; y < rect.height; ++y)
        std::memcpy(packed + std::size_t(y) * row, image + offsetOf(rect.x, rect.y + y, image_width, texel_bytes), row);
}

void copyRectIn(const std::uint8_t* packed, rhi::Rect rect, std::size_t texel_bytes, std::uint8_t* image,
                int image_width) {
    const std::size_t row = std::size_t(rect.width) * texel_bytes;
    for (int y = 0; y < rect.height; ++y)
        std::memcpy(image + offsetOf(rect.x, rect.y + y, image_width, texel_bytes), packed + std::size_t(y) * row, row);
}

}  // namespace synvis::gl
