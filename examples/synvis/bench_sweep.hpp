// Measuring reduction strategies on one configuration (session, scene, observer, algorithm): the
// strategies worth trying, warm-up, timed runs interleaved across strategies (so that llvmpipe's
// drift over minutes falls on all of them alike), medians, and the check that every strategy counts
// what the first one counts. Strategies a back end refuses (Unavailable) are skipped with a note,
// so new ones (compute, mipmap) are measured as soon as they exist.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include <synvis/reduction.hpp>
#include <synvis/results.hpp>
#include <synvis/session.hpp>

#include "core/query/pixel_compare.hpp"
#include "examples/synvis/bench_timing.hpp"

namespace synvis::cli {

struct StrategyResult {
    Reduction reduction;
    std::string name;               // as the result reports it
    std::vector<QueryResult> runs;  // the timed runs
    Spread total;
    double render = 0, compare = 0, reduce = 0, gpu = -1;  // medians (gpu: -1 where no timer)
    double count() const { return compare + reduce; }      // what the strategy changes
    std::string checksum;
    bool counts_match = true;  // every run counted what the first strategy counted
};

struct ConfigResult {
    std::vector<StrategyResult> strategies;  // in the order tried, refused ones left out
    std::vector<std::string> refused;        // "compute: reduction compute is not built yet"
    std::vector<std::string> mismatches;     // one line per strategy whose counts differ
};

struct MeasureOptions {
    int warmup = 1;  // untimed evaluations per strategy first (shader compiles, allocations)
    int runs = 10;   // timed evaluations per strategy
    std::function<void()> after_query;  // progress, called after every evaluation
};

// The largest side of any target's screen rectangle in this view (0 when none is in view): GPU
// steps stop at k x k, so a k at or above it does no step and is the `cpu` strategy again.
Result<int> largestTargetSide(Session& session, const Observer& observer, Algorithm algorithm);

// pingpong:k and copy-reduce:k for k = 1, 2, 4, ... below both view_side / 2 + 1 and rect_side
// (every other power of two where `sparse`), then cpu, occlusion, compute, mipmap.
std::vector<Reduction> strategiesToTry(int view_side, int rect_side, bool sparse);

Result<ConfigResult> measureStrategies(Session& session, const Observer& observer, Algorithm algorithm,
                                       const std::vector<Reduction>& strategies, const MeasureOptions& options);

// The strategy family: "pingpong", "copy-reduce", "cpu", ...
std::string familyOf(const Reduction& reduction);

}  // namespace synvis::cli
