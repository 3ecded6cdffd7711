// Apparent contrast of a target's visible surface against its surroundings, measured on the CPU in
// the scene pass's colour, over the target's screen rectangle. The ring of surroundings stays inside
// that rectangle (the target's projected bounding box plus a pixel): every path draws the whole scene
// there, so the one-at-a-time query and the batched frame would measure the same pixels.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <synvis/detection.hpp>

namespace synvis {

struct ContrastMeasure {
    std::optional<ApparentContrast> contrast;
    std::string absent_reason;  // why there is none
};

// `shows_target`: one byte per pixel of the width x height rectangle (row-major), non-zero where the
// target is seen (visible or hazy); `scene_rgba`: the scene pass's RGBA8 colour there, same layout.
// The ring: pixels not showing the target within `ring_px` (Chebyshev distance) of one that does.
ContrastMeasure measureApparentContrast(int width, int height, const std::vector<std::uint8_t>& shows_target,
                                        const std::vector<std::uint8_t>& scene_rgba, int ring_px);

// Relative luminance (Rec. 709 weights) of an RGBA8 colour: 0..1. The scene pass writes the shading
// model's linear RGB unencoded (core/query/lighting.hpp), so the levels are taken as linear.
double relativeLuminance(const std::uint8_t* rgba);

// |a - b| / (a + b); 0 when both are 0.
double modulationContrast(double a, double b);

}  // namespace synvis
