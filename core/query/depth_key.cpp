#include "core/query/depth_key.hpp"

#include <cstring>

namespace synvis {

std::uint32_t depthKey(rhi::TextureFormat format, const std::uint8_t* texel) {
    std::uint32_t bits;
    std::memcpy(&bits, texel, 4);
    if (format == rhi::TextureFormat::DepthFloat32) return (bits & 0x80000000u) ? 0u : bits;
    return bits >> 8;  // GL_UNSIGNED_INT carries the 24-bit value in the high bits
}

}  // namespace synvis
