// Where everything goes in the window (docs/guide/demo.md); the screenshot test checks the
// picture against the same rule, so change the two together.
//   pad = 8, w = (W - 7 pad) / 6, t = w (H - 26) / (W + w), strip height S = t + 26 (integer maths).
//   The main view is the top H - S rows, the whole width; the observer renders at that size.
//   Six tiles of w x t, 8 px from the bottom, at x = pad + i (w + pad); each tile's label sits
//   just above it (3 px gap, 7 px of text). Slots, left to right: kSlotNames.
// GL window coordinates: y = 0 the bottom row.
#pragma once
#include <array>

namespace synvis_demo {

struct Rect {
    int x = 0, y = 0, width = 0, height = 0;
};

enum Slot { kWholeScene, kTargetOnly, kVisibleSurface, kFalseColour, kHazyClasses, kDepth, kSlotCount };
constexpr std::array<const char*, kSlotCount> kSlotNames = {"whole scene",  "target only",  "visible surface",
                                                            "false colour", "hazy classes", "depth"};

constexpr int kStripPad = 8;
constexpr int kLabelGap = 3;  // between a tile's top and its label's bottom

struct StripLayout {
    int window_width = 0, window_height = 0;
    int strip_height = 0;
    Rect main_view;
    std::array<Rect, kSlotCount> tiles;
};

StripLayout layoutFor(int window_width, int window_height);

}  // namespace synvis_demo
