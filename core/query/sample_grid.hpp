// Samples per pixel (`--samples N`). Every pass runs on the observer held at its samples: width*sx
// by height*sy, the same projection, a sx x sy block of texels per pixel. So every sample is a
// texel of that larger view, and each algorithm, reduction and back end counts it unchanged. Two
// ways fill that view:
// - supersampled, on every back end: the larger view is drawn, its texel centres a regular grid;
// - multisampled, where the device declares N (fbo-mrt, GL 3.2 multisampled textures): each scene
//   pass draws the observer's own pixels with N samples where the context puts them, and the device
//   writes each sample into its texel of the block (rhi::RenderTargetDesc::multisample). The
//   planner then keeps every rectangle whole blocks.
#pragma once
#include <string>
#include <vector>

#include <synvis/observer.hpp>
#include <synvis/results.hpp>
#include <synvis/sampling.hpp>
#include <synvis/status.hpp>

#include "core/rhi/device_declaration.hpp"
#include "core/rhi/rhi.hpp"

namespace synvis {

struct SampleGrid {
    int columns = 1, rows = 1;  // sx, sy
    bool multisample = false;   // drawn with multisampled attachments, not supersampled
    int samples() const { return columns * rows; }
};

// The grid of N = 1, 2, 4, 8, 16 (1x1, 2x1, 2x2, 4x2, 4x4); any other N is BadInput naming those.
Result<SampleGrid> sampleGridFor(int samples);
// ... drawn as `pattern` asks on a device that declares `device`: multisampled where it has N
// (Auto or Multisample), supersampled otherwise; Multisample where it has not is Unavailable,
// naming the counts it has and why (`device_name`, its caps).
Result<SampleGrid> sampleGridFor(int samples, SamplePattern pattern, const rhi::DeviceDeclaration& device,
                                 const std::string& device_name, const Caps& caps);
// What the render targets are told: the grid where multisampled, else 1x1.
rhi::MultisampleGrid multisampleGridOf(const SampleGrid& grid);
// For passes of an observer already held at its samples, with the pattern resolved (Session does):
// the grid where Multisample, else 1x1.
rhi::MultisampleGrid multisampleGridOf(int samples, SamplePattern resolved);
// The pattern a grid ran as, for results and retries: Multisample or Grid, never Auto.
SamplePattern samplePatternOf(const SampleGrid& grid);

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

// "samples: 4 per pixel (2x2 grid), drawn at 1024x1024" (`--explain`); multisampled, the positions
// the device declares.
std::string describeSampleGrid(const Observer& observer, const SampleGrid& grid,
                               const rhi::DeviceDeclaration& device);

}  // namespace synvis
