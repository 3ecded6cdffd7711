// The page assignment behind batched frames: rectangles keep their place, none overlaps another on
// its page, and the same input gives the same pages.
#include <doctest/doctest.h>

#include "core/frame/page_assignment.hpp"

using namespace synvis;

namespace {

bool overlap(const PixelRect& a, const PixelRect& b) {
    return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

std::vector<PixelRect> scattered(int n) {
    std::vector<PixelRect> rects;
    for (int i = 0; i < n; ++i) rects.push_back({(i * 37) % 200, (i * 53) % 180, 1 + (i * 13) % 60, 1 + (i * 29) % 50});
    return rects;
}

}  // namespace

TEST_SUITE("frame") {
    TEST_CASE("no two rectangles on a page overlap, and each page's extent holds its rectangles") {
        const std::vector<PixelRect> rects = scattered(300);
        const PageAssignment a = assignPages(rects);
        REQUIRE(a.page_of.size() == rects.size());
        for (std::size_t i = 0; i < rects.size(); ++i) {
            const int page = a.page_of[i];
            REQUIRE(page >= 0);
            REQUIRE(page < int(a.page_extent.size()));
            const PixelRect& e = a.page_extent[std::size_t(page)];
            CHECK(rects[i].x >= e.x);
            CHECK(rects[i].y >= e.y);
            CHECK(rects[i].x + rects[i].width <= e.x + e.width);
            CHECK(rects[i].y + rects[i].height <= e.y + e.height);
            for (std::size_t j = 0; j < i; ++j)
                if (a.page_of[j] == page) CHECK_FALSE(overlap(rects[i], rects[j]));
        }
    }

    TEST_CASE("first fit: a rectangle goes to the first page with room, so disjoint ones share page 0") {
        const PageAssignment a = assignPages({{0, 0, 10, 10}, {10, 0, 10, 10}, {5, 5, 10, 10}, {100, 100, 1, 1}});
        REQUIRE(a.page_of.size() == 4);
        CHECK(a.page_of[0] == 0);
        CHECK(a.page_of[1] == 0);  // touching is not overlapping
        CHECK(a.page_of[2] == 1);
        CHECK(a.page_of[3] == 0);
        REQUIRE(a.page_extent.size() == 2);
        CHECK(a.page_extent[0] == PixelRect{0, 0, 101, 101});
        CHECK(a.page_extent[1] == PixelRect{5, 5, 10, 10});
    }

    TEST_CASE("the same input gives the same pages; empty rectangles get none") {
        std::vector<PixelRect> rects = scattered(120);
        rects.push_back({3, 3, 0, 5});
        const PageAssignment a = assignPages(rects), b = assignPages(rects);
        CHECK(a.page_of == b.page_of);
        CHECK(a.page_of.back() == -1);
    }
}
