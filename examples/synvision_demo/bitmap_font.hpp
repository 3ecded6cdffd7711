// A 5x7 bitmap font for printable ASCII, authored for this demo: the overlay needs no font file, no
// font library and nothing from the system, so it looks the same under Xvfb as on a desktop.
#pragma once
#include <cstdint>

namespace synvis_demo {

constexpr int kGlyphWidth = 5;
constexpr int kGlyphHeight = 7;
constexpr char kFirstGlyph = ' ';
constexpr char kLastGlyph = '~';

// Row r (0 = top) of `c`: bit 4 is the leftmost column. Characters outside ' '..'~' draw as '?'.
std::uint8_t glyphRow(char c, int r);

}  // namespace synvis_demo
