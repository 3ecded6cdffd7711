// Where a batched frame draws: each observer's scene pass and each (observer, target) "target alone"
// pass at its own pixels (page_assignment.hpp says why), on scene pages and atlas pages, each page a
// render target that holds rectangles that do not overlap.
#pragma once
#include <string>
#include <vector>

#include <synvis/algorithm.hpp>
#include <synvis/scene.hpp>

#include "core/query/pass_planner.hpp"
#include "core/rhi/rhi.hpp"

namespace synvis {

struct ObserverSlot {
    Observer observer;
    PassPlan plan;
    int page = -1;        // its scene page; -1 when no target of it is drawn (no pass at all)
    rhi::Rect region;     // what its scene pass clears and draws: the bounding box of its targets' rectangles
};

struct PairSlot {
    int observer = 0;  // index into FrameLayout::observers
    int target = 0;    // index into that observer's plan.targets
    int page = 0;      // its atlas page; the rectangle is the target's own (plan.targets[target].rect)
};

struct FrameLayout {
    std::vector<ObserverSlot> observers;
    std::vector<PairSlot> pairs;                     // grouped by observer, in observer order
    std::vector<rhi::Rect> scene_pages, atlas_pages; // what is used of each (its bounding box)
    rhi::RenderTargetDesc scene_desc, atlas_desc;    // what every page holds: the union of the plans'
    int page_width = 0, page_height = 0;             // every page: the largest view in each direction
};

// Plans every observer, then assigns pages.
FrameLayout layoutFrame(const Scene& scene, const std::vector<Observer>& observers, Algorithm algorithm,
                        const PlanOptions& plan);

// The layout as `--explain` prints it: pages, passes and pairs, the read-backs, what was left out.
std::string explainLayout(const FrameLayout& layout, const Scene& scene, Algorithm algorithm);

}  // namespace synvis
