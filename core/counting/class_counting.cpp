#include "core/counting/class_counting.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>

#include "core/counting/count_encoding.hpp"
#include "core/query/depth_key.hpp"
#include "core/rhi/device_declaration.hpp"
#include "core/util/clock.hpp"

namespace synvis {
namespace {


rhi::RenderTargetDesc countTarget(const char* label, int w, int h, rhi::TextureFormat format) {
    return {label, w, h, {{format, rhi::AttachmentRole::ShaderOutput}}, false};
}

// Whether the context can render and compile what an encoding's class buffer needs (the same
// tests as chooseCountEncoding, one encoding at a time).
bool capsAllow(CountEncoding encoding, const Caps& caps) {
    switch (encoding) {
        case CountEncoding::Uint32: return caps.texture_integer && caps.glsl_330;
        case CountEncoding::Float32: return caps.texture_float;
        case CountEncoding::Rgba8Digits: return true;
    }
    return false;
}

}  // namespace

CountEncoding classBufferEncoding(const rhi::Device& device) {
    const rhi::DeviceDeclaration& declared = device.declaration();
    for (CountEncoding e : {CountEncoding::Uint32, CountEncoding::Float32, CountEncoding::Rgba8Digits})
        if (declared.holds(e) && capsAllow(e, device.caps())) return e;
    return CountEncoding::Rgba8Digits;  // needs nothing: where a device declares none, nothing reads it
}

rhi::FullscreenPassDesc comparePass(const CompareInputs& in, rhi::ProgramId program, int pass_class,
                                    const std::string& label) {
    rhi::FullscreenPassDesc pass;
    pass.label = label;
    pass.program = program;
    pass.viewport = {0, 0, in.rect.width, in.rect.height};
    if (in.scene_color) pass.textures.push_back({"u_scene_color", in.scene_color});
    if (in.scene_id) pass.textures.push_back({"u_scene_id", in.scene_id});
    if (in.target_color) pass.textures.push_back({"u_target_color", in.target_color});
    if (in.scene_depth) pass.textures.push_back({"u_scene_depth", in.scene_depth});
    if (in.target_depth) pass.textures.push_back({"u_target_depth", in.target_depth});
    pass.textures.push_back({"u_target_id", in.target_id_texture});
    const glm::vec4 id = glm::vec4(float(in.target_id & 0xFF), float((in.target_id >> 8) & 0xFF),
                                   float((in.target_id >> 16) & 0xFF), 255.0f) / 255.0f;
    pass.uniforms = {rhi::Uniform::ivec2("u_offset", in.rect.x, in.rect.y),
                     rhi::Uniform::floats("u_id_color", id.r, id.g, id.b, id.a, 4),
                     rhi::Uniform::floats("u_tolerance", float(kColorToleranceLevels)),
                     rhi::Uniform::floats("u_depth_tolerance", float(kDepthToleranceUnits)),
                     rhi::Uniform::ints("u_class", pass_class)};
    return pass;
}

Result<ClassCounts> countOnGpu(rhi::Device& device, FrameResources& resources, const CompareInputs& in,
                               const Reduction& reduction, CountTimes& times, ClassImage* classes) {
    const CountEncoding encoding = classBufferEncoding(device);
    const AlgorithmNeeds needs = needsOf(in.algorithm);
    const std::string out_type = countOutputType(encoding);
    auto compare = resources.program({encodeShaderName(encoding), needs.compare_shader}, {{out_type, "o_counts"}});
    if (!compare) return compare.error();
    auto reduce = resources.program({reduceShaderName(encoding)}, {{out_type, "o_sum"}});
    if (!reduce) return reduce.error();
    const rhi::TextureFormat format = countFormat(encoding);
    auto class_target = resources.target(countTarget("classes", in.width, in.height, format));
    if (!class_target) return class_target.error();
    // Two half-size targets, alternated: each reduction step reads one and writes the other.
    rhi::RenderTargetId ping[2];
    for (int i = 0; i < 2; ++i) {
        auto t = resources.target(countTarget(i == 0 ? "reduce-a" : "reduce-b", (in.width + 1) / 2,
                                              (in.height + 1) / 2, format));
        if (!t) return t.error();
        ping[i] = *t;
    }
    const std::size_t texel_bytes = rhi::bytesPerPixel(format);
    if (classes) classes->assign(std::size_t(in.rect.area()), PixelClass{});

    // One pass gives every class, except with digits: there one pass per class.
    const int passes = encoding == CountEncoding::Rgba8Digits ? needs.classes : 1;
    std::uint64_t by_class[4] = {0, 0, 0, 0};
    // The colour-difference channel adds up to 255 per pixel: after L quarter-area steps a texel
    // holds up to 255 * 4^L, below 2^32 for L <= 12 and exact in fp32 (2^24) for L <= 8; the GPU
    // stops there and the CPU adds the rest in 64 bits.
    int max_steps = maxReductionSteps(encoding);
    if (needs.classes > 3) max_steps = std::min(max_steps, encoding == CountEncoding::Float32 ? 8 : 12);
    for (int pass_class = 0; pass_class < passes; ++pass_class) {
        const auto t_compare = Clock::now();
        const rhi::FullscreenPassDesc pass =
            comparePass(in, *compare, pass_class, std::string(algorithmName(in.algorithm)) + " compare");
        SYNVIS_TRY(device.drawFullscreen(*class_target, pass));
        device.finish();
        times.compare_ms += msSince(t_compare);

        const auto t_reduce = Clock::now();
        rhi::TextureId source = device.attachment(*class_target, 0);
        int w = in.rect.width, h = in.rect.height;
        if (classes) {
            std::vector<std::uint8_t> texels(std::size_t(in.rect.area()) * texel_bytes);
            SYNVIS_TRY(device.readTexture(source, {0, 0, w, h}, texels.data(), texels.size()));
            for (std::size_t i = 0; i < classes->size(); ++i) {
                const std::vector<std::uint8_t> one(texels.begin() + std::ptrdiff_t(i * texel_bytes),
                                                    texels.begin() + std::ptrdiff_t((i + 1) * texel_bytes));
                const ChannelSums c = sumCountTexels(encoding, one);
                PixelClass& p = (*classes)[i];
                if (passes == 1) {
                    p = {c.channel[0] != 0, c.channel[1] != 0, c.channel[2] != 0, int(c.channel[3])};
                } else if (pass_class == 0) {
                    p.covered = c.channel[0] != 0;
                } else if (pass_class == 1) {
                    p.visible = c.channel[0] != 0;
                } else if (pass_class == 2) {
                    p.hazy = c.channel[0] != 0;
                } else {
                    p.color_difference = int(c.channel[0]);
                }
            }
        }
        if (reduction.kind == Reduction::Kind::PingPong || reduction.kind == Reduction::Kind::CopyReduce) {
            const int k = std::max(1, reduction.stop_size);
            for (int step = 0; (w > k || h > k) && step < max_steps; ++step) {
                const int nw = (w + 1) / 2, nh = (h + 1) / 2;
                rhi::FullscreenPassDesc r;
                r.label = "reduce step " + std::to_string(step);
                r.program = *reduce;
                r.viewport = {0, 0, nw, nh};
                r.textures = {{"u_source", source}};
                r.uniforms = {rhi::Uniform::ivec2("u_source_size", w, h)};
                SYNVIS_TRY(device.drawFullscreen(ping[step % 2], r));
                source = device.attachment(ping[step % 2], 0);
                w = nw;
                h = nh;
            }
        }
        // What is left (k x k, or the whole rectangle for Cpu) is added up here, in 64 bits.
        std::vector<std::uint8_t> texels(std::size_t(w) * std::size_t(h) * texel_bytes);
        SYNVIS_TRY(device.readTexture(source, {0, 0, w, h}, texels.data(), texels.size()));
        const ChannelSums sums = sumCountTexels(encoding, texels);
        if (passes == 1) {
            for (int c = 0; c < 4; ++c) by_class[c] = sums.channel[c];
        } else {
            by_class[pass_class] = sums.channel[0];
        }
        times.reduce_ms += msSince(t_reduce);
    }
    return ClassCounts{by_class[0], by_class[1], by_class[2], needs.classes > 3 ? by_class[3] : 0};
}

Result<PendingOcclusion> issueOcclusionQueries(rhi::Device& device, FrameResources& resources,
                                               const CompareInputs& in) {
    const AlgorithmNeeds needs = needsOf(in.algorithm);
    auto compare = resources.program({"encode_samples", needs.compare_shader}, {{"vec4", "o_counts"}});
    if (!compare) return compare.error();
    // The colour written does not matter, only which fragments survive: RGBA8 serves every back end.
    auto target = resources.target(countTarget("occlusion", in.width, in.height, rhi::TextureFormat::RGBA8));
    if (!target) return target.error();
    // covered, visible, hazy, then (hazy only) the 8 bits of the colour difference.
    const int passes = needs.classes > 3 ? 3 + 8 : needs.classes;
    PendingOcclusion pending;
    for (int pass_class = 0; pass_class < passes; ++pass_class) {
        const rhi::FullscreenPassDesc pass =
            comparePass(in, *compare, pass_class,
                        std::string(algorithmName(in.algorithm)) + " compare (occlusion query " +
                            std::to_string(pass_class) + ")");
        auto query = device.beginCountSamples(*target, pass);
        if (!query) return query.error();
        pending.queries.push_back(*query);
    }
    return pending;
}

Result<ClassCounts> answerOcclusionQueries(rhi::Device& device, const PendingOcclusion& pending) {
    ClassCounts counts;
    for (std::size_t pass_class = 0; pass_class < pending.queries.size(); ++pass_class) {
        auto samples = device.sampleCount(pending.queries[pass_class]);
        if (!samples) return samples.error();
        if (pass_class == 0) counts.covered = *samples;
        else if (pass_class == 1) counts.visible = *samples;
        else if (pass_class == 2) counts.hazy = *samples;
        else counts.difference_sum += *samples << (pass_class - 3);
    }
    return counts;
}

Result<ClassCounts> countOnCpu(rhi::Device& device, const CompareInputs& in, CountTimes& times, ClassImage* classes) {
    const auto t0 = Clock::now();
    const std::size_t n = std::size_t(in.rect.area());
    std::vector<std::uint8_t> scene_color, scene_id, target_color, target_id, scene_depth, target_depth;
    const auto read = [&](rhi::TextureId t, std::vector<std::uint8_t>& dst) -> Status {
        if (!t) return {};
        dst.resize(n * 4);
        return device.readTexture(t, in.rect, dst.data(), dst.size());
    };
    SYNVIS_TRY(read(in.scene_color, scene_color));
    SYNVIS_TRY(read(in.scene_id, scene_id));
    SYNVIS_TRY(read(in.target_color, target_color));
    SYNVIS_TRY(read(in.target_id_texture, target_id));
    SYNVIS_TRY(read(in.scene_depth, scene_depth));
    SYNVIS_TRY(read(in.target_depth, target_depth));
    if (classes) classes->resize(n);
    static const std::uint8_t kNone[4] = {0, 0, 0, 0};
    // Depths as ordered integers in the format the device draws them (24-bit or float bits).
    const rhi::TextureFormat depth_format = rhi::depthTextureFormat(device.declaration().scene_depth);
    const auto depthAt = [&](const std::vector<std::uint8_t>& d, std::size_t i) -> std::uint32_t {
        return d.empty() ? 0 : depthKey(depth_format, &d[i * 4]);
    };
    ClassCounts counts;
    for (std::size_t i = 0; i < n; ++i) {
        PixelInputs p;
        p.scene_rgba = scene_color.empty() ? kNone : &scene_color[i * 4];
        p.scene_id = scene_id.empty() ? 0 : decodeId(&scene_id[i * 4]);
        p.scene_depth = depthAt(scene_depth, i);
        p.target_rgba = target_color.empty() ? kNone : &target_color[i * 4];
        p.target_only_id = target_id.empty() ? 0 : decodeId(&target_id[i * 4]);
        p.target_depth = depthAt(target_depth, i);
        const PixelClass c = classifyPixel(in.algorithm, in.target_id, p);
        counts.covered += c.covered;
        counts.visible += c.visible;
        counts.hazy += c.hazy;
        counts.difference_sum += std::uint64_t(c.color_difference);
        if (classes) (*classes)[i] = c;
    }
    // Reading back is this path's reduction; classifying is its compare.
    times.compare_ms += msSince(t0);
    return counts;
}

}  // namespace synvis
