#include "examples/synvis/crossover_report.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <ostream>

#include "examples/synvis/bench_plot.hpp"

namespace synvis::cli {
namespace {

bool hasK(const Reduction& r) {
    return r.kind == Reduction::Kind::PingPong || r.kind == Reduction::Kind::CopyReduce;
}

// Rows of one configuration (scene, algorithm, back end, size), in the order measured.
struct Group {
    std::string scene, algorithm, backend;
    ViewSize size;
    std::vector<const CrossoverRow*> rows;

    const CrossoverRow* fastest() const {
        const CrossoverRow* best = nullptr;
        for (const CrossoverRow* r : rows)
            if (!best || r->strategy.count() < best->strategy.count()) best = r;
        return best;
    }
    const CrossoverRow* fastestOf(const std::string& family) const {
        const CrossoverRow* best = nullptr;
        for (const CrossoverRow* r : rows)
            if (familyOf(r->strategy.reduction) == family && (!best || r->strategy.count() < best->strategy.count()))
                best = r;
        return best;
    }
    const CrossoverRow* named(const std::string& name) const {
        for (const CrossoverRow* r : rows)
            if (r->strategy.name == name) return r;
        return nullptr;
    }
    // The fastest of another family than the fastest's.
    const CrossoverRow* runnerUp() const {
        const CrossoverRow* best = fastest();
        const CrossoverRow* second = nullptr;
        for (const CrossoverRow* r : rows)
            if (familyOf(r->strategy.reduction) != familyOf(best->strategy.reduction) &&
                (!second || r->strategy.count() < second->strategy.count()))
                second = r;
        return second;
    }
};

std::vector<Group> groupsOf(const std::vector<CrossoverRow>& rows) {
    std::vector<Group> groups;
    for (const CrossoverRow& row : rows) {
        auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& g) {
            return g.scene == row.scene && g.algorithm == row.algorithm && g.backend == row.backend &&
                   g.size.width == row.size.width && g.size.height == row.size.height;
        });
        if (it == groups.end()) {
            groups.push_back({row.scene, row.algorithm, row.backend, row.size, {}});
            it = groups.end() - 1;
        }
        it->rows.push_back(&row);
    }
    return groups;
}

std::string ms(double value) {
    char text[32];
    std::snprintf(text, sizeof text, value < 1 ? "%.3f" : value < 100 ? "%.2f" : "%.1f", value);
    return text;
}

std::string column(const std::string& text, std::size_t width) {
    return text.size() >= width ? text + " " : text + std::string(width - text.size(), ' ');
}

std::string msOf(const CrossoverRow* row) { return row ? ms(row->strategy.count()) : "-"; }

std::string kFamilyOf(const Group& g) {
    for (const CrossoverRow* r : g.rows)
        if (hasK(r->strategy.reduction)) return familyOf(r->strategy.reduction);
    return {};
}

}  // namespace

void printCrossoverTable(std::ostream& out, const std::vector<CrossoverRow>& rows) {
    const std::vector<Group> groups = groupsOf(rows);
    out << "crossover: count time = compare + reduce, median ms; margin = runner-up (another strategy family) / fastest\n";
    std::vector<std::string> blocks;  // (scene, algorithm, backend) in first-seen order
    for (const Group& g : groups) {
        const std::string block = g.scene + "|" + g.algorithm + "|" + g.backend;
        if (std::find(blocks.begin(), blocks.end(), block) == blocks.end()) blocks.push_back(block);
    }
    for (const std::string& block : blocks) {
        const Group* first = nullptr;
        for (const Group& g : groups)
            if (g.scene + "|" + g.algorithm + "|" + g.backend == block) {
                first = &g;
                break;
            }
        const std::string k_family = kFamilyOf(*first);
        out << "\nscene " << first->scene << ", " << first->algorithm << ", " << first->backend << "\n";
        out << "  " << column("size", 11) << column("fastest", 16) << column("ms", 9) << column("best k", 16)
            << column("ms", 9) << column("k=1 ms", 9) << column("cpu ms", 9) << column("runner-up", 16)
            << column("ms", 9) << "margin\n";
        for (const Group& g : groups) {
            if (g.scene + "|" + g.algorithm + "|" + g.backend != block) continue;
            const CrossoverRow* best = g.fastest();
            const CrossoverRow* best_k = k_family.empty() ? nullptr : g.fastestOf(k_family);
            const CrossoverRow* k1 = k_family.empty() ? nullptr : g.named(k_family + ":1");
            const CrossoverRow* cpu = g.fastestOf("cpu");
            const CrossoverRow* second = g.runnerUp();
            char margin[32] = "-";
            if (second && best->strategy.count() > 0)
                std::snprintf(margin, sizeof margin, "%.2fx", second->strategy.count() / best->strategy.count());
            out << "  " << column(g.size.text(), 11) << column(best->strategy.name, 16) << column(msOf(best), 9)
                << column(best_k ? best_k->strategy.name : "-", 16) << column(msOf(best_k), 9) << column(msOf(k1), 9)
                << column(msOf(cpu), 9) << column(second ? second->strategy.name : "-", 16) << column(msOf(second), 9)
                << margin << "\n";
        }
    }

    // Over every back end: which (back end, strategy) counts fastest at each size.
    std::vector<std::string> pairs;
    for (const Group& g : groups)
        if (std::find(pairs.begin(), pairs.end(), g.scene + "|" + g.algorithm) == pairs.end())
            pairs.push_back(g.scene + "|" + g.algorithm);
    for (const std::string& pair : pairs) {
        // Across back ends only the whole query compares fairly: cpu-readback reads pixels back in its render.
        out << "\nscene " << pair.substr(0, pair.find('|')) << ", " << pair.substr(pair.find('|') + 1)
            << ", every back end, by total query time (median ms)\n";
        out << "  " << column("size", 11) << column("fastest", 28) << column("ms", 9) << column("runner-up", 28)
            << column("ms", 9) << "margin\n";
        std::vector<ViewSize> sizes;
        for (const Group& g : groups)
            if (g.scene + "|" + g.algorithm == pair &&
                std::none_of(sizes.begin(), sizes.end(), [&](const ViewSize& s) { return s.text() == g.size.text(); }))
                sizes.push_back(g.size);
        for (const ViewSize& size : sizes) {
            // The best of each (back end, family), then the two fastest of those.
            std::vector<const CrossoverRow*> bests;
            for (const Group& g : groups) {
                if (g.scene + "|" + g.algorithm != pair || g.size.text() != size.text()) continue;
                std::vector<std::string> families;
                for (const CrossoverRow* r : g.rows)
                    if (std::find(families.begin(), families.end(), familyOf(r->strategy.reduction)) == families.end())
                        families.push_back(familyOf(r->strategy.reduction));
                for (const std::string& f : families) bests.push_back(g.fastestOf(f));
            }
            std::sort(bests.begin(), bests.end(), [](const CrossoverRow* a, const CrossoverRow* b) {
                return a->strategy.total.median < b->strategy.total.median;
            });
            if (bests.empty()) continue;
            const CrossoverRow* best = bests[0];
            const CrossoverRow* second = bests.size() > 1 ? bests[1] : nullptr;
            char margin[32] = "-";
            if (second && best->strategy.total.median > 0)
                std::snprintf(margin, sizeof margin, "%.2fx", second->strategy.total.median / best->strategy.total.median);
            out << "  " << column(size.text(), 11) << column(best->backend + " " + best->strategy.name, 28)
                << column(ms(best->strategy.total.median), 9)
                << column(second ? second->backend + " " + second->strategy.name : "-", 28)
                << column(second ? ms(second->strategy.total.median) : "-", 9) << margin << "\n";
        }
    }
}

