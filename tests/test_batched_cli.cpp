// `synvis run` evaluates all observers as one batched frame; `--no-batch` runs one query at a time:
// the same counts, and --explain says which ran and why.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "tests/support/gl_skips.hpp"
#include "tests/support/gl_test_fixtures.hpp"

using namespace synvis;
using synvis::testing::CliRun;
using synvis::testing::runCli;

namespace {

const std::string kPatrol = SYNVIS_SOURCE_DIR "/docs/scenes/patrol.json";

nlohmann::json runJson(const std::string& args) {
    const CliRun run = runCli("run " + testing::shellQuoted(kPatrol) + " --context egl --json " + args);
    INFO("synvis run ", args, ": ", run.err);
    REQUIRE(run.exit_code == 0);
    return nlohmann::json::parse(run.out);
}

}  // namespace

TEST_SUITE("cli-gl") {
    TEST_CASE("synvis run: the batched frame and --no-batch give the same counts for every observer and algorithm") {
        SKIP_WITHOUT_CONTEXT("egl");
        for (const char* backend : {"fbo-mrt", "cpu-readback"}) {
            const std::string common = std::string("--backend ") + backend + " --algorithm all";
            const nlohmann::json batched = runJson(common);
            const nlohmann::json reference = runJson(common + " --no-batch");
            REQUIRE(batched.size() == 9);  // 3 observers x 3 algorithms
            REQUIRE(reference.size() == batched.size());
            int out_of_range = 0, counted = 0;
            for (std::size_t i = 0; i < batched.size(); ++i) {
                INFO(backend, ": ", batched[i]["observer"], " ", batched[i]["algorithm"]);
                CHECK(batched[i]["observer"] == reference[i]["observer"]);
                CHECK(batched[i]["algorithm"] == reference[i]["algorithm"]);
                CHECK(batched[i]["reduction"] == "frame-readback");
                CHECK(reference[i]["reduction"] != "frame-readback");
                REQUIRE(batched[i]["targets"].size() == 5);
                for (std::size_t t = 0; t < 5; ++t) {
                    const TargetResult a = testing::targetFromJson(batched[i]["targets"][t]);
                    const TargetResult b = testing::targetFromJson(reference[i]["targets"][t]);
                    INFO(a.name);
                    CHECK(a.total == b.total);
                    CHECK(a.visible == b.visible);
                    CHECK(a.hazy == b.hazy);
                    CHECK(a.status == b.status);
                    out_of_range += a.status == TargetStatus::OutOfRange;
                    counted += a.total > 0;
                }
            }
            // "far away" is 165 m from the two posts with a 100 m range, and in the tower's view.
            CHECK(out_of_range == 6);
            CHECK(counted >= 20);
        }
    }

    TEST_CASE("synvis run --explain: the batched frame's pages, and why --no-batch or --reduction runs one at a time") {
        SKIP_WITHOUT_CONTEXT("egl");
        const std::string scene = testing::shellQuoted(kPatrol);
        const CliRun batched = runCli("run " + scene + " --context egl --algorithm false-color --explain");
        REQUIRE(batched.exit_code == 0);
        CHECK(batched.err.find("batched frame: 3 observers") != std::string::npos);
        CHECK(batched.err.find("scene page 0") != std::string::npos);
        CHECK(batched.err.find("atlas page 0") != std::string::npos);
        CHECK(batched.err.find("south post / far away: farther than the observer's range") != std::string::npos);
        const CliRun single = runCli("run " + scene + " --context egl --algorithm false-color --explain --no-batch");
        REQUIRE(single.exit_code == 0);
        CHECK(single.err.find("one at a time: no batching asked for") != std::string::npos);
        const CliRun reduction =
            runCli("run " + scene + " --context egl --algorithm false-color --explain --reduction cpu");
        REQUIRE(reduction.exit_code == 0);
        CHECK(reduction.err.find("one at a time: --reduction") != std::string::npos);
    }
}
