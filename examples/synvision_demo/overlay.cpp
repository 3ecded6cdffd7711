#include "overlay.hpp"

#include <algorithm>
#include <cstdio>

#include <synvis/observer.hpp>
#include <synvis/results.hpp>

namespace synvis_demo {

namespace {

std::string format(const char* pattern, double a, double b = 0, double c = 0, double d = 0, double e = 0) {
    char text[256];
    std::snprintf(text, sizeof text, pattern, a, b, c, d, e);
    return text;
}

std::string targetLine(const synvis::TargetResult& t) {
    if (t.status == synvis::TargetStatus::NotInView)
        return t.name + ": not in view" + (t.not_in_view_reason.empty() ? "" : " (" + t.not_in_view_reason + ")");
    if (t.status == synvis::TargetStatus::OutOfRange) return t.name + ": out of range";
    std::string line = t.name + ": visible " + std::to_string(t.visible) + " of " + std::to_string(t.total) +
                       format(" (%.1f%%)", 100.0 * t.visible_fraction) + "  hazy " + std::to_string(t.hazy) +
                       "  hidden " + std::to_string(t.hidden);
    if (t.status == synvis::TargetStatus::DepthAmbiguous) line += "  depth ambiguous";
    return line;
}

}  // namespace

std::vector<std::string> overlayLines(const OverlayFacts& facts) {
    std::vector<std::string> lines;
    lines.push_back("SynVision demo: " + facts.scene);
    const synvis::Observer& o = *facts.observer;
    lines.push_back("observer " + o.name + format(" at (%.1f, %.1f, %.1f)", o.eye.x, o.eye.y, o.eye.z) + "  " +
                    std::to_string(o.width) + "x" + std::to_string(o.height));
    lines.push_back("algorithm " + facts.algorithm + "   back end " + facts.backend + " on " + facts.context);
    const synvis::QueryResult* r = facts.result;
    lines.push_back("reduction " + (r ? r->reduction + " (" + r->count_encoding + ")" : facts.reduction));
    if (r) {
        lines.push_back(format("ms: render %.1f  compare %.1f  reduce %.1f  total %.1f  frame %.0f", r->timing_ms.render,
                               r->timing_ms.compare, r->timing_ms.reduce, r->timing_ms.total, facts.frame_ms));
        for (const synvis::TargetResult& t : r->targets) lines.push_back(targetLine(t));
    } else {
        lines.push_back("ms: -");
    }
    lines.insert(lines.end(), facts.notes.begin(), facts.notes.end());
    return lines;
}

void paintOverlay(TextCanvas& canvas, const StripLayout& layout, const std::vector<std::string>& lines,
                  const std::array<Tile, kSlotCount>& tiles) {
    const int line_height = cellHeight(kOverlayScale);
    // Lines longer than the window are cut: the overlay never wraps into the lines the test reads.
    const int max_chars = std::max(1, (canvas.width() - 2 * kOverlayLeft) / cellWidth(kOverlayScale));
    int widest = 0;
    for (const std::string& line : lines)
        widest = std::max(widest, textWidth(line.substr(0, std::size_t(max_chars)), kOverlayScale));
    const int panel_height = int(lines.size()) * line_height + 2 * (kOverlayTop - 4);
    const int main_bottom_row = layout.window_height - layout.main_view.y;  // top-down: the main view ends here
    canvas.fillRect(4, 4, widest + 2 * (kOverlayLeft - 4), std::min(panel_height, main_bottom_row - 4), {0, 0, 0, 160});
    for (std::size_t k = 0; k < lines.size(); ++k) {
        const int top = kOverlayTop + int(k) * line_height;
        if (top + line_height > main_bottom_row) break;
        canvas.drawText(kOverlayLeft, top, lines[k].substr(0, std::size_t(max_chars)), kOverlayScale, kTextColor);
    }
    const std::string help =
        "a/d w/s drag: move   1/2/3 algorithm   b back end   r reduction   o observer   p screenshot   q quit";
    canvas.drawText(kOverlayLeft, main_bottom_row - cellHeight(1) - 2, help, 1, {230, 230, 230, 255});

    for (int i = 0; i < kSlotCount; ++i) {
        const Rect& tile = layout.tiles[std::size_t(i)];
        const int label_top = layout.window_height - (tile.y + tile.height) - kLabelGap - 7;
        canvas.drawText(tile.x, label_top, kSlotNames[std::size_t(i)], 1, {220, 220, 220, 255});
        const std::string& note = tiles[std::size_t(i)].note;
        if (!tiles[std::size_t(i)].image.rgba.empty() || note.empty()) continue;
        const int note_top = layout.window_height - (tile.y + tile.height / 2) - 4;
        const int chars = std::max(1, tile.width / cellWidth(1));
        const std::string shown = note.substr(0, std::size_t(chars));
        canvas.drawText(tile.x + (tile.width - textWidth(shown, 1)) / 2, note_top, shown, 1, {170, 170, 170, 255});
    }
}

}  // namespace synvis_demo
