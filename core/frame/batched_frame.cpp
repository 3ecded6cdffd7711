#include "core/frame/batched_frame.hpp"

#include <algorithm>

#include "core/counting/class_counting.hpp"
#include "core/detection/apparent_contrast.hpp"
#include "core/query/pass_images.hpp"
#include "core/frame/page_pixels.hpp"
#include "core/query/pixel_compare.hpp"
#include "core/query/query_passes.hpp"
#include "core/query/sample_grid.hpp"
#include "core/util/clock.hpp"

namespace synvis {
namespace {

// What the frame's compares read: the union of every observer's algorithm needs.
AlgorithmNeeds frameNeeds(const FrameLayout& layout) {
    AlgorithmNeeds all;
    for (const ObserverSlot& o : layout.observers) {
        if (o.page < 0) continue;
        const AlgorithmNeeds n = needsOf(o.plan.compare_as);
        // The compare's, or kept for contrast (planContrastColour); an unplanned run draws every
        // attachment but reads only what its compare needs.
        all.scene_color |= o.plan.enabled ? o.plan.scene_color : n.scene_color;
        all.scene_id |= n.scene_id;
        all.target_only_color |= n.target_only_color;
        all.depth_textures |= n.depth_textures;
    }
    return all;
}

// The pages of one kind, made (or grown) to the largest view.
Result<std::vector<rhi::RenderTargetId>> pagesFor(FrameResources& resources, const rhi::RenderTargetDesc& kind,
                                                  std::size_t count, const FrameLayout& layout,
                                                  const rhi::DeviceDeclaration& declared,
                                                  std::vector<rhi::RenderTargetDesc>& made) {
    std::vector<rhi::RenderTargetId> ids;
    made.clear();
    for (std::size_t p = 0; p < count; ++p) {
        rhi::RenderTargetDesc desc = kind;
        desc.label = kind.label + " " + std::to_string(p);
        desc.width = layout.page_width;
        desc.height = layout.page_height;
        rhi::RenderTargetDesc actual;
        auto id = resources.page(desc, declared.max_target_width, declared.max_target_height, &actual);
        if (!id) return id.error();
        ids.push_back(*id);
        made.push_back(actual);
    }
    return ids;
}

// One pair's classes: the scene page and the atlas page both hold the pair's pixels where they lie
// in the observer's view. Where the scene's colour was read back, also the apparent contrast of what
// is seen of the target against the pixels around it.
ClassCounts countPair(const ObserverSlot& o, const PairSlot& pair, const PagePixels& scene, const PagePixels& atlas,
                      int ring_px, ContrastMeasure& contrast, ClassImage* classes) {
    static const std::uint8_t kNone[4] = {0, 0, 0, 0};
    const PlannedTarget& planned = o.plan.targets[std::size_t(pair.target)];
    const std::uint32_t id = targetId(planned.slot);
    const rhi::Rect& r = planned.rect;
    const bool measure = !scene.color.empty();
    std::vector<std::uint8_t> shows_target, scene_colors;
    if (measure) {
        shows_target.assign(std::size_t(r.area()), 0);
        scene_colors.reserve(std::size_t(r.area()) * 4);
        for (int y = r.y; y < r.y + r.height; ++y)
            for (int x = r.x; x < r.x + r.width; ++x) scene_colors.insert(scene_colors.end(), scene.colorAt(x, y), scene.colorAt(x, y) + 4);
    }
    ClassCounts counts;
    if (classes) classes->assign(std::size_t(r.area()), PixelClass{});
    for (int y = r.y; y < r.y + r.height; ++y) {
        for (int x = r.x; x < r.x + r.width; ++x) {
            PixelInputs in;
            in.target_only_id = atlas.idAt(x, y);
            if (in.target_only_id != id) continue;  // not covered: nothing to count
            const std::uint8_t* scene_rgba = scene.colorAt(x, y);
            const std::uint8_t* target_rgba = atlas.colorAt(x, y);
            in.scene_rgba = scene_rgba ? scene_rgba : kNone;
            in.target_rgba = target_rgba ? target_rgba : kNone;
            in.scene_id = scene.idAt(x, y);
            in.scene_depth = scene.depthAt(x, y);
            in.target_depth = atlas.depthAt(x, y);
            const PixelClass c = classifyPixel(o.plan.compare_as, id, in);
            if (classes) (*classes)[std::size_t(y - r.y) * std::size_t(r.width) + std::size_t(x - r.x)] = c;
            counts.covered += c.covered;
            counts.visible += c.visible;
            counts.hazy += c.hazy;
            counts.difference_sum += std::uint64_t(c.color_difference);
            if (measure && (c.visible || c.hazy))
                shows_target[std::size_t(y - r.y) * std::size_t(r.width) + std::size_t(x - r.x)] = 1;
        }
    }
    if (measure)
        contrast = measureApparentContrast(r.width, r.height, shows_target, scene_colors, ring_px);
    else  // hazy compared as false-colour keeps its shaded scene for this (planContrastColour)
        contrast.absent_reason = "false-color draws no shaded scene to measure contrast in";
    return counts;
}

// Each observer's pass pictures from its pages, as one query at a time hands them out: the whole
// scene (colour, IDs, depth), each target alone in its rectangle, its visible surface, and every
// target's. Read apart from the counts' read-backs, so that counting reads only what it compares.
Status deliverPictures(rhi::Device& device, const FrameLayout& layout, const std::vector<rhi::RenderTargetId>& scene_rts,
                       const std::vector<rhi::RenderTargetDesc>& scene_made,
                       const std::vector<rhi::RenderTargetId>& atlas_rts,
                       const std::vector<rhi::RenderTargetDesc>& atlas_made, const std::vector<ClassImage>& classes,
                       const Scene& scene, Algorithm algorithm, const QueryOptions& options) {
    for (std::size_t k = 0; k < layout.observers.size(); ++k) {
        const ObserverSlot& o = layout.observers[k];
        if (o.page < 0) continue;
        const int w = o.observer.width, h = o.observer.height;
        const rhi::Rect view{0, 0, w, h};
        const AlgorithmNeeds needs = needsOf(o.plan.compare_as);
        PassImages images(options, o.observer.name, algorithmName(algorithm));
        PagePixels page;
        SYNVIS_TRY(readPage(device, scene_rts[std::size_t(o.page)], scene_made[std::size_t(o.page)], view,
                            needs.scene_color, needs.scene_id, true, page));
        if (needs.scene_color) SYNVIS_TRY(images.writePixels(page.color, w, h, "scene", PassImages::Kind::Color));
        if (needs.scene_id) SYNVIS_TRY(images.writePixels(page.id, w, h, "false-color", PassImages::Kind::Ids));
        SYNVIS_TRY(images.writeDepthPixels(page.depth, w, h, page.depth_format, o.plan.depth));
        for (std::size_t p = 0; p < layout.pairs.size(); ++p) {
            const PairSlot& pair = layout.pairs[p];
            if (pair.observer != int(k)) continue;
            const PlannedTarget& planned = o.plan.targets[std::size_t(pair.target)];
            const std::string& name = scene.objects[std::size_t(planned.object)].name;
            PagePixels alone;
            SYNVIS_TRY(readPage(device, atlas_rts[std::size_t(pair.page)], atlas_made[std::size_t(pair.page)], view,
                                needs.target_only_color, !needs.target_only_color, false, alone));
            SYNVIS_TRY(images.writePixels(needs.target_only_color ? alone.color : alone.id, w, h, name + "-target-only",
                                          needs.target_only_color ? PassImages::Kind::Color : PassImages::Kind::Ids,
                                          planned.rect));
            SYNVIS_TRY(images.writeVisibleSurface(w, h, planned.rect, classes[p], name + "-visible"));
        }
        SYNVIS_TRY(images.writeAllVisible(w, h));
    }
    return {};
}

}  // namespace

Result<FrameLayout> batchedFrameLayout(const rhi::Device& device, const Scene& scene,
                                       const std::vector<Observer>& observers, Algorithm algorithm,
                                       const FrameOptions& options) {
    for (const Observer& observer : observers) SYNVIS_TRY(checkObserverSize(observer, device.declaration()));
    FrameLayout layout = layoutFrame(scene, observers, algorithm, planOptions(device, options));
    for (const ObserverSlot& o : layout.observers) SYNVIS_TRY(checkDepthRange(o.observer, o.plan));
    return layout;
}

Result<FrameResult> runBatchedFrame(rhi::Device& device, FrameResources& resources, const Scene& scene,
                                    const std::vector<Observer>& observers, Algorithm algorithm,
                                    const FrameOptions& options) {
    const auto t_start = Clock::now();
    auto laid_out = batchedFrameLayout(device, scene, observers, algorithm, options);
    if (!laid_out) return laid_out.error();
    const FrameLayout& layout = *laid_out;
    FrameResult frame;
    frame.batched = true;
    frame.scene_pages = int(layout.scene_pages.size());
    frame.atlas_pages = int(layout.atlas_pages.size());
    frame.pairs_drawn = int(layout.pairs.size());
    std::vector<std::vector<std::string>> warnings(layout.observers.size());

    GpuTimerScope gpu_timer(device);
    const auto t_render = Clock::now();
    const rhi::DeviceDeclaration& declared = device.declaration();
    std::vector<rhi::RenderTargetDesc> scene_made, atlas_made;
    auto scene_rts = pagesFor(resources, layout.scene_desc, layout.scene_pages.size(), layout, declared, scene_made);
    if (!scene_rts) return scene_rts.error();
    auto atlas_rts = pagesFor(resources, layout.atlas_desc, layout.atlas_pages.size(), layout, declared, atlas_made);
    if (!atlas_rts) return atlas_rts.error();

    // Page by page, so that the device switches render targets once per page, not once per pass
    // (a switch is where a tiling rasteriser such as llvmpipe flushes what it has binned). The
    // scene pages first, each observer's shadow map (slot 0) right before its pass; then the atlas
    // pages, each target's own map (slot 1) right before its pass. All at the view's own pixels;
    // nothing waits in between.
    const glm::vec4 background(scene.background, 1.0f);
    std::vector<ShadowProjection> shadows(layout.observers.size());
    std::vector<std::vector<ObjectMatrices>> matrices(layout.observers.size());
    std::vector<std::vector<std::size_t>> on_scene_page(layout.scene_pages.size()), on_atlas_page(layout.atlas_pages.size());
    for (std::size_t k = 0; k < layout.observers.size(); ++k) {
        const ObserverSlot& o = layout.observers[k];
        if (o.page < 0) continue;
        shadows[k] = shadowProjectionFor(o.plan, scene, o.observer, device, warnings[k]);
        matrices[k] = objectMatrices(scene, o.observer, o.plan);
        on_scene_page[std::size_t(o.page)].push_back(k);
    }
    for (std::size_t p = 0; p < layout.pairs.size(); ++p) on_atlas_page[std::size_t(layout.pairs[p].page)].push_back(p);
    for (std::size_t page = 0; page < on_scene_page.size(); ++page) {
        for (std::size_t k : on_scene_page[page]) {
            const ObserverSlot& o = layout.observers[k];
            auto whole = wholeScenePass(device, scene, o.plan, shadows[k], matrices[k]);
            if (!whole) return whole.error();
            whole->label = "whole scene: " + o.observer.name;
            whole->viewport = rhi::Rect{0, 0, o.observer.width, o.observer.height};
            whole->scissor = o.region;
            SYNVIS_TRY(device.drawScene((*scene_rts)[page], *whole));
        }
    }
    for (std::size_t page = 0; page < on_atlas_page.size(); ++page) {
        // The page's targets that need no shadow map of their own are one pass, cleared once over
        // what the page uses, each drawn in its rectangle with its observer's viewport and eye-relative model. Then
        // the others, a pass each right after its own map (slot 1); rectangles never overlap.
        rhi::ScenePassDesc together;
        together.label = "targets alone: atlas page " + std::to_string(page);
        together.scissor = layout.atlas_pages[page];
        together.clear_color = background;
        together.fog = false;
        std::vector<std::size_t> apart;
        for (std::size_t p : on_atlas_page[page]) {
            const PairSlot& pair = layout.pairs[p];
            const std::size_t k = std::size_t(pair.observer);
            const ObserverSlot& o = layout.observers[k];
            const PlannedTarget& planned = o.plan.targets[std::size_t(pair.target)];
            if (targetAloneHasShadowMap(scene, o.plan, shadows[k], planned)) {
                apart.push_back(p);
                continue;
            }
            rhi::ObjectDraw draw = objectDraw(planned.object, targetId(planned.slot),
                                              matrices[k][std::size_t(planned.object)]);
            draw.level = levelOf(o.plan, planned.object);
            draw.scissor = planned.rect;
            draw.viewport = rhi::Rect{0, 0, o.observer.width, o.observer.height};
            together.draws.push_back(draw);
        }
        if (!together.draws.empty()) SYNVIS_TRY(device.drawScene((*atlas_rts)[page], together));
        for (std::size_t p : apart) {
            const PairSlot& pair = layout.pairs[p];
            const std::size_t k = std::size_t(pair.observer);
            const ObserverSlot& o = layout.observers[k];
            const PlannedTarget& planned = o.plan.targets[std::size_t(pair.target)];
            auto alone = targetAlonePass(device, scene, o.plan, shadows[k], planned,
                                         matrices[k][std::size_t(planned.object)], background);
            if (!alone) return alone.error();
            alone->viewport = rhi::Rect{0, 0, o.observer.width, o.observer.height};
            SYNVIS_TRY(device.drawScene((*atlas_rts)[page], *alone));
        }
    }
    device.finish();
    frame.timing_ms.render = msSince(t_render);

    // One read-back per page and attachment, of what the page used.
    const auto t_read = Clock::now();
    const AlgorithmNeeds needs = frameNeeds(layout);
    std::vector<PagePixels> scene_pixels(layout.scene_pages.size()), atlas_pixels(layout.atlas_pages.size());
    for (std::size_t p = 0; p < scene_pixels.size(); ++p)
        SYNVIS_TRY(readPage(device, (*scene_rts)[p], scene_made[p], layout.scene_pages[p], needs.scene_color,
                            needs.scene_id, needs.depth_textures, scene_pixels[p]));
    for (std::size_t p = 0; p < atlas_pixels.size(); ++p)
        SYNVIS_TRY(readPage(device, (*atlas_rts)[p], atlas_made[p], layout.atlas_pages[p], needs.target_only_color,
                            true, needs.depth_textures, atlas_pixels[p]));
    frame.timing_ms.reduce = msSince(t_read);

    const auto t_compare = Clock::now();
    // Supersampled (FrameOptions::samples; the observers come here drawn at their samples), the pages
    // hold samples: the contrast ring is ring_px of the observer's pixels, as many samples across as
    // a pixel is wide (the wider side of a 2x1 or 4x2 grid).
    const auto grid = sampleGridFor(options.samples);
    const int ring_samples = scene.detection.ring_px * (grid ? std::max(grid->columns, grid->rows) : 1);
    std::vector<ClassCounts> counts(layout.pairs.size());
    std::vector<ContrastMeasure> contrasts(layout.pairs.size());
    const bool pictures = !layout.observers.empty() && layout.observers.front().plan.pictures;
    std::vector<ClassImage> classes(pictures ? layout.pairs.size() : 0);
    for (std::size_t p = 0; p < layout.pairs.size(); ++p) {
        const PairSlot& pair = layout.pairs[p];
        const ObserverSlot& o = layout.observers[std::size_t(pair.observer)];
        counts[p] = countPair(o, pair, scene_pixels[std::size_t(o.page)], atlas_pixels[std::size_t(pair.page)],
                              ring_samples, contrasts[p], pictures ? &classes[p] : nullptr);
    }
    frame.timing_ms.compare = msSince(t_compare);
    if (pictures)
        SYNVIS_TRY(deliverPictures(device, layout, *scene_rts, scene_made, *atlas_rts, atlas_made, classes, scene,
                                   algorithm, options));

    std::size_t next_pair = 0;
    for (std::size_t k = 0; k < layout.observers.size(); ++k) {
        const ObserverSlot& o = layout.observers[k];
        QueryResult& result = frame.observers.emplace_back();
        result.observer = o.observer.name;
        result.algorithm = algorithmName(algorithm);
        result.backend = device.name();
        result.reduction = "frame-readback";
        result.count_encoding = "cpu";
        result.width = o.observer.width;
        result.height = o.observer.height;
        result.warnings = warnings[k];
        for (std::size_t t = 0; t < o.plan.targets.size(); ++t) {
            const PlannedTarget& planned = o.plan.targets[t];
            const std::string& name = scene.objects[std::size_t(planned.object)].name;
            const bool drawn = next_pair < layout.pairs.size() && layout.pairs[next_pair].observer == int(k) &&
                               layout.pairs[next_pair].target == int(t);
            if (!drawn) {
                result.targets.push_back(skippedTarget(name, planned.skip));
                continue;
            }
            TargetResult& target = result.targets.emplace_back(plannedTarget(name, planned));
            target.contrast = contrasts[next_pair].contrast;
            target.contrast_absent_reason = contrasts[next_pair].absent_reason;
            applyCounts(target, counts[next_pair++]);
        }
        assessDetections(result, o.observer, scene.detection);
    }
    frame.timing_ms.gpu = gpu_timer.stop();
    frame.timing_ms.total = msSince(t_start);
    if (frame.timing_ms.gpu > frame.timing_ms.total + 1.0) frame.timing_ms.gpu = -1.0;
    // Each observer's share of the frame: what it costs in a batch.
    const double n = double(std::max<std::size_t>(1, frame.observers.size()));
    for (QueryResult& result : frame.observers)
        result.timing_ms = {frame.timing_ms.render / n, frame.timing_ms.compare / n, frame.timing_ms.reduce / n,
                            frame.timing_ms.total / n, -1.0};
    return frame;
}

}  // namespace synvis
