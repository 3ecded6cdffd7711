// A read-back depth texel as an ordered integer, so the CPU compare (classifyPixel) tells "same
// depth" from "other depth" with one integer gap whatever format the device draws depth in.
#pragma once
#include <cstdint>

#include "core/rhi/rhi.hpp"

namespace synvis {

// Depth24 (read as GL_UNSIGNED_INT): the 24-bit window depth, in units of 1 / (2^24 - 1).
// DepthFloat32: the float's IEEE bit pattern, which for depths >= 0 orders as the floats do, one
// step a ULP (-0 and anything negative, which depth never is, as 0).
std::uint32_t depthKey(rhi::TextureFormat format, const std::uint8_t* texel);

}  // namespace synvis
