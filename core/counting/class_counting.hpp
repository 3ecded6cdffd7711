// Turning one target's comparison into counts: on the GPU (compare shader + reduction) or on
// the CPU (read the renders back and classify each pixel).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <synvis/reduction.hpp>

#include "core/counting/count_encoding.hpp"
#include "core/query/pixel_compare.hpp"
#include "core/query/frame_resources.hpp"
#include "core/rhi/rhi.hpp"

namespace synvis {

struct ClassCounts {
    std::uint64_t covered = 0, visible = 0, hazy = 0;
    std::uint64_t difference_sum = 0;  // over hazy pixels, in 1/255 units
};

// What the compare reads for one target. Textures are 0 where the algorithm needs none.
struct CompareInputs {
    Algorithm algorithm = Algorithm::FalseColor;
    std::uint32_t target_id = 0;
    rhi::Rect rect;  // the target's screen rectangle; everything outside is not the target's
    int width = 0, height = 0;
    rhi::TextureId scene_color = 0, scene_id = 0, target_color = 0, target_id_texture = 0;
    rhi::TextureId scene_depth = 0, target_depth = 0;
};

struct CountTimes {
    double compare_ms = 0, reduce_ms = 0;
};

// Per-pixel classes over the rectangle (row-major, bottom-up), kept only when asked for
// (for --dump-images).
using ClassImage = std::vector<PixelClass>;

// The encoding of the device's class buffer: the best the context's caps allow (integer, then
// float, then RGBA8 digits) among those the device declares it holds.
CountEncoding classBufferEncoding(const rhi::Device& device);

// The GPU way: compare shader into the class buffer, then PingPong, CopyReduce or Cpu reduction.
Result<ClassCounts> countOnGpu(rhi::Device& device, FrameResources& resources, const CompareInputs& in,
                               const Reduction& reduction, CountTimes& times, ClassImage* classes);

// The compare pass for one target: output texel (0,0) holds the class of the rectangle's
// lower-left pixel; `pass_class` picks the class where an encoding counts one class per pass.
rhi::FullscreenPassDesc comparePass(const CompareInputs& in, rhi::ProgramId program, int pass_class,
                                    const std::string& label);

// Occlusion queries in two halves, so a frame issues every target's queries and waits once:
// issue draws each class's compare inside a query; answer waits for them (in issue order).
struct PendingOcclusion {
    std::vector<rhi::SampleQueryId> queries;  // covered, visible, hazy, then the difference's bits
};
Result<PendingOcclusion> issueOcclusionQueries(rhi::Device& device, FrameResources& resources, const CompareInputs& in);
Result<ClassCounts> answerOcclusionQueries(rhi::Device& device, const PendingOcclusion& pending);

// The CPU way, for devices without shaders: read the renders back and classify each pixel.
Result<ClassCounts> countOnCpu(rhi::Device& device, const CompareInputs& in, CountTimes& times, ClassImage* classes);

}  // namespace synvis
