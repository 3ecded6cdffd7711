// The compute reduction (GL 4.3): one dispatch per target classifies every pixel of the target's
// rectangle with the algorithm's own compare shader and adds the classes into that target's slot
// of a histogram buffer with atomics. The whole frame's histogram is read back once.
#pragma once
#include <cstdint>
#include <vector>

#include "core/counting/class_counting.hpp"

namespace synvis {

constexpr int kComputeTile = 16;                    // shaders/count_compute.glsl's local size
constexpr std::size_t kHistogramWordsPerTarget = 8;  // 4 low words, then 4 high words (64 bits each)

// The compute program for an algorithm: encode_atomic + its compare shader + count_compute.
Result<rhi::ProgramId> computeCountProgram(FrameResources& resources, Algorithm algorithm);

// Dispatches one target's classification into `slot` of the histogram `buffer`.
Status dispatchComputeCount(rhi::Device& device, FrameResources& resources, const CompareInputs& in,
                            rhi::BufferId buffer, std::size_t slot);

// The counts of `slot` from the read-back histogram words.
ClassCounts histogramSlotCounts(const std::vector<std::uint32_t>& words, std::size_t slot);

}  // namespace synvis
