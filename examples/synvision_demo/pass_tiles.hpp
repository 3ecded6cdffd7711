// From the pictures a query handed over (QueryOptions::pass_images) to what each strip slot shows.
#pragma once
#include <array>
#include <map>
#include <string>

#include <synvis/algorithm.hpp>
#include <synvis/pass_image.hpp>

#include "strip_layout.hpp"

namespace synvis_demo {

using PassImages = std::map<std::string, synvis::PassImage>;  // by PassImage::what

struct Tile {
    synvis::PassImage image;  // empty rgba: the slot shows `note` instead
    std::string note;         // why it is empty ("not used by color")
};

// `focus` names the target whose own passes (target only) are shown.
std::array<Tile, kSlotCount> tilesFor(const PassImages& passes, synvis::Algorithm algorithm, const std::string& focus);

}  // namespace synvis_demo
