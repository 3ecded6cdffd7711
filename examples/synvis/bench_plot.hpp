// Line plots as PNGs through gnuplot (Debian: gnuplot-nox). Each plot is a self-contained gnuplot
// script beside its PNG (data inline), so it can be re-run or restyled by hand.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace synvis::cli {

struct PlotSeries {
    std::string title;
    std::vector<std::pair<double, double>> points;  // (x, y), x rising
};

struct PlotPanel {
    std::string title;
    std::vector<PlotSeries> series;
};

struct PlotSpec {
    std::string png_path;  // the script goes to the same path with .gp
    std::string title, x_label, y_label;
    bool log_x = true, log_y = true;
    std::vector<PlotPanel> panels;  // side by side
};

bool gnuplotAvailable();

// Empty on success, else why there is no PNG (the script is written either way).
std::string writePlot(const PlotSpec& spec);

}  // namespace synvis::cli
