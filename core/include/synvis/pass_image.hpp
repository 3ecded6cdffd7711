// A picture of one pass of a query, handed to the host in memory (QueryOptions::pass_images), so a
// program can show the passes without going through files (the SynVision demo's strip).
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace synvis {

struct PassImage {
    // What the pass is, as in the --dump-images file names: "scene", "false-color",
    // "<target>-target-only", "<target>-visible", "visible" (every target's visible surface).
    std::string what;
    std::string observer, algorithm;
    int width = 0, height = 0;
    // width * height * 4 bytes, RGBA8, rows bottom-up (as glReadPixels returns them), alpha 255.
    // ID passes are already mapped through the palette (passImageIdColor); visible-surface passes
    // are green (0, 220, 0) visible, yellow (230, 200, 0) hazy, red (200, 0, 0) covered but hidden,
    // and black where the target is not.
    std::vector<std::uint8_t> rgba;
};

// The palette colour (RGB) a false-colour pass image gives the scene's `target_index`-th target (in
// Scene::targetIndices() order), so a host can draw a legend or find a target in the picture.
std::array<std::uint8_t, 3> passImageIdColor(std::size_t target_index);
// The colour of everything that is not a target ("other") and of the background in ID pictures.
std::array<std::uint8_t, 3> passImageOtherColor();
std::array<std::uint8_t, 3> passImageBackgroundColor();

}  // namespace synvis
