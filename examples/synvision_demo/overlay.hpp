// The on-screen overlay: what the query found and how (docs/guide/demo.md), painted with
// the embedded font. Its text layout is part of what the screenshot test reads back:
//   scale 2 (cells 12 x 18 px), line k's top 10 + 18 k px below the window's top, 10 px from the left;
//   lines 0-4 the scene, the eye, the algorithm and back end, the reduction, the times; then one line
//   per target, "NAME: visible V of T (P%)  hazy H  hidden X"; then notes and errors.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "pass_tiles.hpp"
#include "strip_layout.hpp"
#include "text_canvas.hpp"

namespace synvis {
struct QueryResult;
struct Observer;
}  // namespace synvis

namespace synvis_demo {

constexpr int kOverlayScale = 2;
constexpr int kOverlayLeft = 10, kOverlayTop = 10;
constexpr int kFirstTargetLine = 5;
constexpr Rgba kTextColor = {255, 255, 255, 255};

struct OverlayFacts {
    std::string scene, backend, context, reduction, algorithm;
    const synvis::Observer* observer = nullptr;
    const synvis::QueryResult* result = nullptr;  // null when the query failed
    double frame_ms = 0;
    std::vector<std::string> notes;  // errors and what a key just did
};

std::vector<std::string> overlayLines(const OverlayFacts& facts);

// Paints the lines on a dark panel, the tile labels and the notes of empty tiles into `canvas`
// (already the window's size).
void paintOverlay(TextCanvas& canvas, const StripLayout& layout, const std::vector<std::string>& lines,
                  const std::array<Tile, kSlotCount>& tiles);

}  // namespace synvis_demo
