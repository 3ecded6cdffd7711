#include "core/query/sample_grid.hpp"

#include <cstdint>
#include <cstdio>

namespace synvis {
namespace {

std::string sizeText(long long width, long long height) { return std::to_string(width) + "x" + std::to_string(height); }

// floor(a / b) and ceil(a / b) for b > 0 and any sign of a (a rectangle may start left of the view).
int floorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
int ceilDiv(int a, int b) { return -floorDiv(-a, b); }

}  // namespace

const char* allowedSampleCounts() { return "1, 2, 4, 8 or 16"; }

Result<SampleGrid> sampleGridFor(int samples) {
    switch (samples) {
        case 1: return SampleGrid{1, 1};
        case 2: return SampleGrid{2, 1};
        case 4: return SampleGrid{2, 2};
        case 8: return SampleGrid{4, 2};
        case 16: return SampleGrid{4, 4};
        default:
            return badInput("samples per pixel must be " + std::string(allowedSampleCounts()) +
                            " (a regular grid of 1x1, 2x1, 2x2, 4x2 or 4x4); got " + std::to_string(samples));
    }
}

Result<SampleGrid> sampleGridFor(int samples, SamplePattern pattern, const rhi::DeviceDeclaration& device,
                                 const std::string& device_name, const Caps& caps) {
    auto grid = sampleGridFor(samples);
    if (!grid || grid->samples() == 1 || pattern == SamplePattern::Grid) return grid;
    if (device.multisamplePattern(samples)) {
        grid->multisample = true;
        return grid;
    }
    if (pattern == SamplePattern::Auto) return grid;
    std::string has;
    for (const rhi::MultisamplePattern& p : device.multisample)
        has += (has.empty() ? "" : ", ") + std::to_string(p.samples);
    std::string why;
    if (!has.empty())
        why = "it draws " + has + " samples multisampled here";
    else if (!caps.texture_multisample)
        why = "it has no multisampled attachments with this context (multisampled textures need GL 3.2 or "
              "ARB_texture_multisample, and fbo-mrt; this context has " + caps.versionLine() + ")";
    else
        why = "it has no multisampled attachments (only fbo-mrt draws them)";
    return unavailable("--sampling multisample with " + std::to_string(samples) + " samples: " + device_name +
                       " cannot, " + why + "; --sampling grid supersamples on every back end");
}

rhi::MultisampleGrid multisampleGridOf(const SampleGrid& grid) {
    if (!grid.multisample) return {};
    return {grid.columns, grid.rows};
}

rhi::MultisampleGrid multisampleGridOf(int samples, SamplePattern resolved) {
    auto grid = sampleGridFor(samples);
    if (!grid || resolved != SamplePattern::Multisample) return {};
    return {grid->columns, grid->rows};
}

SamplePattern samplePatternOf(const SampleGrid& grid) {
    return grid.multisample ? SamplePattern::Multisample : SamplePattern::Grid;
}

Observer sampleSpaceObserver(const Observer& observer, const SampleGrid& grid) {
    if (grid.samples() == 1) return observer;
    Observer drawn = observer;
    drawn.width = observer.width * grid.columns;
    drawn.height = observer.height * grid.rows;
    // The pixel view's aspect, computed as its projection computes it, so a square grid gives the very
    // same matrix and a 2x1 grid squeezes no angle.
    drawn.aspect = observer.aspectRatio();
    return drawn;
}

std::vector<Observer> sampleSpaceObservers(const std::vector<Observer>& observers, const SampleGrid& grid) {
    std::vector<Observer> drawn;
    drawn.reserve(observers.size());
    for (const Observer& observer : observers) drawn.push_back(sampleSpaceObserver(observer, grid));
    return drawn;
}

Status checkSampleSpace(const Observer& observer, const SampleGrid& grid, const rhi::DeviceDeclaration& device) {
    if (grid.samples() == 1) return {};
    const long long w = (long long)observer.width * grid.columns, h = (long long)observer.height * grid.rows;
    const std::string what = "observer '" + observer.name + "': " + std::to_string(grid.samples()) +
                             " samples per pixel (" + sizeText(grid.columns, grid.rows) + " grid) draw " +
                             sizeText(observer.width, observer.height) + " at " + sizeText(w, h);
    const int max_w = device.max_target_width, max_h = device.max_target_height;
    if (max_w > 0 && max_h > 0 && (w > max_w || h > max_h))
        return badInput(what + ", larger than this context renders (at most " + sizeText(max_w, max_h) +
                        "); the largest view at this grid is " + sizeText(max_w / grid.columns, max_h / grid.rows) +
                        ": fewer samples or a smaller size");
    // Every count is held in 32 bits somewhere (uint32 texels, occlusion query results).
    if (std::uint64_t(w) * std::uint64_t(h) > std::uint64_t(UINT32_MAX))
        return badInput(what + ": more samples than a 32-bit count holds (2^32 - 1)");
    return {};
}

PixelRect pixelRectOfSamples(const PixelRect& samples, const SampleGrid& grid) {
    if (samples.empty()) return samples;
    const int x0 = floorDiv(samples.x, grid.columns), y0 = floorDiv(samples.y, grid.rows);
    const int x1 = ceilDiv(samples.x + samples.width, grid.columns), y1 = ceilDiv(samples.y + samples.height, grid.rows);
    return {x0, y0, x1 - x0, y1 - y0};
}

void toPixelSpace(QueryResult& result, const Observer& observer, const SampleGrid& grid) {
    result.samples_per_pixel = grid.samples();
    result.sample_pattern = samplePatternName(samplePatternOf(grid));
    result.width = observer.width;
    result.height = observer.height;
    for (TargetResult& target : result.targets) target.screen_rect = pixelRectOfSamples(target.screen_rect, grid);
}

std::string describeSampleGrid(const Observer& observer, const SampleGrid& grid, const rhi::DeviceDeclaration& device) {
    const std::string held = sizeText((long long)observer.width * grid.columns, (long long)observer.height * grid.rows);
    const std::string count = "samples: " + std::to_string(grid.samples()) + " per pixel";
    const rhi::MultisamplePattern* pattern = grid.multisample ? device.multisamplePattern(grid.samples()) : nullptr;
    if (!pattern) return count + " (" + sizeText(grid.columns, grid.rows) + " grid), drawn at " + held;
    std::string at;
    for (const auto& p : pattern->positions) {
        char text[48];
        std::snprintf(text, sizeof text, "(%.4g, %.4g)", double(p[0]), double(p[1]));
        at += (at.empty() ? "" : " ") + std::string(text);
    }
    return count + ", multisampled at the context's positions " + at + ", drawn at " +
           sizeText(observer.width, observer.height) + " and held as " + sizeText(grid.columns, grid.rows) +
           " blocks at " + held;
}

}  // namespace synvis
