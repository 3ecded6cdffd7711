#include "core/frame/page_assignment.hpp"

#include <algorithm>
#include <map>
#include <utility>

namespace synvis {
namespace {

bool overlap(const PixelRect& a, const PixelRect& b) {
    return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

// A page's rectangles, indexed by the coarse cells they touch, so that a frame of thousands of
// rectangles tests each against its neighbours only.
class Page {
public:
    static constexpr int kCell = 32;

    bool fits(const PixelRect& r) const {
        for (int cy = r.y / kCell; cy <= (r.y + r.height - 1) / kCell; ++cy)
            for (int cx = r.x / kCell; cx <= (r.x + r.width - 1) / kCell; ++cx) {
                auto found = cells_.find({cx, cy});
                if (found == cells_.end()) continue;
                for (int i : found->second)
                    if (overlap(rects_[std::size_t(i)], r)) return false;
            }
        return true;
    }

    void add(const PixelRect& r) {
        const int index = int(rects_.size());
        rects_.push_back(r);
        for (int cy = r.y / kCell; cy <= (r.y + r.height - 1) / kCell; ++cy)
            for (int cx = r.x / kCell; cx <= (r.x + r.width - 1) / kCell; ++cx) cells_[{cx, cy}].push_back(index);
        if (extent_.empty()) {
            extent_ = r;
        } else {
            const int x0 = std::min(extent_.x, r.x), y0 = std::min(extent_.y, r.y);
            const int x1 = std::max(extent_.x + extent_.width, r.x + r.width);
            const int y1 = std::max(extent_.y + extent_.height, r.y + r.height);
            extent_ = {x0, y0, x1 - x0, y1 - y0};
        }
    }

    const PixelRect& extent() const { return extent_; }

private:
    std::vector<PixelRect> rects_;
    std::map<std::pair<int, int>, std::vector<int>> cells_;
    PixelRect extent_;
};

}  // namespace

PageAssignment assignPages(const std::vector<PixelRect>& rects) {
    PageAssignment out;
    std::vector<Page> pages;
    for (const PixelRect& r : rects) {
        if (r.empty() || r.x < 0 || r.y < 0) {
            out.page_of.push_back(-1);
            continue;
        }
        std::size_t page = 0;
        while (page < pages.size() && !pages[page].fits(r)) ++page;
        if (page == pages.size()) pages.emplace_back();
        pages[page].add(r);
        out.page_of.push_back(int(page));
    }
    for (const Page& p : pages) out.page_extent.push_back(p.extent());
    return out;
}

}  // namespace synvis
