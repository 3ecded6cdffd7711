#include "core/counting/compute_counting.hpp"

namespace synvis {

Result<rhi::ProgramId> computeCountProgram(FrameResources& resources, Algorithm algorithm) {
    return resources.computeProgram({"encode_atomic", needsOf(algorithm).compare_shader, "count_compute"});
}

Status dispatchComputeCount(rhi::Device& device, FrameResources& resources, const CompareInputs& in,
                            rhi::BufferId buffer, std::size_t slot) {
    auto program = computeCountProgram(resources, in.algorithm);
    if (!program) return program.error();
    // The compare's inputs are the full-screen pass's: the same textures and uniforms.
    const rhi::FullscreenPassDesc compare =
        comparePass(in, *program, 0, std::string(algorithmName(in.algorithm)) + " compute count");
    rhi::ComputePassDesc pass;
    pass.label = compare.label;
    pass.program = *program;
    pass.groups_x = (in.rect.width + kComputeTile - 1) / kComputeTile;
    pass.groups_y = (in.rect.height + kComputeTile - 1) / kComputeTile;
    pass.textures = compare.textures;
    pass.uniforms = compare.uniforms;
    pass.uniforms.push_back(rhi::Uniform::ivec2("u_rect_size", in.rect.width, in.rect.height));
    pass.uniforms.push_back(rhi::Uniform::ints("u_slot", int(slot)));
    pass.buffers = {{0, buffer}};
    pass.pixels = in.rect.area();
    return device.dispatchCompute(pass);
}

ClassCounts histogramSlotCounts(const std::vector<std::uint32_t>& words, std::size_t slot) {
    const std::uint32_t* w = &words[slot * kHistogramWordsPerTarget];
    const auto channel = [&](int c) { return std::uint64_t(w[c]) | (std::uint64_t(w[c + 4]) << 32); };
    return ClassCounts{channel(0), channel(1), channel(2), channel(3)};
}

}  // namespace synvis
