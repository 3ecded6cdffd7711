#include "core/counting/mipmap_counting.hpp"
#include "core/util/clock.hpp"

#include <chrono>
#include <cmath>
#include <cstring>

namespace synvis {
namespace {

constexpr std::uint64_t kFloatExactLimit = std::uint64_t(1) << 24;  // fp32 integers are exact to here

int powerOfTwoAtLeast(int n) {
    int p = 1;
    while (p < n) p *= 2;
    return p;
}

rhi::RenderTargetDesc mipmapTarget(const MipmapPlan& plan) {
    return {"mipmap-classes", plan.width, plan.height,
            {{rhi::TextureFormat::RGBA32F, rhi::AttachmentRole::ShaderOutput}}, false};
}

// Generate the mipmaps of the drawn texture and begin reading the planned level.
Result<rhi::ReadBackId> reduceAndRead(rhi::Device& device, rhi::TextureId texture, const MipmapPlan& plan) {
    SYNVIS_TRY(device.generateMipmaps(texture));
    return device.beginReadTexture(texture, plan.level, {0, 0, plan.level_width, plan.level_height},
                                   rhi::TextureFormat::RGBA32F);
}

}  // namespace

MipmapPlan planMipmap(int width, int height, std::uint64_t max_per_pixel) {
    MipmapPlan plan;
    plan.width = powerOfTwoAtLeast(width);
    plan.height = powerOfTwoAtLeast(height);
    for (int level = 0;; ++level) {
        const int lw = std::max(1, plan.width >> level), lh = std::max(1, plan.height >> level);
        const std::uint64_t footprint = std::uint64_t(plan.width / lw) * std::uint64_t(plan.height / lh);
        if (footprint * max_per_pixel > kFloatExactLimit) break;
        plan.level = level;
        plan.level_width = lw;
        plan.level_height = lh;
        plan.footprint = footprint;
        if (lw == 1 && lh == 1) break;  // the top of the pyramid
    }
    return plan;
}

Status sumMipmapTexels(const MipmapPlan& plan, const std::uint8_t* bytes, std::size_t size, std::uint64_t sums[4]) {
    const double area = double(plan.footprint);  // a power of two: the product below is exact
    for (std::size_t i = 0; i + 16 <= size; i += 16) {
        float v[4];
        std::memcpy(v, bytes + i, 16);
        for (int c = 0; c < 4; ++c) {
            const double count = double(v[c]) * area;
            if (!(count >= 0.0) || count != std::floor(count))
                return glFailure("mipmap reduction: level " + std::to_string(plan.level) + " of a " +
                                 std::to_string(plan.width) + "x" + std::to_string(plan.height) +
                                 " texture holds " + std::to_string(v[c]) + ", which times " +
                                 std::to_string(plan.footprint) +
                                 " pixels is no whole count: this driver's glGenerateMipmap is not exact "
                                 "(reductions that run here: pingpong:K or compute)");
            sums[c] += std::uint64_t(count);
        }
    }
    return {};
}

Result<PendingMipmap> beginMipmapCount(rhi::Device& device, FrameResources& resources, const CompareInputs& in,
                                       CountTimes& times) {
    const AlgorithmNeeds needs = needsOf(in.algorithm);
    const bool difference = needs.classes > 3;
    PendingMipmap pending{0, planMipmap(in.rect.width, in.rect.height, difference ? 255 : 1), difference};
    auto compare = resources.program({"encode_mipmap", needs.compare_shader}, {{"vec4", "o_counts"}});
    if (!compare) return compare.error();
    auto target = resources.target(mipmapTarget(pending.plan));
    if (!target) return target.error();
    const auto t_compare = Clock::now();
    // The pass covers the whole padded texture: the encoding writes zero outside the rectangle.
    rhi::FullscreenPassDesc pass = comparePass(in, *compare, 0, std::string(algorithmName(in.algorithm)) + " compare");
    pass.viewport = {0, 0, pending.plan.width, pending.plan.height};
    pass.uniforms.push_back(rhi::Uniform::ivec2("u_rect_size", in.rect.width, in.rect.height));
    SYNVIS_TRY(device.drawFullscreen(*target, pass));
    device.finish();
    times.compare_ms += msSince(t_compare);
    const auto t_reduce = Clock::now();
    auto read = reduceAndRead(device, device.attachment(*target, 0), pending.plan);
    if (!read) return read.error();
    device.finish();
    times.reduce_ms += msSince(t_reduce);
    pending.read = *read;
    return pending;
}

Result<ClassCounts> finishMipmapCount(rhi::Device& device, const PendingMipmap& pending) {
    std::uint64_t sums[4] = {0, 0, 0, 0};
    Status summed;
    SYNVIS_TRY(device.takeReadBack(pending.read, [&](const std::uint8_t* bytes, std::size_t size) {
        summed = sumMipmapTexels(pending.plan, bytes, size, sums);
    }));
    SYNVIS_TRY(summed);
    return ClassCounts{sums[0], sums[1], sums[2], pending.difference ? sums[3] : 0};
}

Status mipmapSelfTest(rhi::Device& device, FrameResources& resources) {
    const std::string key = "mipmap-self-test";
    if (const Status* known = resources.check(key)) return *known;
    const auto run = [&]() -> Status {
        auto program = resources.program({"mipmap_self_test"}, {{"vec4", "o_counts"}});
        if (!program) return program.error();
        const int sizes[][2] = {{511, 509}, {1000, 3}, {3, 1000}, {1, 1}};
        for (const auto& size : sizes) {
            const int w = size[0], h = size[1];
            std::uint64_t expected[4] = {0, 0, 0, 0};
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    expected[0] += 1;
                    expected[1] += (x * 7 + y * 3) % 5 != 0;
                    expected[2] += (x + 2 * y) % 3 == 0;
                    expected[3] += std::uint64_t((x * 13 + y * 29) % 256);
                }
            const std::uint64_t difference_sum = expected[3];
            // Both plans the counts use: classes only (deep levels) and with the colour difference.
            for (const std::uint64_t max_per_pixel : {std::uint64_t(255), std::uint64_t(1)}) {
                const MipmapPlan plan = planMipmap(w, h, max_per_pixel);
                expected[3] = max_per_pixel == 1 ? 0 : difference_sum;
                auto target = resources.target(mipmapTarget(plan));
                if (!target) return target.error();
                rhi::FullscreenPassDesc pass;
                pass.label = "mipmap self-test";
                pass.program = *program;
                pass.viewport = {0, 0, plan.width, plan.height};
                pass.uniforms = {rhi::Uniform::ivec2("u_rect_size", w, h),
                                 rhi::Uniform::floats("u_with_difference", max_per_pixel == 1 ? 0.0f : 1.0f)};
                SYNVIS_TRY(device.drawFullscreen(*target, pass));
                auto read = reduceAndRead(device, device.attachment(*target, 0), plan);
                if (!read) return read.error();
                std::uint64_t got[4] = {0, 0, 0, 0};
                Status summed;
                SYNVIS_TRY(device.takeReadBack(*read, [&](const std::uint8_t* bytes, std::size_t n) {
                    summed = sumMipmapTexels(plan, bytes, n, got);
                }));
                const std::string where = std::to_string(w) + "x" + std::to_string(h) + " padded to " +
                                          std::to_string(plan.width) + "x" + std::to_string(plan.height) +
                                          ", read at level " + std::to_string(plan.level);
                if (!summed) return unavailable(summed.error().message + " (self-test " + where + ")");
                for (int c = 0; c < 4; ++c)
                    if (got[c] != expected[c])
                        return unavailable("mipmap reduction: this driver's glGenerateMipmap is not exact on RGBA32F (self-test " +
                                           where + ", channel " + std::to_string(c) + ": " + std::to_string(got[c]) +
                                           " instead of " + std::to_string(expected[c]) +
                                           "); reductions that run here: pingpong:K or compute");
            }
        }
        return {};
    };
    Status outcome = run();
    if (!outcome && outcome.error().kind != ErrorKind::Unavailable)
        outcome = unavailable("reduction mipmap: its self-test could not run: " + outcome.error().message);
    resources.rememberCheck(key, outcome);
    return outcome;
}

}  // namespace synvis
