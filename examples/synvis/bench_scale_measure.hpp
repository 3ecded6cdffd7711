// One configuration of `synvis bench scale`: a generated scene with so many observers and targets at
// one view size, timed as a batched frame, one observer and target at a time, and against the Embree
// peer, all in the same loop so that drift on a shared machine falls on every method alike.
#pragma once
#include <string>
#include <vector>

#include <synvis/algorithm.hpp>
#include <synvis/session.hpp>
#include <synvis/status.hpp>

namespace synvis::cli {

struct ScaleConfig {
    int observers = 1, targets = 1, side = 128;
    long pairs() const { return long(observers) * long(targets); }
};

struct ScaleMeasureOptions {
    Algorithm algorithm = Algorithm::FalseColor;
    int frames = 3;   // timed frames, after one warm-up frame
    int walls = 40;
    std::vector<std::string> target_models;  // empty: box targets
    // Where one one-by-one frame would take longer than this, it is not run (or, when the warm-up
    // frame already took longer, not run again).
    double one_by_one_budget_ms = 20000;
    // The caller's guess at one one-by-one frame (from earlier configurations); < 0: no guess.
    double one_by_one_estimate_ms = -1;
    // > 0: the batched frame (and one by one, where it runs) also with this level-of-detail bound.
    double lod_error_px = 0.0;
    double lod_relative = 0.02;  // with it (QueryOptions::lod_relative); 0: the pixel bound alone
};

// Milliseconds are medians per frame (all observers); -1 where not measured.
struct ScaleRow {
    ScaleConfig config;
    int pairs_drawn = 0, scene_pages = 0, atlas_pages = 0;
    bool batched = false;             // the frame really ran batched
    std::string not_batched_reason;
    std::string backend, context;
    double batched_ms = -1;
    // Where the batched frame's time goes (medians): "render 9.1, read-back 0.8, compare 0.6 ms".
    std::string batched_split;
    double one_by_one_ms = -1;
    int one_by_one_frames = 0;        // 0: skipped
    std::string one_by_one_note;      // why skipped, or that only the warm-up frame ran
    bool counts_checked = false, counts_match = true;
    std::string mismatch;             // the first differing (observer, target), when they differ
    double embree_view_ms = -1, embree_rect_ms = -1, embree_los_ms = -1;
    // With a level-of-detail bound (ScaleMeasureOptions::lod_error_px): its frames, the build of the
    // levels (once per scene), and how far its visible fractions lie from full detail's, in
    // percentage points over every pair full detail sees.
    double lod_batched_ms = -1, lod_one_by_one_ms = -1, lod_build_ms = -1;
    double lod_mean_error_pp = -1, lod_worst_error_pp = -1;
    bool lod_counts_match = true;  // batched with the bound equals one by one with it
};

Result<ScaleRow> measureScaleConfig(Session& session, const ScaleConfig& config, const ScaleMeasureOptions& options);

}  // namespace synvis::cli
