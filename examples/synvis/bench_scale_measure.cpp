#include "examples/synvis/bench_scale_measure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "core/util/clock.hpp"
#include "examples/synvis/bench_timing.hpp"
#include "examples/synvis/scale_scene.hpp"
#if SYNVIS_WITH_EMBREE
#include "raycast/embree_scene.hpp"
#include "raycast/line_of_sight.hpp"
#include "raycast/pixel_rays.hpp"
#endif

namespace synvis::cli {
namespace {

std::string seconds(double ms) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f s", ms / 1000.0);
    return text;
}

// Empty when both frames counted alike; else the first (observer, target) that differs, in words.
std::string firstDifference(const FrameResult& batched, const FrameResult& single) {
    if (batched.observers.size() != single.observers.size())
        return std::to_string(batched.observers.size()) + " observers batched, " +
               std::to_string(single.observers.size()) + " one by one";
    for (std::size_t i = 0; i < batched.observers.size(); ++i) {
        const QueryResult& a = batched.observers[i];
        const QueryResult& b = single.observers[i];
        if (a.targets.size() != b.targets.size())
            return a.observer + ": " + std::to_string(a.targets.size()) + " targets batched, " +
                   std::to_string(b.targets.size()) + " one by one";
        for (std::size_t t = 0; t < a.targets.size(); ++t) {
            const TargetResult& x = a.targets[t];
            const TargetResult& y = b.targets[t];
            if (x.name == y.name && x.total == y.total && x.visible == y.visible && x.hazy == y.hazy &&
                x.status == y.status)
                continue;
            const auto counts = [](const TargetResult& r) {
                return r.name + " total " + std::to_string(r.total) + " visible " + std::to_string(r.visible) +
                       " hazy " + std::to_string(r.hazy) + " " + to_string(r.status);
            };
            return a.observer + ": batched " + counts(x) + " vs one by one " + counts(y);
        }
    }
    return {};
}

Error framing(const std::string& what, const Error& error) { return {error.kind, what + ": " + error.message}; }

// Mean and worst |visible fraction with levels - at full detail| in percentage points, over the pairs
// full detail sees.
void lodErrors(const FrameResult& full, const FrameResult& lod, ScaleRow& row) {
    double sum = 0, worst = 0;
    long n = 0;
    for (std::size_t o = 0; o < full.observers.size() && o < lod.observers.size(); ++o)
        for (std::size_t t = 0; t < full.observers[o].targets.size() && t < lod.observers[o].targets.size(); ++t) {
            const TargetResult& a = full.observers[o].targets[t];
            if (a.total == 0) continue;
            const double e = 100.0 * std::fabs(lod.observers[o].targets[t].visible_fraction - a.visible_fraction);
            sum += e;
            worst = std::max(worst, e);
            ++n;
        }
    row.lod_mean_error_pp = n > 0 ? sum / double(n) : 0.0;
    row.lod_worst_error_pp = worst;
}

#if SYNVIS_WITH_EMBREE
// Every observer's rays, one observer after another, as a ray-casting simulation would run a frame.
Result<double> pixelRaysMs(const raycast::EmbreeScene& embree, const std::vector<Observer>& observers,
                           bool whole_view) {
    raycast::PixelRayOptions options;
    options.whole_view = whole_view;
    double ms = 0;
    for (const Observer& observer : observers) {
        auto rays = raycast::castPixelRays(embree, observer, options);
        if (!rays) return rays.error();
        ms += rays->time_ms;
    }
    return ms;
}

double lineOfSightMs(const raycast::EmbreeScene& embree, const std::vector<Observer>& observers) {
    const raycast::LineOfSightTest& twelve = raycast::classicLineOfSightTests().back();
    const auto t0 = Clock::now();
    std::size_t seen = 0;
    for (const Observer& observer : observers)
        for (const raycast::LineOfSightTarget& t : raycast::lineOfSight(embree, observer, twelve)) seen += t.visible;
    const double ms = msSince(t0);
    (void)seen;
    return ms;
}
#endif

}  // namespace