std::vector<std::string> writeCrossoverPlots(const std::string& dir, const std::vector<CrossoverRow>& rows) {
    std::vector<std::string> problems;
    if (rows.empty()) return problems;
    const std::vector<Group> groups = groupsOf(rows);
    const std::string scene = rows.front().scene, algorithm = rows.front().algorithm;

    // Count time against resolution: one panel per back end, one line per strategy (the k family
    // at k = 1, at its best k, and at a fixed middle k; every other family as it is).
    PlotSpec time;
    time.png_path = dir + "/crossover_time.png";
    time.title = "count time (compare + reduce) against resolution: " + scene + " scene, " + algorithm;
    time.x_label = "view side (pixels)";
    time.y_label = "median count time (ms)";
    std::vector<std::string> backends;
    for (const Group& g : groups)
        if (std::find(backends.begin(), backends.end(), g.backend) == backends.end()) backends.push_back(g.backend);
    for (const std::string& backend : backends) {
        PlotPanel panel;
        panel.title = backend;
        std::map<std::string, PlotSeries> series;
        std::vector<std::string> order;
        const auto add = [&](const std::string& title, double x, double y) {
            if (!series.count(title)) order.push_back(title), series[title].title = title;
            series[title].points.push_back({x, y});
        };
        for (const Group& g : groups) {
            if (g.scene != scene || g.algorithm != algorithm || g.backend != backend) continue;
            const double x = g.size.side();
            const std::string k_family = kFamilyOf(g);
            for (const CrossoverRow* r : g.rows) {
                const std::string family = familyOf(r->strategy.reduction);
                if (family != k_family) add(family, x, std::max(r->strategy.count(), 1e-3));
                else if (r->strategy.reduction.stop_size == 1 || r->strategy.reduction.stop_size == 16)
                    add(r->strategy.name, x, std::max(r->strategy.count(), 1e-3));
            }
            if (!k_family.empty())
                if (const CrossoverRow* b = g.fastestOf(k_family))
                    add(k_family + ":best k", x, std::max(b->strategy.count(), 1e-3));
        }
        for (const std::string& title : order) panel.series.push_back(series[title]);
        time.panels.push_back(panel);
    }
    if (std::string p = writePlot(time); !p.empty()) problems.push_back("crossover_time.png: " + p);

    // The best k per resolution: one line per (back end, algorithm) on the first scene.
    PlotSpec best_k;
    best_k.png_path = dir + "/crossover_best_k.png";
    best_k.title = "best k (GPU steps down to k x k, CPU adds the rest) per resolution: " + scene + " scene";
    best_k.x_label = "view side (pixels)";
    best_k.y_label = "best k";
    PlotPanel panel;
    std::map<std::string, PlotSeries> series;
    std::vector<std::string> order;
    for (const Group& g : groups) {
        if (g.scene != scene) continue;
        const std::string k_family = kFamilyOf(g);
        const CrossoverRow* b = k_family.empty() ? nullptr : g.fastestOf(k_family);
        if (!b) continue;
        const std::string title = g.backend + " " + g.algorithm;
        if (!series.count(title)) order.push_back(title), series[title].title = title;
        series[title].points.push_back({double(g.size.side()), double(b->strategy.reduction.stop_size)});
    }
    for (const std::string& title : order) panel.series.push_back(series[title]);
    best_k.panels.push_back(panel);
    if (std::string p = writePlot(best_k); !p.empty()) problems.push_back("crossover_best_k.png: " + p);
    return problems;
}

}  // namespace synvis::cli
