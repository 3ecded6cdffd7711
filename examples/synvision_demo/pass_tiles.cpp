#include "pass_tiles.hpp"

namespace synvis_demo {

namespace {

Tile fromPass(const PassImages& passes, const std::string& what, const std::string& missing) {
    Tile tile;
    const auto found = passes.find(what);
    if (found != passes.end())
        tile.image = found->second;
    else
        tile.note = missing;
    return tile;
}

// The thesis's picture: the target's visible pixels green on red, everything else red.
Tile visibleOnRed(const Tile& classes) {
    Tile tile = classes;
    std::vector<std::uint8_t>& rgba = tile.image.rgba;
    for (std::size_t i = 0; i + 3 < rgba.size(); i += 4) {
        const bool visible = rgba[i] == 0 && rgba[i + 1] > 0 && rgba[i + 2] == 0;
        rgba[i] = visible ? 0 : 200;
        rgba[i + 1] = visible ? 220 : 0;
        rgba[i + 2] = 0;
    }
    return tile;
}

}  // namespace

std::array<Tile, kSlotCount> tilesFor(const PassImages& passes, synvis::Algorithm algorithm, const std::string& focus) {
    const std::string name = synvis::algorithmName(algorithm);
    const std::string unused = "not used by " + name;
    std::array<Tile, kSlotCount> tiles;
    tiles[kWholeScene] = fromPass(passes, "scene", unused);
    tiles[kTargetOnly] = fromPass(passes, focus + "-target-only", focus.empty() ? "no target" : "not in view");
    const Tile classes = fromPass(passes, "visible", "no target in view");
    tiles[kVisibleSurface] = classes.image.rgba.empty() ? classes : visibleOnRed(classes);
    tiles[kFalseColour] = fromPass(passes, "false-color", unused);
    if (algorithm == synvis::Algorithm::Hazy)
        tiles[kHazyClasses] = classes;  // green visible, yellow hazy, red hidden
    else
        tiles[kHazyClasses].note = unused;
    tiles[kDepth] = fromPass(passes, "depth", "no scene pass");  // white near, dark grey far, black empty
    return tiles;
}

}  // namespace synvis_demo
