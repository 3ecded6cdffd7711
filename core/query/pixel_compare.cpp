#include "core/query/pixel_compare.hpp"

#include <cmath>
#include <cstdlib>

namespace synvis {

AlgorithmNeeds needsOf(Algorithm a) {
    AlgorithmNeeds n;
    switch (a) {
        case Algorithm::Color:
            n.scene_color = true;
            n.target_only_color = true;
            n.compare_shader = "compare_color";
            break;
        case Algorithm::FalseColor:
            n.scene_id = true;
            n.compare_shader = "compare_false_color";
            break;
        case Algorithm::Hazy:
            n.scene_color = true;
            n.target_only_color = true;
            n.depth_textures = true;
            n.compare_shader = "compare_hazy";
            n.classes = 4;
            break;
    }
    return n;
}

bool colorsMatch(const std::uint8_t* a, const std::uint8_t* b, int tolerance) {
    for (int c = 0; c < 3; ++c)
        if (std::abs(int(a[c]) - int(b[c])) > tolerance) return false;
    return true;
}

int colorDifference(const std::uint8_t* a, const std::uint8_t* b) {
    double sum = 0.0;
    for (int c = 0; c < 3; ++c) sum += double(int(a[c]) - int(b[c])) * double(int(a[c]) - int(b[c]));
    return int(std::floor(std::sqrt(sum / 3.0) + 0.5));
}

PixelClass classifyPixel(Algorithm algorithm, std::uint32_t target_id, const PixelInputs& in) {
    PixelClass c;
    c.covered = in.target_only_id == target_id;
    if (!c.covered) return c;
    switch (algorithm) {
        case Algorithm::Color: c.visible = colorsMatch(in.scene_rgba, in.target_rgba); break;
        case Algorithm::FalseColor: c.visible = in.scene_id == target_id; break;
        case Algorithm::Hazy: {
            const std::uint32_t gap = in.scene_depth > in.target_depth ? in.scene_depth - in.target_depth
                                                                        : in.target_depth - in.scene_depth;
            // Translucent surfaces write no depth, so a target behind a pane keeps its own depth
            // and shows here as "same depth, other colour": hazy. A different depth means
            // something opaque is nearer: hidden.
            if (gap > kDepthToleranceUnits) break;
            if (colorsMatch(in.scene_rgba, in.target_rgba)) {
                c.visible = true;
            } else {
                c.hazy = true;
                c.color_difference = colorDifference(in.scene_rgba, in.target_rgba);
            }
            break;
        }
    }
    return c;
}

}  // namespace synvis
