#include "text_canvas.hpp"

#include <algorithm>

#include "bitmap_font.hpp"

namespace synvis_demo {

void TextCanvas::reset(int width, int height) {
    width_ = std::max(width, 0);
    height_ = std::max(height, 0);
    pixels_.assign(std::size_t(width_) * std::size_t(height_) * 4, 0);
}

void TextCanvas::set(int x, int y, Rgba color) {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
    std::copy(color.begin(), color.end(), &pixels_[(std::size_t(y) * std::size_t(width_) + std::size_t(x)) * 4]);
}

void TextCanvas::fillRect(int x, int y, int w, int h, Rgba color) {
    for (int row = y; row < y + h; ++row)
        for (int column = x; column < x + w; ++column) set(column, row, color);
}

void TextCanvas::drawText(int x, int y, const std::string& text, int scale, Rgba color) {
    for (std::size_t i = 0; i < text.size(); ++i) {
        const int left = x + int(i) * cellWidth(scale);
        for (int r = 0; r < kGlyphHeight; ++r) {
            const std::uint8_t bits = glyphRow(text[i], r);
            for (int c = 0; c < kGlyphWidth; ++c)
                if (bits & (0x10 >> c)) fillRect(left + c * scale, y + r * scale, scale, scale, color);
        }
    }
}

int textWidth(const std::string& text, int scale) { return int(text.size()) * cellWidth(scale) - scale; }

}  // namespace synvis_demo
