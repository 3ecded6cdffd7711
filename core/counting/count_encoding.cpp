#include "core/counting/count_encoding.hpp"

#include <cstring>

namespace synvis {

CountEncoding chooseCountEncoding(const Caps& caps) {
    if (caps.texture_integer && caps.glsl_330) return CountEncoding::Uint32;
    if (caps.texture_float) return CountEncoding::Float32;
    return CountEncoding::Rgba8Digits;
}

const char* countEncodingName(CountEncoding e) {
    switch (e) {
        case CountEncoding::Uint32: return "uint32";
        case CountEncoding::Float32: return "float32";
        case CountEncoding::Rgba8Digits: return "rgba8-digits";
    }
    return "?";
}

rhi::TextureFormat countFormat(CountEncoding e) {
    switch (e) {
        case CountEncoding::Uint32: return rhi::TextureFormat::RGBA32UI;
        case CountEncoding::Float32: return rhi::TextureFormat::RGBA32F;
        case CountEncoding::Rgba8Digits: return rhi::TextureFormat::RGBA8;
    }
    return rhi::TextureFormat::RGBA8;
}

const char* encodeShaderName(CountEncoding e) {
    switch (e) {
        case CountEncoding::Uint32: return "encode_uint";
        case CountEncoding::Float32: return "encode_float";
        case CountEncoding::Rgba8Digits: return "encode_digits";
    }
    return "";
}

const char* reduceShaderName(CountEncoding e) {
    switch (e) {
        case CountEncoding::Uint32: return "reduce_uint";
        case CountEncoding::Float32: return "reduce_float";
        case CountEncoding::Rgba8Digits: return "reduce_digits";
    }
    return "";
}

const char* countOutputType(CountEncoding e) { return e == CountEncoding::Uint32 ? "uvec4" : "vec4"; }

int passesPerComparison(CountEncoding e) { return e == CountEncoding::Rgba8Digits ? 3 : 1; }

int maxReductionSteps(CountEncoding e) { return e == CountEncoding::Float32 ? 12 : 1 << 30; }

ChannelSums sumCountTexels(CountEncoding e, const std::vector<std::uint8_t>& texels) {
    ChannelSums s;
    switch (e) {
        case CountEncoding::Uint32:
            for (std::size_t i = 0; i + 16 <= texels.size(); i += 16) {
                std::uint32_t v[4];
                std::memcpy(v, &texels[i], 16);
                for (int c = 0; c < 4; ++c) s.channel[c] += v[c];
            }
            break;
        case CountEncoding::Float32:
            for (std::size_t i = 0; i + 16 <= texels.size(); i += 16) {
                float v[4];
                std::memcpy(v, &texels[i], 16);
                for (int c = 0; c < 4; ++c) s.channel[c] += std::uint64_t(v[c]);  // exact integers <= 2^24
            }
            break;
        case CountEncoding::Rgba8Digits:
            for (std::size_t i = 0; i + 4 <= texels.size(); i += 4)
                s.channel[0] += std::uint64_t(texels[i]) | (std::uint64_t(texels[i + 1]) << 8) |
                                (std::uint64_t(texels[i + 2]) << 16) | (std::uint64_t(texels[i + 3]) << 24);
            break;
    }
    return s;
}

}  // namespace synvis
