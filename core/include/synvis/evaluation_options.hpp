// What an evaluation is asked to do: the options one query (Session::evaluate) and a frame
// (Session::evaluateFrame, World::evaluate) share. FrameOptions adds what only a frame has.
#pragma once
#include <functional>
#include <string>

#include <synvis/pass_image.hpp>
#include <synvis/reduction.hpp>
#include <synvis/sampling.hpp>

namespace synvis {

struct QueryOptions {
    Reduction reduction;
    bool plan = true;             // false: the unplanned run (everything drawn), for comparison
    std::string dump_images_dir;  // non-empty: write a PNG of every pass there
    // Set: every pass's picture is handed here as well (in memory, on the calling thread, during
    // the evaluation); with or without dump_images_dir. Costs a read-back per pass and a depth
    // texture per view: off by default. A batched frame hands them out too, one observer per page.
    std::function<void(const PassImage&)> pass_images;
    // Level of detail (`--lod-error PX`): > 0 draws each object at the coarsest simplified level
    // whose measured geometric error projects to at most this many pixels at its distance, the
    // same level in the scene pass and alone. Counts then differ from full detail's near
    // silhouettes (bench accuracy measures by how much). 0, the default: full detail, exact.
    double lod_error_px = 0.0;
    // With lod_error_px > 0, a level is taken only if the silhouette band it can move (its projected
    // error times the object's projected perimeter) stays within this fraction of the object's
    // projected area, both from its bounding box's projected rectangle: a pixel bound alone lets a
    // 31-pixel figure lose a fifth of itself. 0: the pixel bound alone.
    double lod_relative = 0.02;
    // Samples per pixel (`--samples N`): 1, 2, 4, 8 or 16. Counts are then in samples and
    // QueryResult::samples_per_pixel says N; any other N is BadInput, and so is a view whose samples
    // are more than the context renders (they are held width*sx by height*sy, a 2x1, 2x2, 4x2 or 4x4
    // block per pixel, however they were drawn).
    int samples = 1;
    // Where they lie (`--sampling`): multisampled attachments where the back end has them for N,
    // else a supersampled regular grid (Auto); or one of the two, asked for (see <synvis/sampling.hpp>).
    // QueryResult::sample_pattern says which ran.
    SamplePattern sample_pattern = SamplePattern::Auto;
};

}  // namespace synvis
