// An RGBA picture the size of the window, rows top-down, that the overlay (panels and text) is
// painted into on the CPU and then laid over the frame in one textured quad.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace synvis_demo {

using Rgba = std::array<std::uint8_t, 4>;

// Text cells at scale s: glyphs 5s x 7s, advancing (5 + 1)s across and (7 + 2)s down.
constexpr int cellWidth(int scale) { return 6 * scale; }
constexpr int cellHeight(int scale) { return 9 * scale; }

class TextCanvas {
public:
    void reset(int width, int height);  // all transparent
    int width() const { return width_; }
    int height() const { return height_; }
    const std::uint8_t* data() const { return pixels_.data(); }

    // (x, y) the top-left corner, y counted down from the top row.
    void fillRect(int x, int y, int w, int h, Rgba color);
    void drawText(int x, int y, const std::string& text, int scale, Rgba color);

private:
    void set(int x, int y, Rgba color);
    int width_ = 0, height_ = 0;
    std::vector<std::uint8_t> pixels_;
};

int textWidth(const std::string& text, int scale);

}  // namespace synvis_demo
