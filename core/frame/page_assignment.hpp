// Rectangles that must stay where they are onto the fewest pages where none overlaps another.
//
// Why they stay where they are: rasterisation is exact only at the view's own window coordinates.
// Measured on llvmpipe, a figure of 12,000 triangles drawn with its viewport moved by a whole number
// of pixels covers one pixel more or less now and then (window coordinates are float, and the sum
// rounds differently at another magnitude before the rasteriser snaps it to its sub-pixel grid);
// depths and interpolated colours move by a unit too. So a batched frame draws every view and every
// target's rectangle at its own pixels, and packs them onto pages (render targets) by stacking, not
// by moving: a page holds any rectangles that do not overlap.
#pragma once
#include <vector>

#include <synvis/pixel_rect.hpp>

namespace synvis {

struct PageAssignment {
    std::vector<int> page_of;            // per rectangle, in input order
    std::vector<PixelRect> page_extent;  // per page: the bounding box of what lies on it
};

// First fit, in input order: each rectangle goes to the first page where it overlaps nothing
// already there. Deterministic; empty rectangles get page -1.
PageAssignment assignPages(const std::vector<PixelRect>& rects);

}  // namespace synvis
