// What each visibility algorithm needs rendered, and its per-pixel comparison (the CPU reference of
// each compare shader): written once above the RHI.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <synvis/algorithm.hpp>

namespace synvis {

// Largest per-channel difference, in 8-bit levels, at which two colours still count as "the same".
// Both renders are quantised to 8 bits independently; the same fragment computed twice rounds the
// same way, so 0 would do on one driver, but drivers may evaluate the two passes with different
// instruction schedules (fused multiply-add or not), which moves a value that lies near a
// rounding boundary by one level. 2 levels absorbs that with margin while staying far below any
// shading difference that means "something else is in front" (0.8% of full scale).
constexpr int kColorToleranceLevels = 2;

// What the algorithm needs rendered, so nothing else is.
struct AlgorithmNeeds {
    bool scene_color = false;        // whole-scene shaded colour
    bool scene_id = false;           // whole-scene false-colour IDs
    bool target_only_color = false;  // each target alone, shaded
    bool depth_textures = false;     // scene and target-only depths are compared
    const char* compare_shader = ""; // shaders/<name>.glsl
    int classes = 2;                 // covered, visible; hazy adds hazy and the colour-difference sum
};
AlgorithmNeeds needsOf(Algorithm algorithm);

// The per-pixel classes a comparison produces for one target.
struct PixelClass {
    bool covered = false;  // the target covers the pixel when drawn alone
    bool visible = false;
    bool hazy = false;
    int color_difference = 0;  // hazy pixels: RGB distance / sqrt(3), in 1/255 units (0..255)
};

// Largest difference of two 24-bit depth values (in units of 1 / (2^24 - 1)) that counts as "the
// same depth". Both passes run the same vertex code with the same matrix (invariant gl_Position),
// so a target's depths agree bit for bit on one driver; 2 units absorbs a driver that rounds the
// two passes' interpolation differently, and is far below any real gap between two surfaces
// (one unit is 1/16777215 of the near-far range in window depth). With 32-bit float depth
// (reversed Z) the unit is one ULP of the float (depthKey), finer still: about depth x 2^-23.
constexpr std::uint32_t kDepthToleranceUnits = 2;

// The CPU reference of each compare shader (used where a device has no shaders).
// Colours are RGBA8, IDs 24-bit as written by ObjectId attachments.
struct PixelInputs {
    const std::uint8_t* scene_rgba = nullptr;   // RGBA8
    std::uint32_t scene_id = 0;
    std::uint32_t scene_depth = 0;              // depthKey: 24-bit window depth, or float depth's bits
    const std::uint8_t* target_rgba = nullptr;
    std::uint32_t target_only_id = 0;
    std::uint32_t target_depth = 0;
};
PixelClass classifyPixel(Algorithm algorithm, std::uint32_t target_id, const PixelInputs& in);

// RGB distance of two RGBA8 colours over sqrt(3), in 1/255 units, rounded: 0..255.
int colorDifference(const std::uint8_t* a, const std::uint8_t* b);

bool colorsMatch(const std::uint8_t* a, const std::uint8_t* b, int tolerance_levels = kColorToleranceLevels);

// IDs written by false-colour passes: 0 background, 1..N targets, kOtherId every non-target.
constexpr std::uint32_t kOtherId = 0xFFFFFFu;
inline std::uint32_t targetId(int target_slot) { return std::uint32_t(target_slot) + 1u; }
inline std::uint32_t decodeId(const std::uint8_t* rgba) {
    return std::uint32_t(rgba[0]) | (std::uint32_t(rgba[1]) << 8) | (std::uint32_t(rgba[2]) << 16);
}

}  // namespace synvis
