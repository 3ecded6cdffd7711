#include "core/results.hpp"

#include <algorithm>
#include <cassert>
#include <cstdio>
#include <ostream>

#include <nlohmann/json.hpp>

namespace synvis {

void finaliseCounts(TargetResult& target) {
    const std::uint64_t classified = target.visible + target.hazy;
    assert(classified <= target.total && "visible + hazy exceed the target's total");
    // Clamped so that a counting bug shows as a wrong count, not as 2^64 hidden pixels.
    target.hidden = classified <= target.total ? target.total - classified : 0;
    if (target.total == 0) {
        target.visible_fraction = 0.0;
        target.hazy_fraction = 0.0;
        target.status = "not_in_view";
        return;
    }
    target.visible_fraction = double(target.visible) / double(target.total);
    target.hazy_fraction = double(target.hazy) / double(target.total);
    target.status = "ok";
}

namespace {

// ordered_json keeps DESIGN.md's key order, so the output reads like the documented schema.
nlohmann::ordered_json targetObject(const TargetResult& target) {
    nlohmann::ordered_json j;
    j["name"] = target.name;
    j["total"] = target.total;
    j["visible"] = target.visible;
    j["hazy"] = target.hazy;
    j["hidden"] = target.hidden;
    j["visible_fraction"] = target.visible_fraction;
    j["hazy_fraction"] = target.hazy_fraction;
    j["mean_color_difference"] = target.mean_color_difference;
    j["status"] = target.status;
    return j;
}

nlohmann::ordered_json resultObject(const QueryResult& result) {
    nlohmann::ordered_json j;
    j["observer"] = result.observer;
    j["algorithm"] = result.algorithm;
    j["backend"] = result.backend;
    j["context"] = result.context;
    j["reduction"] = result.reduction;
    j["backend_reason"] = result.backend_reason;
    j["count_encoding"] = result.count_encoding;
    j["width"] = result.width;
    j["height"] = result.height;
    j["targets"] = nlohmann::ordered_json::array();
    for (const TargetResult& target : result.targets) j["targets"].push_back(targetObject(target));
    j["timing_ms"] = {{"render", result.timing_ms.render},
                      {"compare", result.timing_ms.compare},
                      {"reduce", result.timing_ms.reduce},
                      {"total", result.timing_ms.total}};
    return j;
}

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

std::string toJson(const QueryResult& result) { return resultObject(result).dump(2); }

std::string toJsonArray(const std::vector<QueryResult>& results) {
    nlohmann::ordered_json array = nlohmann::ordered_json::array();
    for (const QueryResult& result : results) array.push_back(resultObject(result));
    return array.dump(2);
}

void printTable(std::ostream& out, const QueryResult& result) {
    out << "observer " << result.observer << " \u2014 " << result.algorithm << " on " << result.backend << "/"
        << result.context << ", " << result.width << "x" << result.height << ", reduction "
        << result.reduction << "\n";

    const std::vector<std::string> headers = {
        "target", "total", "visible", "hazy", "hidden", "visible %", "status"};
    std::vector<std::vector<std::string>> rows;
    for (const TargetResult& target : result.targets) {
        const bool in_view = target.status != "not_in_view";
        rows.push_back({target.name, std::to_string(target.total), std::to_string(target.visible),
                        std::to_string(target.hazy), std::to_string(target.hidden),
                        in_view ? formatFixed(100.0 * target.visible_fraction, 2) : "-",
                        target.not_in_view_reason.empty() || in_view
                            ? target.status
                            : target.status + " (" + target.not_in_view_reason + ")"});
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
    out << "  timing: render " << formatFixed(t.render, 3) << " ms, compare " << formatFixed(t.compare, 3)
        << " ms, reduce " << formatFixed(t.reduce, 3) << " ms, total " << formatFixed(t.total, 3) << " ms";
    if (t.gpu >= 0.0) out << " (GPU timer: " << formatFixed(t.gpu, 3) << " ms)";
    out << "\n";
}

}  // namespace synvis
