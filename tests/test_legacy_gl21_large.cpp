// Exact counts at 4096x4096 on the GL 2.1 path (rtt-copy on osmesa, counts as RGBA8 base-256 digits),
// under the ctest entry "legacy-gl21-large" with the same Mesa overrides as "legacy-gl21". A full GPU
// reduction (copy-reduce:1) leaves one texel holding the whole count: 2^24 for a target filling the
// view, where an fp32 sum can no longer add 1 exactly, and 4097^2 (odd, past 2^24) one pixel wider.
// Only the truth's ambiguous pixels (centres within 0.01 px of a projected edge) may differ; the
// full-view targets have none. Few cases: each one is seconds of llvmpipe time.
// Skipped in a plain `synvis_tests` run; its ctest entry passes --no-skip.
#include <doctest/doctest.h>

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <synvis/session.hpp>
#include "tests/support/every_combination.hpp"
#include "tests/support/gl_test_fixtures.hpp"
#include "tests/truth/analytic_truth.hpp"
#include "core/query/session_access.hpp"

using namespace synvis;
using namespace synvis::truth;
using namespace synvis::testing;

namespace {

constexpr int kSide = 4096;
constexpr std::uint64_t kAllPixels = std::uint64_t(kSide) * kSide;  // 16777216 = 2^24

PlanarCase makeCase(std::string name, PlanarScene planar) {
    return makePlanarCase(std::move(name), std::move(planar), "planar 4096x4096");
}

// Evaluates `c` in `algorithms` with the whole reduction on the GPU, checking the path taken.
std::vector<Evaluation> evaluateFullGpuReduction(
    Session& session, const PlanarCase& c,
    const std::vector<Algorithm>& algorithms = {Algorithm::FalseColor, Algorithm::Color}) {
    REQUIRE(session.setScene(c.scene).ok());
    std::vector<Evaluation> out;
    for (Algorithm algorithm : algorithms) {
        const synvis::testing::Combination combination{"osmesa", "auto", algorithm, "copy-reduce:1"};
        INFO(combination.label(), " on ", c.scene.source);
        QueryOptions query;
        query.reduction = *parseReduction(combination.reduction);
        Result<QueryResult> result = session.evaluate(c.scene.observers.front(), algorithm, query);
        REQUIRE_MESSAGE(result.ok(), (result.ok() ? std::string() : result.error().message));
        CHECK(result->backend == "rtt-copy");
        CHECK(result->count_encoding == "rgba8-digits");
        CHECK(result->reduction == "copy-reduce:1");
        for (const TargetResult& t : result->targets) {
            const TargetTruth* truth = c.truth.find(t.name);
            REQUIRE(truth != nullptr);
            MESSAGE(c.name, ", ", std::string(algorithmName(algorithm)), ": ", t.name, " total ", t.total,
                    " visible ", t.visible, " hidden ", t.hidden, " (truth total ", truth->total, " +-",
                    truth->total_ambiguous, ", visible ", truth->visible, " +-", truth->visible_ambiguous, ")");
        }
        out.push_back({combination, std::move(*result)});
    }
    return out;
}

}  // namespace

TEST_SUITE("legacy-gl21-large" * doctest::skip()) {

TEST_CASE("GL 2.1 at 4096x4096: RGBA8 digit counts stay exact past 2^24") {
    SKIP_WITHOUT_GL();
    requireMesaGlVersionOverride("2.1", "legacy-gl21-large runs under the GL 2.1 Mesa overrides "
                                        "(ctest -R legacy-gl21-large sets them)");
    Result<std::unique_ptr<Session>> session =
        Session::create(synvis::testing::sessionOptions("osmesa", "auto", kSide, kSide));
    REQUIRE_MESSAGE(session.ok(), "osmesa must work on any machine with Mesa: ", (session.ok() ? std::string() : session.error().message));
    REQUIRE_MESSAGE((*session)->backendName() == "rtt-copy", "auto chose ", (*session)->backendName(), ": ",
                    (*session)->selectionReason());
    INFO("context: ", (*session)->contextDescription());
    REQUIRE(synvis::SessionAccess::caps(**session).maxTargetWidth() > kSide);
    REQUIRE(synvis::SessionAccess::caps(**session).maxTargetHeight() > kSide);

    SUBCASE("a target filling the whole view counts every pixel: 16777216") {
        const PlanarCase c = makeCase("filling the whole view",
                                     {{rectangle("hangar", {0, 0, 0}, {100, 100}, true)}, frontObserver(kSide, kSide)});
        REQUIRE(c.truth.targets.front().total == kAllPixels);
        REQUIRE(c.truth.targets.front().total_ambiguous == 0);
        const std::vector<Evaluation> evaluations = evaluateFullGpuReduction(**session, c);
        for (const Evaluation& e : evaluations) {
            INFO(e.combination.label());
            const TargetResult& hangar = e.result.targets.front();
            CHECK(hangar.total == kAllPixels);
            CHECK(hangar.visible == kAllPixels);
            CHECK(hangar.hidden == 0);
        }
        synvis::testing::checkAgainstTruth(evaluations, c.truth);
    }

    SUBCASE("a target filling a 4097x4097 view counts 16785409, an odd number no fp32 sum can hold") {
        // 2^24 itself is a float, and so is every power-of-four partial sum of a full view: only an odd
        // total past 2^24 tells an exact count from an fp32 one.
        const PlanarShape hangar = rectangle("hangar", {0, 0, 0}, {100, 100}, true);
        const PlanarCase c = makeCase("filling a 4097x4097 view", {{hangar}, frontObserver(kSide + 1, kSide + 1)});
        const std::uint64_t all_pixels = std::uint64_t(kSide + 1) * (kSide + 1);
        REQUIRE(all_pixels == 16785409);
        REQUIRE(std::uint64_t(float(all_pixels)) != all_pixels);  // no fp32 holds it
        REQUIRE(c.truth.targets.front().total == all_pixels);
        const std::vector<Evaluation> evaluations =
            evaluateFullGpuReduction(**session, c, {Algorithm::FalseColor});
        CHECK(evaluations.front().result.targets.front().total == all_pixels);
        CHECK(evaluations.front().result.targets.front().visible == all_pixels);
    }

    SUBCASE("a target half behind a wall counts what the analytic truth counts") {
        // The wall's left edge lies on the line from the eye through the crate's centre.
        const PlanarCase c = makeCase("half behind a wall",
                                     {{tiltedCrate("crate", {0, 0, 0}, true), rightHalfWall()},
                                      frontObserver(kSide, kSide)});
        const TargetTruth& crate = c.truth.targets.front();
        CHECK(crate.visible > 0.3 * crate.total);
        CHECK(crate.visible < 0.7 * crate.total);
        const std::vector<Evaluation> evaluations = evaluateFullGpuReduction(**session, c);
        synvis::testing::checkAgainstTruth(evaluations, c.truth);
        synvis::testing::checkIdenticalAcrossCombinations(evaluations);
    }
}

}  // TEST_SUITE("legacy-gl21-large")
