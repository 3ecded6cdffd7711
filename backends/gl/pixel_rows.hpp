// Copying a rectangle of rows between a whole image and tightly packed rows (both bottom-up), for
// back ends that keep or read whole images where a read-back asks for part of one.
#pragma once
#include <cstddef>
#include <cstdint>

#include "core/rhi/rhi.hpp"

namespace synvis::gl {

// `rect` of an image `image_width` texels wide into packed rows at `packed`.
void copyRectOut(const std::uint8_t* image, int image_width, rhi::Rect rect, std::size_t texel_bytes,
                 std::uint8_t* packed);
// Packed rows into `rect` of an image `image_width` texels wide.
void copyRectIn(const std::uint8_t* packed, rhi::Rect rect, std::size_t texel_bytes, std::uint8_t* image,
                int image_width);

}  // namespace synvis::gl
