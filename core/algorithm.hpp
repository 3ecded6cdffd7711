// The visibility algorithms, written once above the RHI.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace synvis {

enum class Algorithm { Color, FalseColor };

const char* algorithmName(Algorithm algorithm);  // "color", "false-color"
std::optional<Algorithm> parseAlgorithm(const std::string& name);
const std::vector<Algorithm>& allAlgorithms();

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
    const char* compare_shader = ""; // shaders/<name>.glsl
    int classes = 2;                 // covered, visible (and hazy where the algorithm has it)
};
AlgorithmNeeds needsOf(Algorithm algorithm);

// The per-pixel classes a comparison produces for one target.
struct PixelClass {
    bool covered = false;  // the target covers the pixel when drawn alone
    bool visible = false;
};

// The CPU reference of each compare shader (used where a device has no shaders).
// Colours are RGBA8, IDs 24-bit as written by ObjectId attachments.
PixelClass classifyPixel(Algorithm algorithm, std::uint32_t target_id, const std::uint8_t* scene_rgba,
                         std::uint32_t scene_id, const std::uint8_t* target_rgba, std::uint32_t target_only_id);

bool colorsMatch(const std::uint8_t* a, const std::uint8_t* b, int tolerance_levels = kColorToleranceLevels);

// IDs written by false-colour passes: 0 background, 1..N targets, kOtherId every non-target.
constexpr std::uint32_t kOtherId = 0xFFFFFFu;
inline std::uint32_t targetId(int target_slot) { return std::uint32_t(target_slot) + 1u; }
inline std::uint32_t decodeId(const std::uint8_t* rgba) {
    return std::uint32_t(rgba[0]) | (std::uint32_t(rgba[1]) << 8) | (std::uint32_t(rgba[2]) << 16);
}

}  // namespace synvis
