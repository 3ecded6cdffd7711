#include "core/counting/readback_counting.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

#include "core/util/clock.hpp"

namespace synvis {

void sumUint32Texels(const std::uint8_t* bytes, std::size_t size, std::uint64_t sums[4]) {
    // Blocks of words copied out first keep the loop free of aliasing and alignment questions.
    constexpr std::size_t kBlockTexels = 256;
    std::uint32_t block[kBlockTexels * 4];
    std::uint64_t s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    const std::size_t texels = size / 16;
    for (std::size_t first = 0; first < texels; first += kBlockTexels) {
        const std::size_t n = std::min(kBlockTexels, texels - first);
        std::memcpy(block, bytes + first * 16, n * 16);
        for (std::size_t i = 0; i < n; ++i) {
            s0 += block[4 * i];
            s1 += block[4 * i + 1];
            s2 += block[4 * i + 2];
            s3 += block[4 * i + 3];
        }
    }
    sums[0] += s0;
    sums[1] += s1;
    sums[2] += s2;
    sums[3] += s3;
}

Result<PendingReadBack> beginClassReadBack(rhi::Device& device, FrameResources& resources, const CompareInputs& in,
                                           CountTimes& times) {
    const CountEncoding encoding = classBufferEncoding(device);
    if (passesPerComparison(encoding) != 1)
        return internalError("a deferred class read-back needs a one-pass count encoding, not " +
                             std::string(countEncodingName(encoding)));
    const AlgorithmNeeds needs = needsOf(in.algorithm);
    auto compare = resources.program({encodeShaderName(encoding), needs.compare_shader},
                                     {{countOutputType(encoding), "o_counts"}});
    if (!compare) return compare.error();
    const rhi::TextureFormat format = countFormat(encoding);
    auto class_target = resources.target(
        {"classes", in.width, in.height, {{format, rhi::AttachmentRole::ShaderOutput}}, false});
    if (!class_target) return class_target.error();
    const auto t_compare = Clock::now();
    SYNVIS_TRY(device.drawFullscreen(*class_target,
                                     comparePass(in, *compare, 0, std::string(algorithmName(in.algorithm)) + " compare")));
    device.finish();
    times.compare_ms += msSince(t_compare);
    const auto t_read = Clock::now();
    auto read = device.beginReadTexture(device.attachment(*class_target, 0), 0,
                                        {0, 0, in.rect.width, in.rect.height}, format);
    if (!read) return read.error();
    times.reduce_ms += msSince(t_read);
    return PendingReadBack{*read, encoding, needs.classes > 3};
}

Result<ClassCounts> finishClassReadBack(rhi::Device& device, const PendingReadBack& pending) {
    std::uint64_t sums[4] = {0, 0, 0, 0};
    SYNVIS_TRY(device.takeReadBack(pending.read, [&](const std::uint8_t* bytes, std::size_t size) {
        if (pending.encoding == CountEncoding::Uint32) {
            sumUint32Texels(bytes, size, sums);
        } else {
            const ChannelSums s = sumCountTexels(pending.encoding, std::vector<std::uint8_t>(bytes, bytes + size));
            for (int c = 0; c < 4; ++c) sums[c] = s.channel[c];
        }
    }));
    return ClassCounts{sums[0], sums[1], sums[2], pending.difference ? sums[3] : 0};
}

}  // namespace synvis
