// Where a pixel's samples lie when `--samples N` asks for more than one.
#pragma once
#include <optional>
#include <string>

namespace synvis {

enum class SamplePattern {
    // Multisampled where the back end draws N samples per pixel with multisampled attachments
    // (fbo-mrt where the context has ARB_texture_multisample and N samples), the regular grid elsewhere.
    Auto,
    // Multisampled attachments, or Unavailable naming what the back end or the context lacks. The
    // samples lie where the context puts them (for 4 on most hardware and Mesa: a rotated grid, four
    // rows and four columns apart), each pixel shaded once and its coverage, depth and ID per sample.
    Multisample,
    // Supersampled on a regular sx x sy grid (1x1, 2x1, 2x2, 4x2, 4x4) on every back end: the
    // observer drawn at width*sx by height*sy, every sample shaded.
    Grid
};

const char* samplePatternName(SamplePattern pattern);  // "auto", "multisample", "grid"
std::optional<SamplePattern> parseSamplePattern(const std::string& name);

}  // namespace synvis
