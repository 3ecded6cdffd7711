#include "examples/synvis/bench_scale_report.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <utility>

#include "examples/synvis/bench_plot.hpp"
#include "examples/synvis/bench_timing.hpp"

namespace synvis::cli {
namespace {

double pairsPerSecond(long pairs, double ms) { return ms > 0 ? double(pairs) * 1000.0 / ms : -1; }

std::string number(double value, const char* format) {
    if (value < 0) return "-";
    char text[64];
    std::snprintf(text, sizeof text, format, value);
    return text;
}

std::string sizeText(int side) { return std::to_string(side) + "x" + std::to_string(side); }

bool oneByOneRan(const ScaleRow& r) { return r.one_by_one_frames > 0 && r.one_by_one_ms > 0; }

std::string countsText(const ScaleRow& r) {
    if (!r.counts_checked) return "unchecked";
    return r.counts_match ? "match" : "MISMATCH";
}

}  // namespace

const std::vector<std::string>& scaleCsvColumns() {
    static const std::vector<std::string> columns = {
        "observers", "targets", "width", "height", "pairs", "pairs_drawn", "scene_pages", "atlas_pages", "batched",
        "frames", "batched_ms", "batched_pairs_per_s", "one_by_one_ms", "one_by_one_pairs_per_s", "speedup",
        "counts_match", "embree_view_ms", "embree_view_pairs_per_s", "embree_rect_ms", "embree_rect_pairs_per_s",
        "embree_los12_ms", "embree_los12_pairs_per_s", "backend", "context", "algorithm", "targets_mesh", "note",
        "lod_error_px", "lod_batched_ms", "lod_batched_pairs_per_s", "lod_one_by_one_ms", "lod_speedup_vs_full_batched",
        "lod_batched_vs_embree_view", "lod_mean_error_pp", "lod_worst_error_pp", "lod_build_ms"};
    return columns;
}

std::vector<std::string> scaleCsvRow(const ScaleRow& r, const ScaleRunInfo& info) {
    const long pairs = r.config.pairs();
    const bool single = oneByOneRan(r);
    const bool embree = r.embree_view_ms >= 0;
    const auto ms = [](double v) { return fixed(v, 3); };
    const auto rate = [&](double v) { return fixed(pairsPerSecond(pairs, v), 1); };
    std::string note = r.one_by_one_note;
    if (!r.batched) note += std::string(note.empty() ? "" : "; ") + "not batched: " + r.not_batched_reason;
    if (!r.counts_match) note += std::string(note.empty() ? "" : "; ") + "counts differ: " + r.mismatch;
    std::replace(note.begin(), note.end(), ',', ';');  // plain CSV for plain readers
    return {std::to_string(r.config.observers),
            std::to_string(r.config.targets),
            std::to_string(r.config.side),
            std::to_string(r.config.side),
            std::to_string(pairs),
            std::to_string(r.pairs_drawn),
            std::to_string(r.scene_pages),
            std::to_string(r.atlas_pages),
            r.batched ? "1" : "0",
            std::to_string(info.frames),
            ms(r.batched_ms),
            rate(r.batched_ms),
            single ? ms(r.one_by_one_ms) : "skipped",
            single ? rate(r.one_by_one_ms) : "skipped",
            single ? fixed(r.one_by_one_ms / std::max(r.batched_ms, 1e-6), 3) : "skipped",
            !r.counts_checked ? "unchecked" : r.counts_match ? "1" : "0",
            embree ? ms(r.embree_view_ms) : "n/a",
            embree ? rate(r.embree_view_ms) : "n/a",
            embree ? ms(r.embree_rect_ms) : "n/a",
            embree ? rate(r.embree_rect_ms) : "n/a",
            embree ? ms(r.embree_los_ms) : "n/a",
            embree ? rate(r.embree_los_ms) : "n/a",
            r.backend,
            r.context,
            info.algorithm,
            info.targets_mesh,
            note,
            fixed(info.lod_error_px, 2),
            ms(r.lod_batched_ms),
            rate(r.lod_batched_ms),
            ms(r.lod_one_by_one_ms),
            r.lod_batched_ms > 0 ? fixed(r.batched_ms / r.lod_batched_ms, 3) : "-1",
            r.lod_batched_ms > 0 && embree ? fixed(r.lod_batched_ms / std::max(r.embree_view_ms, 1e-6), 3) : "-1",
            fixed(r.lod_mean_error_pp, 4),
            fixed(r.lod_worst_error_pp, 4),
            ms(r.lod_build_ms)};
}

std::string scaleSummaryLine(const ScaleRow& r) {
    const long pairs = r.config.pairs();
    std::string line = std::to_string(r.config.observers) + " obs x " + std::to_string(r.config.targets) +
                       " targets " + sizeText(r.config.side) + ": batched " + number(r.batched_ms, "%.1f") +
                       " ms (" + number(pairsPerSecond(pairs, r.batched_ms), "%.0f") + " pairs/s)";
    if (oneByOneRan(r))
        line += ", one-by-one " + number(r.one_by_one_ms, "%.1f") + " ms (" +
                number(r.one_by_one_ms / std::max(r.batched_ms, 1e-6), "%.2f") + "x)";
    else
        line += ", one-by-one skipped";
    if (r.embree_view_ms >= 0)
        line += ", embree view " + number(r.embree_view_ms, "%.1f") + " ms, rect " + number(r.embree_rect_ms, "%.1f") +
                " ms, los12 " + number(r.embree_los_ms, "%.2f") + " ms";
    if (r.lod_batched_ms > 0)
        line += "; with levels of detail: batched " + number(r.lod_batched_ms, "%.1f") + " ms (" +
                number(r.batched_ms / r.lod_batched_ms, "%.1f") + "x full detail), visible-fraction error mean " +
                number(r.lod_mean_error_pp, "%.2f") + " / worst " + number(r.lod_worst_error_pp, "%.2f") + " pp";
    return line + "; counts " + countsText(r);
}

void printScaleTable(std::ostream& out, const std::vector<ScaleRow>& rows, const ScaleRunInfo& info) {
    std::string backend = rows.empty() ? "" : rows.front().backend, context = rows.empty() ? "" : rows.front().context;
    out << "bench scale: " << info.algorithm << ", " << info.targets_mesh << " targets, " << backend << " on "
        << context << "; ms per frame (all observers), median of " << info.frames
        << (info.frames == 1 ? " frame" : " frames") << " after a warm-up; pairs = observers x targets\n\n";
    out << "| observers | targets | size | pairs | drawn | batched ms | batched pairs/s | 1-by-1 ms | 1-by-1 pairs/s "
           "| speed-up | Embree view ms | view pairs/s | Embree rect ms | rect pairs/s | 12-ray LOS pairs/s | counts |\n";
    out << "|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
    for (const ScaleRow& r : rows) {
        const long pairs = r.config.pairs();
        const bool single = oneByOneRan(r);
        out << "| " << r.config.observers << " | " << r.config.targets << " | " << sizeText(r.config.side) << " | "
            << pairs << " | " << r.pairs_drawn << " | " << number(r.batched_ms, "%.1f") << " | "
            << number(pairsPerSecond(pairs, r.batched_ms), "%.0f") << " | "
            << (single ? number(r.one_by_one_ms, "%.1f") : "skipped") << " | "
            << (single ? number(pairsPerSecond(pairs, r.one_by_one_ms), "%.0f") : "skipped") << " | "
            << (single ? number(r.one_by_one_ms / std::max(r.batched_ms, 1e-6), "%.2fx") : "-") << " | "
            << number(r.embree_view_ms, "%.1f") << " | " << number(pairsPerSecond(pairs, r.embree_view_ms), "%.0f")
            << " | " << number(r.embree_rect_ms, "%.1f") << " | "
            << number(pairsPerSecond(pairs, r.embree_rect_ms), "%.0f") << " | "
            << number(pairsPerSecond(pairs, r.embree_los_ms), "%.0f") << " | " << countsText(r) << " |\n";
    }
    if (info.lod_error_px > 0) {
        out << "\nWith levels of detail (--lod-error " << number(info.lod_error_px, "%g")
            << " px), the same frames; error = |visible fraction - full detail's| over every pair full detail sees:\n\n"
            << "| observers | targets | size | LOD batched ms | x full-detail batched | x Embree view | LOD 1-by-1 ms "
               "| mean err pp | worst err pp | levels built ms |\n"
            << "|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|\n";
        for (const ScaleRow& r : rows)
            out << "| " << r.config.observers << " | " << r.config.targets << " | " << sizeText(r.config.side) << " | "
                << number(r.lod_batched_ms, "%.1f") << " | "
                << (r.lod_batched_ms > 0 ? number(r.batched_ms / r.lod_batched_ms, "%.2fx") : "-") << " | "
                << (r.lod_batched_ms > 0 && r.embree_view_ms > 0
                        ? number(r.lod_batched_ms / r.embree_view_ms, "%.2fx")
                        : "-")
                << " | " << number(r.lod_one_by_one_ms, "%.1f") << " | " << number(r.lod_mean_error_pp, "%.2f")
                << " | " << number(r.lod_worst_error_pp, "%.2f") << " | " << number(r.lod_build_ms, "%.0f") << " |\n";
    }
    out << "\nEmbree: a ray per pixel over each whole view and over each target's rectangle on 2 threads (BVH built "
           "beforehand); 12-ray line of sight on 1 thread. \"-\": not measured (no Embree in this build).\n";
    out.flush();
}

std::string writeScalePlot(const std::string& png_path, const std::vector<ScaleRow>& rows, const ScaleRunInfo& info) {
    PlotSpec spec;
    spec.png_path = png_path;
    spec.title = "synvis bench scale: " + info.algorithm + ", " + info.targets_mesh + " targets";
    spec.x_label = "observers x targets";
    spec.y_label = "pairs per second";
    std::map<int, std::vector<const ScaleRow*>> by_side;
    for (const ScaleRow& r : rows) by_side[r.config.side].push_back(&r);
    const auto series = [](const std::string& title, std::vector<const ScaleRow*> list, auto ms_of) {
        std::stable_sort(list.begin(), list.end(),
                         [](const ScaleRow* a, const ScaleRow* b) { return a->config.pairs() < b->config.pairs(); });
        PlotSeries s{title, {}};
        for (const ScaleRow* r : list)
            if (const double ms = ms_of(*r); ms > 0)
                s.points.push_back({double(r->config.pairs()), pairsPerSecond(r->config.pairs(), ms)});
        return s;
    };
    for (const auto& [side, list] : by_side) {
        PlotPanel panel{sizeText(side), {}};
        panel.series.push_back(series("batched", list, [](const ScaleRow& r) { return r.batched_ms; }));
        panel.series.push_back(series("one by one", list, [](const ScaleRow& r) {
            return oneByOneRan(r) ? r.one_by_one_ms : -1.0;
        }));
        panel.series.push_back(series("Embree ray per pixel, whole view", list,
                                      [](const ScaleRow& r) { return r.embree_view_ms; }));
        panel.series.push_back(series("Embree ray per pixel, target rectangles", list,
                                      [](const ScaleRow& r) { return r.embree_rect_ms; }));
        panel.series.push_back(series("Embree 12-ray line of sight", list,
                                      [](const ScaleRow& r) { return r.embree_los_ms; }));
        if (info.lod_error_px > 0)
            panel.series.push_back(series("batched, levels of detail", list,
                                          [](const ScaleRow& r) { return r.lod_batched_ms; }));
        spec.panels.push_back(std::move(panel));
    }
    return writePlot(spec);
}

std::string f2Line(const std::vector<ScaleRow>& rows, const ScaleRunInfo& info) {
    const std::string head = "F2: 16 observers x 16 box targets at 256x256: ";
    if (info.targets_mesh != "box") return head + "not measured (this run's targets are models)";
    const auto found = std::find_if(rows.begin(), rows.end(), [](const ScaleRow& r) {
        return r.config.observers == 16 && r.config.targets == 16 && r.config.side == 256;
    });
    if (found == rows.end()) return head + "not measured (not in this run's grid)";
    const ScaleRow& r = *found;
    const std::string rate = number(pairsPerSecond(r.config.pairs(), r.batched_ms), "%.0f");
    if (!oneByOneRan(r)) return head + "batched " + rate + " pairs/s; one-by-one not measured: MISS";
    const double single = r.one_by_one_ms / std::max(r.batched_ms, 1e-6);
    std::string line = head + "batched " + rate + " pairs/s = " + number(single, "%.2f") + "x one-by-one, ";
    if (r.embree_view_ms < 0) return line + "Embree ray-per-pixel not measured (no Embree): MISS";
    const double rays = r.embree_view_ms / std::max(r.batched_ms, 1e-6);
    const bool pass = single >= 4.0 && rays > 1.0 && r.counts_match;
    return line + number(rays, "%.2f") + "x Embree ray-per-pixel " + (pass ? "PASS" : "MISS") +
           " (bar: at least 4x one-by-one and faster than Embree ray-per-pixel)";
}

}  // namespace synvis::cli
