#include "core/detection/apparent_contrast.hpp"

#include <algorithm>
#include <cmath>

namespace synvis {
namespace {

// Where a pixel within `radius` shows the target: a square dilation, rows then columns.
std::vector<std::uint8_t> dilate(int width, int height, const std::vector<std::uint8_t>& mask, int radius) {
    std::vector<std::uint8_t> rows(mask.size(), 0), out(mask.size(), 0);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            if (!mask[std::size_t(y) * std::size_t(width) + std::size_t(x)]) continue;
            for (int dx = std::max(0, x - radius); dx <= std::min(width - 1, x + radius); ++dx)
                rows[std::size_t(y) * std::size_t(width) + std::size_t(dx)] = 1;
        }
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            if (!rows[std::size_t(y) * std::size_t(width) + std::size_t(x)]) continue;
            for (int dy = std::max(0, y - radius); dy <= std::min(height - 1, y + radius); ++dy)
                out[std::size_t(dy) * std::size_t(width) + std::size_t(x)] = 1;
        }
    return out;
}

}  // namespace

double relativeLuminance(const std::uint8_t* rgba) {
    return (0.2126 * rgba[0] + 0.7152 * rgba[1] + 0.0722 * rgba[2]) / 255.0;
}

double modulationContrast(double a, double b) {
    const double sum = a + b;
    return sum > 0.0 ? std::fabs(a - b) / sum : 0.0;
}

ContrastMeasure measureApparentContrast(int width, int height, const std::vector<std::uint8_t>& shows_target,
                                        const std::vector<std::uint8_t>& scene_rgba, int ring_px) {
    ContrastMeasure measure;
    const std::size_t pixels = std::size_t(std::max(0, width)) * std::size_t(std::max(0, height));
    if (shows_target.size() != pixels || scene_rgba.size() != pixels * 4) {
        measure.absent_reason = "the scene colour does not cover the target's rectangle";
        return measure;
    }
    const std::vector<std::uint8_t> near = dilate(width, height, shows_target, std::max(1, ring_px));
    double target_sum = 0.0, ring_sum = 0.0;
    std::uint64_t target_n = 0, ring_n = 0;
    for (std::size_t i = 0; i < pixels; ++i) {
        if (shows_target[i]) {
            target_sum += relativeLuminance(&scene_rgba[i * 4]);
            ++target_n;
        } else if (near[i]) {
            ring_sum += relativeLuminance(&scene_rgba[i * 4]);
            ++ring_n;
        }
    }
    if (target_n == 0) {
        measure.absent_reason = "no pixel of the target is seen";
        return measure;
    }
    if (ring_n == 0) {
        measure.absent_reason = "no surroundings inside the target's screen rectangle";
        return measure;
    }
    ApparentContrast c;
    c.target_pixels = target_n;
    c.ring_pixels = ring_n;
    c.target_luminance = target_sum / double(target_n);
    c.background_luminance = ring_sum / double(ring_n);
    c.contrast = modulationContrast(c.target_luminance, c.background_luminance);
    measure.contrast = c;
    return measure;
}

}  // namespace synvis
