#include "strip_layout.hpp"

#include <algorithm>

namespace synvis_demo {

StripLayout layoutFor(int window_width, int window_height) {
    StripLayout layout;
    layout.window_width = window_width;
    layout.window_height = window_height;
    const int label = kLabelGap + 7;
    // Tiles keep (nearly) the main view's aspect: t / w = (H - S) / W with S = t + 2 pad + label.
    const int w = std::max(1, (window_width - (kSlotCount + 1) * kStripPad) / kSlotCount);
    const int t = std::max(1, w * (window_height - 2 * kStripPad - label) / (window_width + w));
    layout.strip_height = t + 2 * kStripPad + label;
    layout.main_view = {0, layout.strip_height, window_width, std::max(1, window_height - layout.strip_height)};
    for (int i = 0; i < kSlotCount; ++i) layout.tiles[std::size_t(i)] = {kStripPad + i * (w + kStripPad), kStripPad, w, t};
    return layout;
}

}  // namespace synvis_demo
