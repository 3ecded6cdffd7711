// The doctest runner: command-line filters such as --test-suite=truth work as doctest documents.
// A listener follows every test case the run executes, so that a run whose cases all skipped exits
// 77 (ctest's SKIP_RETURN_CODE) instead of passing; tests/support/skips.hpp says how a skip is made.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <iostream>
#include <string>

#include "tests/support/skips.hpp"

namespace {

using synvis::testing::RunRecord;
using synvis::testing::runRecord;
using synvis::testing::TestCaseRecord;

struct SkipListener : doctest::IReporter {
    explicit SkipListener(const doctest::ContextOptions&) {}

    void report_query(const doctest::QueryData&) override {}
    void test_run_start() override { runRecord().started = true; }
    void test_run_end(const doctest::TestRunStats&) override {}
    void test_case_start(const doctest::TestCaseData& test_case) override {
        RunRecord& run = runRecord();
        TestCaseRecord record;
        record.name = std::string(test_case.m_test_suite) + ": " + test_case.m_name;
        run.cases.push_back(std::move(record));
        run.in_test_case = true;
    }
    void test_case_reenter(const doctest::TestCaseData&) override {}
    void test_case_end(const doctest::CurrentTestCaseStats& stats) override {
        RunRecord& run = runRecord();
        run.cases.back().asserts = stats.numAssertsCurrentTest;
        run.cases.back().failed = !stats.testCaseSuccess;
        run.in_test_case = false;
    }
    void test_case_exception(const doctest::TestCaseException&) override {}
    void subcase_start(const doctest::SubcaseSignature&) override {}
    void subcase_end() override {}
    void log_assert(const doctest::AssertData&) override {}
    void log_message(const doctest::MessageData&) override {}
    void test_case_skipped(const doctest::TestCaseData&) override {}
};

REGISTER_LISTENER("synvis-skips", 1, SkipListener);

constexpr int kSkipExitCode = 77;

void listSkips(const TestCaseRecord& c, const char* how) {
    for (const std::string& why : c.skips) std::cout << "[synvis] " << how << c.name << ": " << why << "\n";
}

}  // namespace

int main(int argc, char** argv) {
    doctest::Context context;
    context.applyCommandLine(argc, argv);
    const int result = context.run();
    const RunRecord& run = runRecord();
    if (context.shouldExit() || !run.started) return result;  // --help, --list-test-cases, ...

    int skipped = 0, partly = 0;
    for (const TestCaseRecord& c : run.cases) {
        if (c.skips.empty()) continue;
        if (c.asserts == 0 && !c.failed) {
            ++skipped;
            listSkips(c, "skipped: ");
        } else {
            ++partly;
            listSkips(c, "partly skipped: ");
        }
    }
    const int ran = int(run.cases.size());
    if (result != 0) return result;
    if (ran == 0) {
        std::cout << "[synvis] skipped: no test case ran: none matched the filters (a suite marked "
                     "doctest::skip() runs only with --no-skip)\n";
        return kSkipExitCode;
    }
    if (skipped == ran) {
        std::cout << "[synvis] skipped: all " << ran << " test case(s) skipped, none failed\n";
        return kSkipExitCode;
    }
    if (skipped + partly > 0)
        std::cout << "[synvis] passed: " << ran - skipped << " of " << ran << " test case(s) ran ("
                  << partly << " of them in part), " << skipped << " skipped\n";
    return result;
}
