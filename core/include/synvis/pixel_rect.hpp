// A rectangle of an observer's pixels: window coordinates, y = 0 the bottom row (docs/design.md).
#pragma once

namespace synvis {

struct PixelRect {
    int x = 0, y = 0, width = 0, height = 0;
    bool empty() const { return width <= 0 || height <= 0; }
    long long area() const { return empty() ? 0 : (long long)width * height; }
    bool operator==(const PixelRect& o) const {
        return x == o.x && y == o.y && width == o.width && height == o.height;
    }
    bool operator!=(const PixelRect& o) const { return !(*this == o); }
};

}  // namespace synvis
