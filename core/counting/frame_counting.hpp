// Counting every target of one frame. Some strategies answer per target at once (pingpong,
// copy-reduce, cpu on the CPU back end, anything with --dump-images); the others leave an answer
// pending and the frame resolves them together after its last target: occlusion queries are
// issued for every class and target and read once, compute adds every target into one histogram
// read back once (a few bytes per target), and cpu / mipmap read-backs run through pixel buffer
// objects while the next target is drawn.
#pragma once
#include <cstddef>
#include <functional>
#include <vector>

#include "core/counting/class_counting.hpp"

namespace synvis {

// What a reduction needs checked or built before a frame uses it (the mipmap self-test, the
// compute program): an Unavailable error names what is missing here and what to use instead.
Status prepareReduction(rhi::Device& device, FrameResources& resources, const Reduction& reduction,
                        Algorithm algorithm);

class FrameCounting {
public:
    // At most `targets` targets are added in one frame (the compute histogram's slots).
    FrameCounting(rhi::Device& device, FrameResources& resources, const Reduction& reduction, std::size_t targets);
    // A frame that failed half-way still takes its pending answers, so the device's queries and
    // read-back buffers are free for the next frame.
    ~FrameCounting();
    FrameCounting(const FrameCounting&) = delete;
    FrameCounting& operator=(const FrameCounting&) = delete;

    // Starts counting one target; `classes` (for --dump-images) asks for the per-pixel classes,
    // which only the synchronous strategies give. Returns the ticket for counts().
    Result<std::size_t> add(const CompareInputs& in, CountTimes& times, ClassImage* classes);
    // Waits for every pending answer (one wait per frame); times go to reduce.
    Status resolve(CountTimes& times);
    const ClassCounts& counts(std::size_t ticket) const { return counts_[ticket]; }

private:
    rhi::Device& device_;
    FrameResources& resources_;
    Reduction reduction_;
    std::size_t capacity_;
    rhi::BufferId histogram_ = 0;  // compute: created and cleared on first use in the frame
    std::size_t compute_slots_ = 0;
    std::vector<ClassCounts> counts_;
    std::vector<std::function<Result<ClassCounts>(const std::vector<std::uint32_t>& histogram)>> pending_;
};

}  // namespace synvis
