// How per-pixel classes are stored while the GPU adds them up, and where each stays exact.
#pragma once
#include <cstdint>
#include <vector>

#include "core/rhi/caps.hpp"
#include "core/rhi/rhi.hpp"

namespace synvis {

enum class CountEncoding {
    Uint32,      // RGBA32UI, one channel per class: exact to 2^32 - 1 per texel
    Float32,     // RGBA32F, one channel per class: exact to 2^24 per texel (see maxReductionSteps)
    Rgba8Digits  // RGBA8, one class per pass as four base-256 digits: exact to 2^32 - 1, no float needed
};

// Integer textures where there are any, else float, else RGBA8 digits (GL 2.x without ARB_texture_float).
CountEncoding chooseCountEncoding(const Caps& caps);
const char* countEncodingName(CountEncoding encoding);  // "uint32", "float32", "rgba8-digits"

rhi::TextureFormat countFormat(CountEncoding encoding);
const char* encodeShaderName(CountEncoding encoding);  // shaders/encode_*.glsl
const char* reduceShaderName(CountEncoding encoding);  // shaders/reduce_*.glsl
const char* countOutputType(CountEncoding encoding);   // "uvec4" or "vec4"
int passesPerComparison(CountEncoding encoding);       // 1, or 3 for digits (covered, visible, hazy)

// Quarter-area steps after which one texel may hold more than the encoding counts exactly:
// 12 for fp32 (4^12 = 2^24 pixels per texel), effectively unlimited for the 32-bit ones.
int maxReductionSteps(CountEncoding encoding);

// Adds up read-back texels in 64 bits. For Uint32/Float32 channel c is class c; for digits
// each texel is one 32-bit number (the class of that pass), returned in channel 0.
struct ChannelSums {
    std::uint64_t channel[4] = {0, 0, 0, 0};
};
ChannelSums sumCountTexels(CountEncoding encoding, const std::vector<std::uint8_t>& texels);

}  // namespace synvis
