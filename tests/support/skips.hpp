// Skips that are real. A test case that cannot run here (no GL context, no X display, a provider
// this build lacks) calls SYNVIS_SKIP(why): the reason is recorded against the running test case,
// said as a doctest MESSAGE ("skipped: why"), and the case returns. The runner (tests/test_main.cpp)
// follows every case it executes and, after the run:
//   - a failure anywhere: the run failed (exit 1), whatever was skipped;
//   - every case it ran skipped (and asserted nothing): the run is a skip, exit 77, each reason listed;
//   - some cases ran and some skipped: the run passed (exit 0), and the skipped ones are listed;
//   - no case matched the filters: a skip (exit 77), never a silent pass.
// A case that checked something and then skipped the rest (an error message checked, then the context
// it names is missing) counts as run: it asserted, and it is listed as partly skipped.
// Every ctest entry has SKIP_RETURN_CODE 77 (tests/CMakeLists.txt).
#pragma once
#include <doctest/doctest.h>

#include <string>
#include <vector>

namespace synvis::testing {

// One executed test case, as the runner's listener saw it.
struct TestCaseRecord {
    std::string name;                // "suite: case"
    std::vector<std::string> skips;  // why, each time the case skipped something
    int asserts = 0;                 // assertions it evaluated
    bool failed = false;
};

struct RunRecord {
    bool started = false;      // false for --help, --list-test-cases and the like
    bool in_test_case = false;
    std::vector<TestCaseRecord> cases;
};

inline RunRecord& runRecord() {
    static RunRecord record;
    return record;
}

// Records `why` against the running test case and says it; the caller then returns (SYNVIS_SKIP).
inline void recordSkip(const std::string& why) {
    RunRecord& run = runRecord();
    if (run.in_test_case && !run.cases.empty()) run.cases.back().skips.push_back(why);
    MESSAGE("skipped: ", why);
}

}  // namespace synvis::testing

// Ends the running test case (or the function called from it that returns void) as skipped.
#define SYNVIS_SKIP(why)                          \
    do {                                          \
        synvis::testing::recordSkip(why);         \
        return;                                   \
    } while (0)
