// Supersampling (`--samples N`): N samples per pixel on a regular sx x sy grid, drawn as the same
// observer at width*sx by height*sy with the same projection, so every sample is a pixel of that
// larger view and each algorithm, reduction and back end counts it unchanged. This is the portable
// path: real multisampled attachments (MSAA textures read per sample with texelFetch) would need
// per-back-end code and GL 3.2, and are not used.
#pragma once
#include <string>
#include <vector>

#include <synvis/observer.hpp>
#include <synvis/results.hpp>
#include <synvis/status.hpp>

#include "core/rhi/device_declaration.hpp"

namespace synvis {

struct SampleGrid {
    int columns = 1, rows = 1;  // sx, sy
    int samples() const { return columns * rows; }
};

// The grid of N = 1, 2, 4, 8, 16 (1x1, 2x1, 2x2, 4x2, 4x4); any other N is BadInput naming those.
Result<SampleGrid> sampleGridFor(int samples);

// "1, 2, 4, 8 or 16": what sampleGridFor accepts, for messages and the CLI.
const char* allowedSampleCounts();

// The observer drawn at the grid's samples: width*sx by height*sy, its projection's aspect kept, so
// pixel (x, y)'s samples lie at (x + (i + 0.5)/sx, y + (j + 0.5)/sy). The observer itself for 1x1.
Observer sampleSpaceObserver(const Observer& observer, const SampleGrid& grid);
std::vector<Observer> sampleSpaceObservers(const std::vector<Observer>& observers, const SampleGrid& grid);

// BadInput naming the observer, the grid and the limit when the supersampled view is larger than the
// device draws (its largest render target, which includes the texture, renderbuffer and viewport
// limits that apply) or holds more samples than a 32-bit count can (2^32 - 1).
Status checkSampleSpace(const Observer& observer, const SampleGrid& grid, const rhi::DeviceDeclaration& device);

// A rectangle of samples as the pixels it touches: the min floored, the max ceiled.
PixelRect pixelRectOfSamples(const PixelRect& samples, const SampleGrid& grid);

// A result drawn in sample space told in the observer's pixels: width and height the observer's,
// screen rectangles in pixels, samples_per_pixel set. Counts stay in samples.
void toPixelSpace(QueryResult& result, const Observer& observer, const SampleGrid& grid);

// "samples: 4 per pixel (2x2 grid), drawn at 1024x1024" (`--explain`).
std::string describeSampleGrid(const Observer& observer, const SampleGrid& grid);

}  // namespace synvis
