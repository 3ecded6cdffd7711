#include "examples/synvis/cli_table.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace synvis::cli {
namespace {

std::string formatFixed(double value, int decimals) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    return buffer;
}

std::string padLeft(const std::string& text, std::size_t width) {
    return text.size() >= width ? text : std::string(width - text.size(), ' ') + text;
}

std::string padRight(const std::string& text, std::size_t width) {
    return text.size() >= width ? text : text + std::string(width - text.size(), ' ');
}

}  // namespace

void printTable(std::ostream& out, const QueryResult& result, TimedFrame timed) {
    out << "observer " << result.observer << " \u2014 " << result.algorithm << " on " << result.backend << "/"
        << result.context << ", " << result.width << "x" << result.height << ", reduction "
        << result.reduction;
    if (result.samples_per_pixel > 1) out << ", counts in samples (" << result.samples_per_pixel << " per pixel)";
    out << "\n";

    const std::vector<std::string> headers = {
        "target", "total", "visible", "hazy", "hidden", "visible %", "status"};
    std::vector<std::vector<std::string>> rows;
    for (const TargetResult& target : result.targets) {
        const bool in_view = target.status != TargetStatus::NotInView && target.status != TargetStatus::OutOfRange;
        rows.push_back({target.name, std::to_string(target.total), std::to_string(target.visible),
                        std::to_string(target.hazy), std::to_string(target.hidden),
                        in_view ? formatFixed(100.0 * target.visible_fraction, 2) : "-",
                        target.not_in_view_reason.empty() || in_view
                            ? std::string(to_string(target.status))
                            : std::string(to_string(target.status)) + " (" + target.not_in_view_reason + ")"});
    }

    std::vector<std::size_t> widths(headers.size());
    for (std::size_t c = 0; c < headers.size(); ++c) {
        widths[c] = headers[c].size();
        for (const auto& row : rows) widths[c] = std::max(widths[c], row[c].size());
    }
    // Names and status read left to right; numbers line up on their last digit.
    auto printRow = [&](const std::vector<std::string>& cells) {
        std::string line = "  ";
        for (std::size_t c = 0; c < cells.size(); ++c) {
            const bool text_column = c == 0 || c + 1 == cells.size();
            if (c > 0) line += "  ";
            line += text_column ? padRight(cells[c], widths[c]) : padLeft(cells[c], widths[c]);
        }
        while (!line.empty() && line.back() == ' ') line.pop_back();
        out << line << "\n";
    };
    printRow(headers);
    if (rows.empty()) out << "  (no targets)\n";
    for (const auto& row : rows) printRow(row);

    const TimingMs& t = result.timing_ms;
    // A batched frame's times are the frame's, shared out equally among its observers.
    out << (result.reduction == "frame-readback" ? "  timing (its share of the batched frame): render "
                                                 : "  timing: render ") << formatFixed(t.render, 3) << " ms, compare " << formatFixed(t.compare, 3)
        << " ms, reduce " << formatFixed(t.reduce, 3) << " ms, total " << formatFixed(t.total, 3) << " ms";
    if (t.gpu >= 0.0) out << " (GPU timer: " << formatFixed(t.gpu, 3) << " ms)";
    out << "\n";
    if (timed == TimedFrame::first)
        out << "  (the first frame: its times include shader compiles and allocations; --frames 3 times warm frames)\n";
}

}  // namespace synvis::cli
