#include "examples/synvis/accuracy_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <ostream>
#include <set>
#include <sstream>
#include <tuple>

namespace synvis::cli {

double AccuracyRow::errorPoints() const { return 100.0 * std::fabs(measured - truth); }
double AccuracyRow::fullDetailErrorPoints() const {
    return full_detail < 0.0 ? -1.0 : 100.0 * std::fabs(measured - full_detail);
}

namespace {

using Key = std::tuple<std::string, std::string, std::string, std::string, int, int>;

std::string csvField(const std::string& text) {
    if (text.find_first_of(",\"\n") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

std::string fixed(double value, int decimals) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(decimals) << value;
    return s.str();
}

std::string sizeLabel(const AccuracySummary& s) { return s.size > 0 ? std::to_string(s.size) : "-"; }

}  // namespace

std::vector<AccuracySummary> summarise(const std::vector<AccuracyRow>& rows) {
    std::map<Key, std::vector<const AccuracyRow*>> groups;
    std::vector<Key> order;
    for (const AccuracyRow& row : rows) {
        const Key key{row.method, row.variant, row.backend, row.reduction, row.size, row.samples_per_pixel};
        if (groups.find(key) == groups.end()) order.push_back(key);
        groups[key].push_back(&row);
    }
    std::vector<AccuracySummary> summaries;
    for (const Key& key : order) {
        const auto& members = groups[key];
        AccuracySummary s;
        std::tie(s.method, s.variant, s.backend, s.reduction, s.size, s.samples_per_pixel) = key;
        std::map<std::string, double> scene_time;
        double sum = 0.0, sum_vs_full = 0.0;
        int with_full = 0;
        for (const AccuracyRow* row : members) {
            const double e = row->errorPoints();
            sum += e;
            s.worst_error = std::max(s.worst_error, e);
            scene_time[row->scene] = row->time_ms;
            if (row->full_detail >= 0.0) {
                sum_vs_full += row->fullDetailErrorPoints();
                s.worst_vs_full = std::max(s.worst_vs_full, row->fullDetailErrorPoints());
                ++with_full;
            }
        }
        s.targets = int(members.size());
        s.mean_error = members.empty() ? 0.0 : sum / double(members.size());
        if (with_full > 0) s.mean_vs_full = sum_vs_full / double(with_full);
        for (const auto& entry : scene_time) s.time_ms += entry.second;
        s.time_ms /= double(std::max<std::size_t>(1, scene_time.size()));
        summaries.push_back(s);
    }
    for (AccuracySummary& s : summaries) {
        s.pareto = std::none_of(summaries.begin(), summaries.end(), [&](const AccuracySummary& o) {
            return o.time_ms <= s.time_ms && o.mean_error <= s.mean_error &&
                   (o.time_ms < s.time_ms || o.mean_error < s.mean_error);
        });
    }
    return summaries;
}

void printSummaryTable(std::ostream& out, const std::vector<AccuracySummary>& summaries) {
    const char* headers[] = {"method", "variant", "backend", "reduction", "size", "samples", "targets", "mean err pp", "worst err pp",
                             "vs full mean", "vs full worst", "ms", "pareto"};
    const auto orDash = [](double value) { return value < 0.0 ? std::string("-") : fixed(value, 2); };
    std::vector<std::vector<std::string>> cells;
    for (const AccuracySummary& s : summaries)
        cells.push_back({s.method, s.variant, s.backend, s.reduction, sizeLabel(s), std::to_string(s.samples_per_pixel),
                         std::to_string(s.targets),
                         fixed(s.mean_error, 2), fixed(s.worst_error, 2), orDash(s.mean_vs_full),
                         orDash(s.worst_vs_full), fixed(s.time_ms, 3), s.pareto ? "*" : ""});
    std::vector<std::size_t> widths;
    for (const char* h : headers) widths.push_back(std::string(h).size());
    for (const auto& row : cells)
        for (std::size_t i = 0; i < row.size(); ++i) widths[i] = std::max(widths[i], row[i].size());
    const auto line = [&](const std::vector<std::string>& row) {
        for (std::size_t i = 0; i < row.size(); ++i) {
            const bool numeric = i >= 4;
            out << (i ? "  " : "") << (numeric ? std::right : std::left) << std::setw(int(widths[i])) << row[i];
        }
        out << "\n";
    };
    line(std::vector<std::string>(std::begin(headers), std::end(headers)));
    for (const auto& row : cells) line(row);
}

Status writeRowsCsv(const std::string& path, const std::vector<AccuracyRow>& rows) {
    std::ofstream out(path);
    if (!out) return badInput(path + ": cannot write");
    out << "scene,target,method,variant,backend,reduction,size,width,height,samples,measured_fraction,truth_fraction,"
           "error_pp,time_ms,full_detail_fraction,vs_full_detail_pp,lod_error_px,samples_per_pixel\n";
    for (const AccuracyRow& r : rows)
        out << csvField(r.scene) << ',' << csvField(r.target) << ',' << r.method << ',' << csvField(r.variant) << ','
            << r.backend << ',' << r.reduction << ',' << r.size << ',' << r.width << ',' << r.height << ',' << r.samples
            << ',' << fixed(r.measured, 6) << ',' << fixed(r.truth, 6) << ',' << fixed(r.errorPoints(), 4) << ','
            << fixed(r.time_ms, 4) << ',' << (r.full_detail < 0.0 ? "" : fixed(r.full_detail, 6)) << ','
            << (r.full_detail < 0.0 ? "" : fixed(r.fullDetailErrorPoints(), 4)) << ',' << r.lod_error_px << ','
            << r.samples_per_pixel << '\n';
    return out ? Status{} : Status(badInput(path + ": write failed"));
}

Status writeSummaryCsv(const std::string& path, const std::vector<AccuracySummary>& summaries) {
    std::ofstream out(path);
    if (!out) return badInput(path + ": cannot write");
    out << "method,variant,backend,reduction,size,targets,mean_error_pp,worst_error_pp,time_ms,pareto,"
           "mean_vs_full_detail_pp,worst_vs_full_detail_pp,samples_per_pixel\n";
    const auto orEmpty = [](double value) { return value < 0.0 ? std::string() : fixed(value, 4); };
    for (const AccuracySummary& s : summaries)
        out << s.method << ',' << csvField(s.variant) << ',' << s.backend << ',' << s.reduction << ',' << s.size << ','
            << s.targets << ',' << fixed(s.mean_error, 4) << ',' << fixed(s.worst_error, 4) << ',' << fixed(s.time_ms, 4)
            << ',' << (s.pareto ? 1 : 0) << ',' << orEmpty(s.mean_vs_full) << ',' << orEmpty(s.worst_vs_full) << ','
            << s.samples_per_pixel << '\n';
    return out ? Status{} : Status(badInput(path + ": write failed"));
}

std::string writeParetoPlot(const std::string& png_path, const std::vector<AccuracySummary>& summaries) {
    namespace fs = std::filesystem;
    const fs::path png(png_path);
    const fs::path data = fs::path(png).replace_extension(".dat");
    const fs::path script = fs::path(png).replace_extension(".gp");

    // One data block per series (gnuplot's `index`): each algorithm on each back end (per size its
    // fastest reduction: they all count the same), line of sight, rays per pixel, and the Pareto
    // front. Zero error is drawn at the axis floor.
    std::vector<std::string> series;
    std::map<std::string, std::map<std::pair<int, std::string>, const AccuracySummary*>> by_series;
    for (const AccuracySummary& s : summaries) {
        const std::string name = s.method == "synthetic-vision" ? s.variant + " / " + s.backend : s.method;
        if (by_series.find(name) == by_series.end()) series.push_back(name);
        const AccuracySummary*& slot = by_series[name][{s.size, s.size > 0 ? std::string() : s.variant}];
        if (!slot || s.time_ms < slot->time_ms) slot = &s;
    }
    std::ofstream out(data);
    if (!out) return "cannot write " + data.string();
    const auto point = [&](const AccuracySummary& s) {
        out << fixed(std::max(s.time_ms, 1e-4), 5) << ' ' << fixed(std::max(s.mean_error, 0.01), 4) << " \""
            << (s.size > 0 ? std::to_string(s.size) : s.variant.substr(0, s.variant.find(' '))) << "\"\n";
    };
    for (const std::string& name : series) {
        out << "# " << name << "\n";
        std::vector<const AccuracySummary*> points;
        for (const auto& entry : by_series[name]) points.push_back(entry.second);
        std::sort(points.begin(), points.end(), [](auto* a, auto* b) {
            return a->size != b->size ? a->size < b->size : a->variant.size() < b->variant.size();
        });
        for (const AccuracySummary* s : points) point(*s);
        out << "\n\n";
    }
    std::vector<const AccuracySummary*> front;
    for (const AccuracySummary& s : summaries)
        if (s.pareto) front.push_back(&s);
    std::sort(front.begin(), front.end(), [](auto* a, auto* b) { return a->time_ms < b->time_ms; });
    out << "# pareto front\n";
    for (const AccuracySummary* s : front) point(*s);
    out.close();

    std::ofstream gp(script);
    if (!gp) return "cannot write " + script.string();
    gp << "set terminal pngcairo size 960,640 font 'sans,10'\n"
       << "set output '" << png.string() << "'\n"
       << "set title 'synvis bench accuracy: visible-fraction error against time (each resolution a point)'\n"
       << "set xlabel 'time per query, ms (median; log scale)'\nset ylabel 'mean error over targets, percentage points (log)'\n"
       << "set logscale xy\nset grid\nset key outside right top\n"
       << "plot ";
    // Colour says the algorithm (or the peer), point and dash say the back end. Sizes are written
    // beside the peer's points and beside false-colour on the first back end only.
    const auto style = [](const std::string& name) {
        const auto has = [&](const char* part) { return name.find(part) != std::string::npos; };
        const char* colour = has("line-of-sight") ? "#7b3294"
                             : has("pixel-rays")  ? "#000000"
                             : has("false-color") ? "#d7191c"
                             : has("hazy")        ? "#2c7bb6"
                                                  : "#fdae61";
        const int marker = has("rtt-copy") ? 7 : has("cpu-readback") ? 9 : has("fbo-mrt") ? 5 : has("pixel-rays") ? 6 : 12;
        const int dash = has("rtt-copy") ? 2 : has("cpu-readback") ? 3 : 1;
        std::ostringstream text;
        text << "lc rgb '" << colour << "' pt " << marker << " dt " << dash << " lw " << (has("pixel-rays") ? 2 : 1.2);
        return text.str();
    };
    bool labelled_synthetic = false;
    for (std::size_t i = 0; i < series.size(); ++i) {
        const bool peer = series[i] == "line-of-sight" || series[i] == "pixel-rays";
        const bool label = peer || (!labelled_synthetic && series[i].rfind("false-color", 0) == 0);
        labelled_synthetic = labelled_synthetic || (!peer && label);
        gp << "'" << data.string() << "' index " << i << " using 1:2 with linespoints " << style(series[i]) << " title '"
           << series[i] << "', ";
        if (label) gp << "'' index " << i << " using 1:2:3 with labels offset 0.9,0.6 font ',7' notitle, ";
    }
    gp << "'" << data.string() << "' index " << series.size()
       << " using 1:2 with steps lw 2 lc rgb '#888888' dt 2 title 'Pareto front'\n";
    gp.close();

    if (std::system("command -v gnuplot > /dev/null 2>&1") != 0)
        return "gnuplot not found: the data is in " + data.string() + " and the script in " + script.string() +
               "; install it (Debian: apt-get install gnuplot-nox) and run 'gnuplot " + script.string() + "'";
    const std::string command = "gnuplot '" + script.string() + "' 2>&1";
    if (std::system(command.c_str()) != 0) return "gnuplot failed on " + script.string();
    return "plot: " + png.string();
}

}  // namespace synvis::cli
