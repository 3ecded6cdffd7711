// The arithmetic and bookkeeping every benchmark shares: medians of timed runs, a fingerprint of a
// result's counts, and a CSV file written row by row.
#pragma once
#include <fstream>
#include <string>
#include <vector>

#include <synvis/results.hpp>

namespace synvis::cli {

struct Spread {
    double median = 0, min = 0, max = 0;
};

// Of an empty list: all zero.
Spread spreadOf(std::vector<double> values);
double medianOf(std::vector<double> values);

// Median of the runs' GPU timer, over the runs that had one; -1 where none did.
double medianGpuMs(const std::vector<QueryResult>& runs);

// Every target's name, total, visible and hazy, folded into 16 hex digits (FNV-1a): equal counts,
// equal checksums, whatever the strategy.
std::string countsChecksum(const QueryResult& result);
bool sameCounts(const QueryResult& a, const QueryResult& b);

// One header, then rows of the same width; fields with a comma or quote are quoted.
class CsvWriter {
public:
    CsvWriter(const std::string& path, std::vector<std::string> columns);
    bool ok() const { return bool(out_); }
    void row(const std::vector<std::string>& fields);

private:
    std::ofstream out_;
    std::size_t width_;
};

std::string fixed(double value, int decimals = 4);  // "1.2345"; "-1" stays "-1"

}  // namespace synvis::cli
