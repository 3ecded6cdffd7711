// What `synvis bench scale` makes of its measurements: CSV rows, the table on stdout (Markdown, so it
// can go into a README as it is), the pairs-per-second plot and the F2 line.
#pragma once
#include <ostream>
#include <string>
#include <vector>

#include "examples/synvis/bench_scale_measure.hpp"

namespace synvis::cli {

struct ScaleRunInfo {
    std::string algorithm, targets_mesh;  // "false-color", "box" | "models"
    int frames = 3;
    double lod_error_px = 0.0;  // > 0: the level-of-detail columns were measured with this bound
};

const std::vector<std::string>& scaleCsvColumns();
std::vector<std::string> scaleCsvRow(const ScaleRow& row, const ScaleRunInfo& info);

// The one line per configuration that progress shows.
std::string scaleSummaryLine(const ScaleRow& row);

void printScaleTable(std::ostream& out, const std::vector<ScaleRow>& rows, const ScaleRunInfo& info);

// Empty on success, else why there is no PNG.
std::string writeScalePlot(const std::string& png_path, const std::vector<ScaleRow>& rows, const ScaleRunInfo& info);

// "F2: 16 observers x 16 box targets at 256x256: ... PASS|MISS", or why it was not measured.
std::string f2Line(const std::vector<ScaleRow>& rows, const ScaleRunInfo& info);

}  // namespace synvis::cli