Result<ScaleRow> measureScaleConfig(Session& session, const ScaleConfig& config, const ScaleMeasureOptions& o) {
    ScaleSceneOptions scene_options;
    scene_options.observers = config.observers;
    scene_options.targets = config.targets;
    scene_options.walls = o.walls;
    scene_options.width = scene_options.height = config.side;
    scene_options.target_models = o.target_models;
    Result<Scene> made = makeScaleScene(scene_options);
    if (!made) return made.error();
    const Scene scene = std::move(*made);  // outlives the Embree scene, which reads its meshes
    SYNVIS_TRY(session.setScene(scene));
    const std::vector<Observer>& observers = scene.observers;
    double lod_build_ms = -1;
    if (o.lod_error_px > 0.0) {
        const auto t_levels = Clock::now();
        SYNVIS_TRY(session.prepareLevelsOfDetail());
        lod_build_ms = msSince(t_levels);
    }
#if SYNVIS_WITH_EMBREE
    auto embree = raycast::EmbreeScene::build(scene);
    if (!embree) return framing("embree", embree.error());
#endif

    ScaleRow row;
    row.config = config;
    row.lod_build_ms = lod_build_ms;
    FrameOptions batched_frame, single_frame;
    batched_frame.batch = true;
    single_frame.batch = false;
    FrameOptions lod_batched = batched_frame, lod_single = single_frame;
    lod_batched.lod_error_px = lod_single.lod_error_px = o.lod_error_px;
    lod_batched.lod_relative = lod_single.lod_relative = o.lod_relative;
    std::vector<double> lod_batched_ms, lod_single_ms;
    bool run_single = o.one_by_one_estimate_ms < 0 || o.one_by_one_estimate_ms <= o.one_by_one_budget_ms;
    if (!run_single)
        row.one_by_one_note = "skipped: about " + seconds(o.one_by_one_estimate_ms) + " a frame, over the budget of " +
                              seconds(o.one_by_one_budget_ms);
    double single_warmup_ms = -1;
    std::vector<double> batched_ms, single_ms, view_ms, rect_ms, los_ms, render_ms, read_ms, compare_ms;

    // Frame -1 warms up (shaders, uploads, caches); each method runs once per frame, in turn.
    for (int frame = -1; frame < o.frames; ++frame) {
        auto t0 = Clock::now();
        Result<FrameResult> batched = session.evaluateFrame(observers, o.algorithm, batched_frame);
        const double b_ms = msSince(t0);
        if (!batched) return framing("batched frame", batched.error());
        if (frame >= 0) {
            batched_ms.push_back(b_ms);
            render_ms.push_back(batched->timing_ms.render);
            read_ms.push_back(batched->timing_ms.reduce);
            compare_ms.push_back(batched->timing_ms.compare);
        }
        if (frame == -1) {
            row.pairs_drawn = batched->pairs_drawn;
            row.scene_pages = batched->scene_pages;
            row.atlas_pages = batched->atlas_pages;
            row.batched = batched->batched;
            row.not_batched_reason = batched->not_batched_reason;
            if (!batched->observers.empty())
                row.backend = batched->observers.front().backend, row.context = batched->observers.front().context;
        }

        if (o.lod_error_px > 0.0) {
            t0 = Clock::now();
            Result<FrameResult> lod = session.evaluateFrame(observers, o.algorithm, lod_batched);
            const double l_ms = msSince(t0);
            if (!lod) return framing("batched frame with levels of detail", lod.error());
            if (frame >= 0) lod_batched_ms.push_back(l_ms);
            if (frame == -1) lodErrors(*batched, *lod, row);
            if (run_single) {
                t0 = Clock::now();
                Result<FrameResult> lod_one = session.evaluateFrame(observers, o.algorithm, lod_single);
                const double s_ms = msSince(t0);
                if (!lod_one) return framing("one-by-one frame with levels of detail", lod_one.error());
                if (frame >= 0) lod_single_ms.push_back(s_ms);
                if (row.lod_counts_match && !firstDifference(*lod, *lod_one).empty()) {
                    row.lod_counts_match = false;
                    row.counts_match = false;
                    row.mismatch = "with levels of detail: " + firstDifference(*lod, *lod_one);
                }
            }
        }

        if (run_single) {
            t0 = Clock::now();
            Result<FrameResult> single = session.evaluateFrame(observers, o.algorithm, single_frame);
            const double s_ms = msSince(t0);
            if (!single) return framing("one-by-one frame", single.error());
            row.counts_checked = true;
            if (row.counts_match) {
                row.mismatch = firstDifference(*batched, *single);
                row.counts_match = row.mismatch.empty();
            }
            if (frame >= 0) single_ms.push_back(s_ms);
            if (frame == -1 && s_ms > o.one_by_one_budget_ms) {
                single_warmup_ms = s_ms;
                run_single = false;
                row.one_by_one_note = "only the warm-up frame ran: " + seconds(s_ms) + ", over the budget of " +
                                      seconds(o.one_by_one_budget_ms);
            }
        }

#if SYNVIS_WITH_EMBREE
        Result<double> view = pixelRaysMs(**embree, observers, true);
        if (!view) return framing("embree rays over each view", view.error());
        Result<double> rect = pixelRaysMs(**embree, observers, false);
        if (!rect) return framing("embree rays over each target's rectangle", rect.error());
        const double los = lineOfSightMs(**embree, observers);
        if (frame >= 0) view_ms.push_back(*view), rect_ms.push_back(*rect), los_ms.push_back(los);
#endif
    }

    row.batched_ms = medianOf(batched_ms);
    if (!lod_batched_ms.empty()) row.lod_batched_ms = medianOf(lod_batched_ms);
    if (!lod_single_ms.empty()) row.lod_one_by_one_ms = medianOf(lod_single_ms);
    char split[128];
    std::snprintf(split, sizeof split, "render %.2f, read-back %.2f, compare %.2f ms", medianOf(render_ms),
                  medianOf(read_ms), medianOf(compare_ms));
    row.batched_split = split;
    if (!single_ms.empty()) {
        row.one_by_one_ms = medianOf(single_ms);
        row.one_by_one_frames = int(single_ms.size());
    } else if (single_warmup_ms >= 0) {
        row.one_by_one_ms = single_warmup_ms;
        row.one_by_one_frames = 1;
    }
    if (!view_ms.empty()) {
        row.embree_view_ms = medianOf(view_ms);
        row.embree_rect_ms = medianOf(rect_ms);
        row.embree_los_ms = medianOf(los_ms);
    }
    return row;
}

}  // namespace synvis::cli
