// A frame: every observer against every target at once (docs/design.md, "A frame, not a query").
#pragma once
#include <string>
#include <vector>

#include <synvis/evaluation_options.hpp>
#include <synvis/reduction.hpp>
#include <synvis/results.hpp>
#include <synvis/sampling.hpp>

namespace synvis {

// A query's options (reduction, plan, pictures, level of detail, samples), and how the frame is laid out.
struct FrameOptions : QueryOptions {
    // true: the observers' scene passes and every (observer, target) "target alone" pass drawn
    // onto a few render targets (pages) with no wait in between, each at its own pixels, counts from
    // one read-back per page.
    // false: each observer and each target its own passes (Session::evaluate, the reference path),
    // reduced with `reduction`. Both give the same counts, bit for bit.
    bool batch = true;
};

struct FrameResult {
    // One per observer, in the order given; each lists the scene's targets in file order.
    std::vector<QueryResult> observers;
    TimingMs timing_ms;  // the whole frame (render: drawing; compare: classifying; reduce: read-backs)
    bool batched = false;
    std::string not_batched_reason;  // why the frame ran one at a time, when it did
    int scene_pages = 0, atlas_pages = 0;  // render targets drawn (batched)
    int pairs_drawn = 0;  // (observer, target) pairs that cost a pass; the rest were out of view or range
};

}  // namespace synvis
