// The cpu reduction with the read-back in two halves: the compare writes the class buffer, a
// read-back of it starts at once (into a pixel buffer object where the device has them) and the
// CPU adds it up when the frame's counts are resolved.
#pragma once
#include <cstddef>
#include <cstdint>

#include "core/counting/class_counting.hpp"
#include "core/counting/count_encoding.hpp"

namespace synvis {

struct PendingReadBack {
    rhi::ReadBackId read = 0;
    CountEncoding encoding = CountEncoding::Uint32;
    bool difference = false;  // the algorithm has the colour-difference channel
};

// Compare into the class buffer, then begin reading the target's rectangle of it back. Needs a
// one-pass encoding (uint32 or float32).
Result<PendingReadBack> beginClassReadBack(rhi::Device& device, FrameResources& resources, const CompareInputs& in,
                                           CountTimes& times);
Result<ClassCounts> finishClassReadBack(rhi::Device& device, const PendingReadBack& pending);

// Adds RGBA32UI texels channel by channel in 64 bits: one plain pass over contiguous uint32
// words, which compilers turn into SIMD adds.
void sumUint32Texels(const std::uint8_t* bytes, std::size_t size, std::uint64_t sums[4]);

}  // namespace synvis
