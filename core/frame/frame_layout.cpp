#include "core/frame/frame_layout.hpp"

#include <algorithm>
#include <sstream>

#include "core/frame/page_assignment.hpp"
#include "core/query/query_passes.hpp"

namespace synvis {
namespace {

// One description for every page of a kind: each attachment any observer's plan asks for. An
// attachment one observer does not read costs it nothing but memory; its counts do not change.
void addAttachments(rhi::RenderTargetDesc& into, const rhi::RenderTargetDesc& more) {
    into.depth = into.depth || more.depth;
    into.depth_texture = into.depth_texture || more.depth_texture;
    into.multisample = more.multisample;  // one grid for every observer of a frame
    for (const rhi::AttachmentDesc& a : more.colors) {
        const bool has = std::any_of(into.colors.begin(), into.colors.end(),
                                     [&](const rhi::AttachmentDesc& b) { return b.role == a.role; });
        if (!has) into.colors.push_back(a);
    }
    // Colour before ID, as the single-query targets have them.
    std::stable_sort(into.colors.begin(), into.colors.end(),
                     [](const rhi::AttachmentDesc& a, const rhi::AttachmentDesc& b) { return int(a.role) < int(b.role); });
}

rhi::Rect boundingBox(const rhi::Rect& a, const rhi::Rect& b) {
    if (a.empty()) return b;
    if (b.empty()) return a;
    const int x0 = std::min(a.x, b.x), y0 = std::min(a.y, b.y);
    const int x1 = std::max(a.x + a.width, b.x + b.width), y1 = std::max(a.y + a.height, b.y + b.height);
    return {x0, y0, x1 - x0, y1 - y0};
}

std::string sizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

std::string rectText(const rhi::Rect& r) {
    return sizeText(r.width, r.height) + " at (" + std::to_string(r.x) + "," + std::to_string(r.y) + ")";
}

std::string attachmentsText(const rhi::RenderTargetDesc& d) {
    std::string text;
    for (const rhi::AttachmentDesc& a : d.colors)
        text += std::string(text.empty() ? "" : " + ") + (a.role == rhi::AttachmentRole::ObjectId ? "id" : "colour");
    if (d.depth) text += std::string(text.empty() ? "" : " + ") + (d.depth_texture ? "depth texture" : "depth buffer");
    return text;
}

bool drawn(const PlannedTarget& t) { return t.skip == SkipReason::None && !t.rect.empty(); }

}  // namespace

FrameLayout layoutFrame(const Scene& scene, const std::vector<Observer>& observers, Algorithm algorithm,
                        const PlanOptions& plan) {
    FrameLayout layout;
    layout.scene_desc = {"scene page", 0, 0, {}, true, false, {}};
    layout.atlas_desc = {"atlas page", 0, 0, {}, false, false, {}};
    std::vector<rhi::Rect> regions, rects;
    for (const Observer& observer : observers) {
        ObserverSlot& o = layout.observers.emplace_back();
        o.observer = observer;
        o.plan = planPasses(scene, observer, algorithm, plan);
        layout.page_width = std::max(layout.page_width, observer.width);
        layout.page_height = std::max(layout.page_height, observer.height);
        if (o.plan.target_only_pass)
            for (std::size_t t = 0; t < o.plan.targets.size(); ++t) {
                if (!drawn(o.plan.targets[t])) continue;
                layout.pairs.push_back({int(layout.observers.size()) - 1, int(t), 0});
                rects.push_back(o.plan.targets[t].rect);
                o.region = boundingBox(o.region, o.plan.targets[t].rect);
            }
        // Pictures show each view whole, as one query at a time draws it: every view then has a page
        // of its own (whole views overlap), which changes what is drawn around targets, not counts.
        if (o.plan.pictures) o.region = rhi::Rect{0, 0, observer.width, observer.height};
        regions.push_back(o.region);
        if (o.region.empty()) continue;
        addAttachments(layout.scene_desc, sceneTargetDesc(o.plan, observer.width, observer.height));
        addAttachments(layout.atlas_desc, targetOnlyDesc(o.plan, observer.width, observer.height));
    }
    const PageAssignment scene_pages = assignPages(regions);
    for (std::size_t i = 0; i < layout.observers.size(); ++i) layout.observers[i].page = scene_pages.page_of[i];
    layout.scene_pages = scene_pages.page_extent;
    const PageAssignment atlas_pages = assignPages(rects);
    for (std::size_t p = 0; p < layout.pairs.size(); ++p) layout.pairs[p].page = atlas_pages.page_of[p];
    layout.atlas_pages = atlas_pages.page_extent;
    return layout;
}

std::string explainLayout(const FrameLayout& layout, const Scene& scene, Algorithm algorithm) {
    std::ostringstream out;
    const std::size_t n = layout.observers.size();
    out << "batched frame: " << n << (n == 1 ? " observer, " : " observers, ") << algorithmName(algorithm) << ", "
        << layout.pairs.size() << " (observer, target) pairs drawn, every pass at its own pixels\n";
    if (!layout.observers.empty())  // one device, one format for every observer
        out << "depth: " << depthFormatText(layout.observers.front().plan.depth.format) << "\n";
    int step = 0;
    for (std::size_t p = 0; p < layout.scene_pages.size(); ++p) {
        std::vector<const ObserverSlot*> on_page;
        for (const ObserverSlot& o : layout.observers)
            if (o.page == int(p)) on_page.push_back(&o);
        out << "  " << ++step << ". scene page " << p << " (" << sizeText(layout.page_width, layout.page_height)
            << ", " << rectText(layout.scene_pages[p]) << " used): " << on_page.size()
            << (on_page.size() == 1 ? " whole-scene pass" : " whole-scene passes")
            << ", each cleared and drawn in its targets' bounding box -> "
            << attachmentsText(layout.scene_desc) << "\n";
        for (const ObserverSlot* o : on_page) {
            int pairs = 0;
            for (const PairSlot& pair : layout.pairs) pairs += &layout.observers[std::size_t(pair.observer)] == o;
            out << "       " << o->observer.name << " (" << sizeText(o->observer.width, o->observer.height)
                << "): " << rectText(o->region) << ", " << o->plan.scene_draws.size() << " of "
                << scene.objects.size() << " objects" << (o->plan.shadows ? ", its shadow map first" : "") << ", "
                << pairs << " of " << o->plan.targets.size() << " targets drawn\n";
        }
    }
    for (std::size_t p = 0; p < layout.atlas_pages.size(); ++p) {
        int pairs = 0;
        long long area = 0;
        for (const PairSlot& pair : layout.pairs)
            if (pair.page == int(p)) {
                ++pairs;
                area += layout.observers[std::size_t(pair.observer)].plan.targets[std::size_t(pair.target)].rect.area();
            }
        out << "  " << ++step << ". atlas page " << p << " (" << rectText(layout.atlas_pages[p]) << " used): " << pairs
            << " targets alone, each in its own screen rectangle, " << area << " pixels -> "
            << attachmentsText(layout.atlas_desc) << "\n";
    }
    out << "  " << ++step << ". read back what each page used, once (" << layout.scene_pages.size() << " scene, "
        << layout.atlas_pages.size() << " atlas pages), then compare and count every pair on the CPU\n";
    for (const ObserverSlot& o : layout.observers) out << explainDepthTrust(o.plan, scene, o.observer.name);
    for (const ObserverSlot& o : layout.observers) {
        if (o.plan.lod_error_px <= 0.0 || o.page < 0) continue;
        out << "levels of detail for " << o.observer.name << " (error at most " << o.plan.lod_error_px << " px):\n";
        for (const std::string& line : o.plan.levels_chosen) out << "  " << line << "\n";
    }
    std::vector<std::string> left_out;
    for (const ObserverSlot& o : layout.observers) {
        if (o.page < 0) left_out.push_back(o.observer.name + ": no target drawn, so no pass at all");
        for (const PlannedTarget& t : o.plan.targets)
            if (t.skip != SkipReason::None)
                left_out.push_back(o.observer.name + " / " + scene.objects[std::size_t(t.object)].name + ": " +
                                   skipReasonText(t.skip));
    }
    if (!left_out.empty()) {
        out << "left out (no pass):\n";
        for (const std::string& line : left_out) out << "  " << line << "\n";
    }
    return out.str();
}

}  // namespace synvis
