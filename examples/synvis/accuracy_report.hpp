// What `synvis bench accuracy` writes: one row per configuration and target (CSV), one summary row per
// configuration (table on stdout, CSV), and the Pareto plot of error against time (gnuplot).
#pragma once
#include <iosfwd>
#include <string>
#include <vector>

#include <synvis/status.hpp>

namespace synvis::cli {

// One configuration measured on one target.
struct AccuracyRow {
    std::string scene, target;
    std::string method;     // "synthetic-vision", "line-of-sight", "pixel-rays"
    std::string variant;    // the algorithm, the line-of-sight test, "1 ray/pixel"
    std::string backend;    // a back end, or "embree"
    std::string reduction;  // a reduction, or "-"
    int size = 0;           // the resolution asked for (image width); 0 for line of sight
    int width = 0, height = 0;
    long long samples = 0;  // pixels (or rays) the method spent on this target
    double measured = 0.0;  // visible fraction the method reports
    double truth = 0.0;     // the truth it is compared with (see the command's help)
    double time_ms = 0.0;   // median time of the whole query on this scene (every target together)
    double lod_error_px = 0.0;  // the level-of-detail bound drawn with (0: full detail)
    int samples_per_pixel = 1;  // synthetic vision's samples per pixel (--samples); 1 for the peers
    // With a bound: what the same configuration measured at full detail; -1 otherwise.
    double full_detail = -1.0;

    double errorPoints() const;  // |measured - truth| in percentage points
    double fullDetailErrorPoints() const;  // |measured - full_detail| in percentage points; -1 without one
};

struct AccuracySummary {
    std::string method, variant, backend, reduction;
    int size = 0;
    int samples_per_pixel = 1;
    int targets = 0;
    double mean_error = 0.0, worst_error = 0.0;  // percentage points, over every target of the suite
    // With a level-of-detail bound: the error against full detail's own measurement; -1 without one.
    double mean_vs_full = -1.0, worst_vs_full = -1.0;
    double time_ms = 0.0;                         // mean over the scenes of each scene's median
    bool pareto = false;                          // no other row is both faster and more accurate
};

std::vector<AccuracySummary> summarise(const std::vector<AccuracyRow>& rows);

void printSummaryTable(std::ostream& out, const std::vector<AccuracySummary>& summaries);
Status writeRowsCsv(const std::string& path, const std::vector<AccuracyRow>& rows);
Status writeSummaryCsv(const std::string& path, const std::vector<AccuracySummary>& summaries);

// Writes the plot's data and script beside `png_path` and runs gnuplot. Returns what happened, for the
// user: where the plot is, or that gnuplot is missing and how to get it.
std::string writeParetoPlot(const std::string& png_path, const std::vector<AccuracySummary>& summaries);

}  // namespace synvis::cli
