#include "examples/synvis/bench_timing.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>

namespace synvis::cli {

double medianOf(std::vector<double> values) {
    if (values.empty()) return 0;
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

Spread spreadOf(std::vector<double> values) {
    if (values.empty()) return {};
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    return {medianOf(values), *lo, *hi};
}

double medianGpuMs(const std::vector<QueryResult>& runs) {
    std::vector<double> gpu;
    for (const QueryResult& r : runs)
        if (r.timing_ms.gpu >= 0) gpu.push_back(r.timing_ms.gpu);
    return gpu.empty() ? -1.0 : medianOf(gpu);
}

std::string countsChecksum(const QueryResult& result) {
    std::uint64_t hash = 1469598103934665603ull;
    const auto fold = [&](const std::string& bytes) {
        for (unsigned char c : bytes) hash = (hash ^ c) * 1099511628211ull;
    };
    for (const TargetResult& t : result.targets)
        fold(t.name + ":" + std::to_string(t.total) + "," + std::to_string(t.visible) + "," + std::to_string(t.hazy) + ";");
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
    return text;
}

bool sameCounts(const QueryResult& a, const QueryResult& b) {
    if (a.targets.size() != b.targets.size()) return false;
    for (std::size_t i = 0; i < a.targets.size(); ++i)
        if (a.targets[i].name != b.targets[i].name || a.targets[i].total != b.targets[i].total ||
            a.targets[i].visible != b.targets[i].visible || a.targets[i].hazy != b.targets[i].hazy)
            return false;
    return true;
}

CsvWriter::CsvWriter(const std::string& path, std::vector<std::string> columns)
    : out_(path, std::ios::binary | std::ios::trunc), width_(columns.size()) {
    row(columns);
}

void CsvWriter::row(const std::vector<std::string>& fields) {
    for (std::size_t i = 0; i < width_; ++i) {
        const std::string field = i < fields.size() ? fields[i] : std::string();
        if (i) out_ << ',';
        if (field.find_first_of(",\"\n") == std::string::npos) {
            out_ << field;
            continue;
        }
        out_ << '"';
        for (char c : field) out_ << (c == '"' ? "\"\"" : std::string(1, c));
        out_ << '"';
    }
    out_ << '\n';
    out_.flush();  // a long sweep that is stopped keeps the rows so far
}

std::string fixed(double value, int decimals) {
    if (value == -1.0) return "-1";
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
}

}  // namespace synvis::cli
