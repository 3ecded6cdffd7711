#include "core/counting/frame_counting.hpp"

#include "core/counting/compute_counting.hpp"
#include "core/counting/count_encoding.hpp"
#include "core/counting/mipmap_counting.hpp"
#include "core/counting/readback_counting.hpp"
#include "core/rhi/device_declaration.hpp"
#include "core/util/clock.hpp"

namespace synvis {

Status prepareReduction(rhi::Device& device, FrameResources& resources, const Reduction& reduction,
                        Algorithm algorithm) {
    if (reduction.kind == Reduction::Kind::Mipmap) return mipmapSelfTest(device, resources);
    if (reduction.kind == Reduction::Kind::Compute) {
        auto program = computeCountProgram(resources, algorithm);
        if (!program) {
            if (program.error().kind == ErrorKind::Unavailable) return program.error();
            // A driver that rejects the compute dialect cannot run this strategy: a refusal, not a crash.
            return unavailable("reduction compute cannot run here, its compute shader was rejected (" +
                               program.error().message + "); reductions that run here: pingpong:K, occlusion or cpu");
        }
    }
    return {};
}

FrameCounting::FrameCounting(rhi::Device& device, FrameResources& resources, const Reduction& reduction,
                             std::size_t targets)
    : device_(device), resources_(resources), reduction_(reduction), capacity_(targets) {}

FrameCounting::~FrameCounting() {
    const std::vector<std::uint32_t> no_histogram(compute_slots_ * kHistogramWordsPerTarget, 0);
    for (auto& pending : pending_)
        if (pending) (void)pending(no_histogram);
}

Result<std::size_t> FrameCounting::add(const CompareInputs& in, CountTimes& times, ClassImage* classes) {
    using Kind = Reduction::Kind;
    const std::size_t ticket = counts_.size();
    const auto ready = [&](Result<ClassCounts> counts) -> Result<std::size_t> {
        if (!counts) return counts.error();
        counts_.push_back(*counts);
        pending_.emplace_back();
        return ticket;
    };
    const auto later = [&](std::function<Result<ClassCounts>(const std::vector<std::uint32_t>&)> resolve) {
        counts_.emplace_back();
        pending_.push_back(std::move(resolve));
        return Result<std::size_t>(ticket);
    };
    rhi::Device& device = device_;
    if (device.declaration().compares_on_cpu) return ready(countOnCpu(device, in, times, classes));
    const bool one_pass_encoding = passesPerComparison(classBufferEncoding(device)) == 1;
    const bool gives_classes = reduction_.kind == Kind::PingPong || reduction_.kind == Kind::CopyReduce ||
                               reduction_.kind == Kind::Cpu;
    if (classes && !gives_classes) {
        // --dump-images wants every pixel's class, which queries, histograms and mipmaps never see:
        // one more compare through the class buffer gives them, outside this strategy's timings.
        CountTimes untimed;
        auto pixel_classes = countOnGpu(device, resources_, in, Reduction{Kind::Cpu, 1}, untimed, classes);
        if (!pixel_classes) return pixel_classes.error();
    }
    switch (reduction_.kind) {
        case Kind::Occlusion: {
            const auto t0 = Clock::now();
            auto issued = issueOcclusionQueries(device, resources_, in);
            if (!issued) return issued.error();
            device.finish();
            times.compare_ms += msSince(t0);  // the compare and its count are one pass
            return later([&device, issued = *issued](const std::vector<std::uint32_t>&) {
                return answerOcclusionQueries(device, issued);
            });
        }
        case Kind::Compute: {
            if (compute_slots_ >= capacity_)
                return internalError("compute reduction: more targets in the frame than histogram slots");
            const auto t0 = Clock::now();
            if (!histogram_) {
                auto buffer = resources_.storageBuffer("histogram", capacity_ * kHistogramWordsPerTarget * 4);
                if (!buffer) return buffer.error();
                histogram_ = *buffer;
                SYNVIS_TRY(device.clearStorageBuffer(histogram_));
            }
            const std::size_t slot = compute_slots_++;
            SYNVIS_TRY(dispatchComputeCount(device, resources_, in, histogram_, slot));
            device.finish();
            times.compare_ms += msSince(t0);  // classification and atomics are one dispatch
            return later([slot](const std::vector<std::uint32_t>& histogram) -> Result<ClassCounts> {
                return histogramSlotCounts(histogram, slot);
            });
        }
        case Kind::Mipmap: {
            auto pending = beginMipmapCount(device, resources_, in, times);
            if (!pending) return pending.error();
            return later([&device, pending = *pending](const std::vector<std::uint32_t>&) {
                return finishMipmapCount(device, pending);
            });
        }
        case Kind::Cpu:
            if (!classes && one_pass_encoding) {
                auto pending = beginClassReadBack(device, resources_, in, times);
                if (!pending) return pending.error();
                return later([&device, pending = *pending](const std::vector<std::uint32_t>&) {
                    return finishClassReadBack(device, pending);
                });
            }
            return ready(countOnGpu(device, resources_, in, reduction_, times, classes));
        default:
            return ready(countOnGpu(device, resources_, in, reduction_, times, classes));
    }
}

Status FrameCounting::resolve(CountTimes& times) {
    const auto t0 = Clock::now();
    std::vector<std::uint32_t> histogram;
    if (compute_slots_ > 0) {  // one read-back for every target of the frame
        histogram.resize(compute_slots_ * kHistogramWordsPerTarget);
        SYNVIS_TRY(device_.readStorageBuffer(histogram_, 0, histogram.data(), histogram.size() * 4));
    }
    for (std::size_t ticket = 0; ticket < pending_.size(); ++ticket) {
        if (!pending_[ticket]) continue;
        auto counts = pending_[ticket](histogram);
        if (!counts) return counts.error();
        counts_[ticket] = *counts;
        pending_[ticket] = nullptr;
    }
    times.reduce_ms += msSince(t0);
    return {};
}

}  // namespace synvis
