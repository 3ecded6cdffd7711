// The mipmap reduction: the compare writes 0/1 per class (and the colour difference, 0..255) into
// an RGBA32F texture of power-of-two size, zero-padded beyond the target's rectangle, and
// glGenerateMipmap averages it. A texel of level L holds (sum of its 2^L x 2^L footprint) / area,
// so texel * area is the footprint's count: exact in fp32 while that sum stays at or below 2^24.
// The GPU therefore stops at the deepest level where a footprint cannot pass 2^24 (1 per pixel:
// 4096 x 4096 pixels; 255 per pixel for hazy's colour difference: 256 x 256) and the CPU adds that
// level's texels in 64 bits. Drivers are known to average NPOT and float mipmaps inexactly, hence
// the power-of-two padding and a self-test once per device before the strategy is used.
#pragma once
#include <cstdint>

#include "core/counting/class_counting.hpp"

namespace synvis {

struct MipmapPlan {
    int width = 1, height = 1;       // the padded power-of-two texture
    int level = 0;                   // the level read back
    int level_width = 1, level_height = 1;
    std::uint64_t footprint = 1;     // pixels of level 0 per texel of that level
};

// The texture and the level to read for a w x h rectangle whose pixels add at most
// `max_per_pixel` to a channel (1 for classes, 255 with the colour difference).
MipmapPlan planMipmap(int width, int height, std::uint64_t max_per_pixel);

// The exact sum of read-back RGBA32F texels of `plan`'s level, channel by channel; an error
// where a texel times the footprint is not an integer (the driver's averaging was not exact).
Status sumMipmapTexels(const MipmapPlan& plan, const std::uint8_t* bytes, std::size_t size, std::uint64_t sums[4]);

struct PendingMipmap {
    rhi::ReadBackId read = 0;
    MipmapPlan plan;
    bool difference = false;
};

// Compare into the padded texture, generate its mipmaps, begin reading the planned level.
Result<PendingMipmap> beginMipmapCount(rhi::Device& device, FrameResources& resources, const CompareInputs& in,
                                       CountTimes& times);
Result<ClassCounts> finishMipmapCount(rhi::Device& device, const PendingMipmap& pending);

// Known patterns (511x509, 1000x3, 3x1000, 1x1, each padded) through the same path, compared
// with sums computed here; remembered per device. An Unavailable error says why the strategy
// cannot be used here.
Status mipmapSelfTest(rhi::Device& device, FrameResources& resources);

}  // namespace synvis
