// Multisampled attachments (`--samples N --sampling multisample`, fbo-mrt): the counts fbo-mrt
// declares and where their samples lie; a box at known sub-pixel edges counted at those positions,
// against a truth worked out from the projection alone, with every algorithm and reduction, one at
// a time and batched, 24-bit and reversed float depth; the batched frame equal to one query at a
// time; and every way multisampling cannot run is a clear error, or the grid under auto.
#include <doctest/doctest.h>

#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <synvis/frame.hpp>
#include <synvis/results.hpp>
#include <synvis/session.hpp>

#include "core/query/session_access.hpp"
#include "core/rhi/device_declaration.hpp"
#include "tests/support/every_combination.hpp"
#include "tests/support/gl_skips.hpp"
#include "tests/support/gl_test_fixtures.hpp"
#include "tests/support/sample_scenes.hpp"

using namespace synvis;
using namespace synvis::testing;

namespace {

// The contexts fbo-mrt runs on here, each with the depth formats it can draw: reversed float (its
// default here) and 24-bit (clip control masked).
struct Setup {
    std::string context, disable;
};
std::vector<Setup> fboMrtSetups() {
    std::vector<Setup> out;
    for (const std::string& context : contextsUnderTest())
        if (runsOn("fbo-mrt", context)) {
            out.push_back({context, ""});
            out.push_back({context, "clip_control"});
        }
    return out;
}

const rhi::MultisamplePattern* patternOf(Session& session, int samples) {
    return SessionAccess::device(session).declaration().multisamplePattern(samples);
}

}  // namespace

TEST_SUITE("samples-gl") {
    TEST_CASE("fbo-mrt declares the counts it draws multisampled, each at as many places inside the pixel") {
        SKIP_WITHOUT_GL();
        auto session = requireSession("egl", "fbo-mrt", 128, 128);
        const Caps& caps = SessionAccess::caps(*session);
        const auto& declared = SessionAccess::device(*session).declaration().multisample;
        INFO("max texture samples ", caps.max_color_texture_samples, " colour, ", caps.max_depth_texture_samples, " depth");
        // llvmpipe has 4x multisampled textures: a context here without them is a change to look at.
        REQUIRE(caps.texture_multisample);
        REQUIRE_FALSE(declared.empty());
        for (const rhi::MultisamplePattern& p : declared) {
            CHECK(p.samples <= caps.max_color_texture_samples);
            CHECK(p.samples <= caps.max_depth_texture_samples);
            REQUIRE(int(p.positions.size()) == p.samples);
            std::set<std::array<float, 2>> distinct(p.positions.begin(), p.positions.end());
            CHECK(int(distinct.size()) == p.samples);
            for (const auto& at : p.positions) {
                CHECK(at[0] >= 0.0f);
                CHECK(at[0] < 1.0f);
                CHECK(at[1] >= 0.0f);
                CHECK(at[1] < 1.0f);
            }
        }
        // Not a regular 2x2: four rows and four columns apart, which is why it counts edges finer.
        const rhi::MultisamplePattern* four = patternOf(*session, 4);
        REQUIRE(four != nullptr);
        std::set<float> xs, ys;
        for (const auto& at : four->positions) xs.insert(at[0]), ys.insert(at[1]);
        CHECK(xs.size() == 4);
        CHECK(ys.size() == 4);
        // The CPU back end has none.
        auto other = requireSession("egl", "cpu-readback", 128, 128);
        CHECK(SessionAccess::device(*other).declaration().multisample.empty());
    }

    TEST_CASE("a box at known sub-pixel edges, multisampled: its samples are the context's sample positions inside its projection") {
        SKIP_WITHOUT_GL();
        const Scene scene = BoxView::scene();
        const Observer& observer = scene.observers.front();
        const char* reductions[] = {"auto", "cpu", "occlusion", "compute", "pingpong", "pingpong:8"};
        for (const Setup& setup : fboMrtSetups()) {
            auto session = requireSession(setup.context, "fbo-mrt", 128, 128, setup.disable);
            REQUIRE(session->setScene(scene).ok());
            for (const rhi::MultisamplePattern& pattern : SessionAccess::device(*session).declaration().multisample) {
                const std::uint64_t total = BoxView::total(pattern.positions);
                const std::uint64_t visible = BoxView::visible(pattern.positions);
                for (Algorithm algorithm : allAlgorithms())
                    for (const char* reduction : reductions) {
                        const std::string what = setup.context + (setup.disable.empty() ? "" : " -" + setup.disable) +
                                                 "/" + algorithmName(algorithm) + "/" + reduction + "/" +
                                                 std::to_string(pattern.samples) + " samples";
                        QueryOptions options;
                        options.samples = pattern.samples;
                        options.sample_pattern = SamplePattern::Multisample;
                        options.reduction = *parseReduction(reduction);
                        Result<QueryResult> result = session->evaluate(observer, algorithm, options);
                        REQUIRE_MESSAGE(result.ok(), what, ": ", (result.ok() ? "" : result.error().message));
                        REQUIRE(result->targets.size() == 1);
                        const TargetResult& box = result->targets.front();
                        INFO(what, ": total ", box.total, " (truth ", total, "), visible ", box.visible, " (truth ",
                             visible, "), hazy ", box.hazy);
                        CHECK(result->samples_per_pixel == pattern.samples);
                        CHECK(result->sample_pattern == "multisample");
                        CHECK(result->width == BoxView::kWidth);
                        CHECK(box.status == TargetStatus::Ok);
                        CHECK(box.total == total);
                        CHECK(box.visible == visible);
                        CHECK(box.hazy == 0);
                        CHECK(box.visible + box.hazy + box.hidden == box.total);
                        CHECK(box.screen_rect.x <= int(BoxView::kX0));
                        CHECK(box.screen_rect.x + box.screen_rect.width >= int(std::ceil(BoxView::kX1)));
                        CHECK(box.screen_rect.x + box.screen_rect.width <= BoxView::kWidth);
                    }
                // Batched: the same truth.
                for (Algorithm algorithm : allAlgorithms()) {
                    FrameOptions frame;
                    frame.samples = pattern.samples;
                    frame.sample_pattern = SamplePattern::Multisample;
                    Result<FrameResult> batched = session->evaluateFrame(scene.observers, algorithm, frame);
                    REQUIRE_MESSAGE(batched.ok(), (batched.ok() ? "" : batched.error().message));
                    CHECK(batched->batched);
                    const TargetResult& box = batched->observers.front().targets.front();
                    INFO(setup.context, " ", setup.disable, " batched ", algorithmName(algorithm), ": ", box.total, "/",
                         box.visible);
                    CHECK(batched->observers.front().sample_pattern == "multisample");
                    CHECK(box.total == total);
                    CHECK(box.visible == visible);
                }
            }
        }
    }

    TEST_CASE("multisampled, the batched frame counts what one query at a time counts: every algorithm, translucency, shadows") {
        SKIP_WITHOUT_GL();
        const Scene scene = framedScene();
        for (const Setup& setup : fboMrtSetups()) {
            auto session = requireSession(setup.context, "fbo-mrt", 128, 128, setup.disable);
            REQUIRE(session->setScene(scene).ok());
            for (Algorithm algorithm : allAlgorithms()) {
                const std::string what = setup.context + " " + setup.disable + "/" + algorithmName(algorithm);
                const FrameResult a =
                    checkBatchedAsOneByOne(*session, scene.observers, algorithm, SamplePattern::Multisample, what);
                std::uint64_t total = 0, visible = 0, hazy = 0;
                for (const QueryResult& observer : a.observers) {
                    CHECK(observer.sample_pattern == "multisample");
                    for (const TargetResult& t : observer.targets) total += t.total, visible += t.visible, hazy += t.hazy;
                }
                CHECK(total > 1000);
                CHECK(visible > 0);
                CHECK(visible < total);
                if (algorithm == Algorithm::Hazy) CHECK(hazy > 0);  // the glass walls and shadows
                // Samples elsewhere than the grid's: some target's count differs from the grid's.
                FrameOptions on_grid;
                on_grid.samples = 4;
                on_grid.sample_pattern = SamplePattern::Grid;
                Result<FrameResult> g = session->evaluateFrame(scene.observers, algorithm, on_grid);
                REQUIRE(g.ok());
                int differ = 0;
                for (std::size_t o = 0; o < g->observers.size(); ++o)
                    for (std::size_t t = 0; t < g->observers[o].targets.size(); ++t)
                        differ += g->observers[o].targets[t].total != a.observers[o].targets[t].total;
                CHECK(differ > 0);
            }
        }
    }

    TEST_CASE("multisample where it cannot run is Unavailable naming why; auto then supersamples on the grid") {
        SKIP_WITHOUT_GL();
        const Scene scene = BoxView::scene();
        const Observer& observer = scene.observers.front();
        struct Case {
            std::string context, backend, disable, says;
        };
        std::vector<Case> cases = {{"egl", "fbo-mrt", "texture_multisample", "ARB_texture_multisample"},
                                   {"egl", "cpu-readback", "", "only fbo-mrt"}};
        if (runsOn("rtt-copy", "osmesa")) cases.push_back({"osmesa", "rtt-copy", "", "only fbo-mrt"});
        for (const Case& c : cases) {
            auto session = requireSession(c.context, c.backend, 128, 128, c.disable);
            REQUIRE(session->setScene(scene).ok());
            QueryOptions options;
            options.samples = 4;
            options.sample_pattern = SamplePattern::Multisample;
            Result<QueryResult> refused = session->evaluate(observer, Algorithm::FalseColor, options);
            REQUIRE_FALSE(refused.ok());
            INFO(c.backend, " ", c.disable, ": ", refused.error().message);
            CHECK(refused.error().kind == ErrorKind::Unavailable);
            CHECK(refused.error().message.find(c.says) != std::string::npos);
            CHECK(refused.error().message.find("--sampling grid") != std::string::npos);
            FrameOptions frame;
            frame.samples = 4;
            frame.sample_pattern = SamplePattern::Multisample;
            CHECK_FALSE(session->evaluateFrame(scene.observers, Algorithm::FalseColor, frame).ok());
            options.sample_pattern = SamplePattern::Auto;
            Result<QueryResult> grid = session->evaluate(observer, Algorithm::FalseColor, options);
            REQUIRE_MESSAGE(grid.ok(), (grid.ok() ? "" : grid.error().message));
            CHECK(grid->sample_pattern == "grid");
            CHECK(grid->targets.front().total == BoxView::total(4));
            CHECK(grid->targets.front().visible == BoxView::visible(4));
        }
        // A count fbo-mrt has no multisampled textures for here (llvmpipe: 4 only) runs on the grid under auto.
        auto session = requireSession("egl", "fbo-mrt", 128, 128);
        REQUIRE(session->setScene(scene).ok());
        for (int n : kSampleCounts) {
            if (n == 1 || patternOf(*session, n)) continue;
            QueryOptions options;
            options.samples = n;
            Result<QueryResult> grid = session->evaluate(observer, Algorithm::FalseColor, options);
            REQUIRE_MESSAGE(grid.ok(), (grid.ok() ? "" : grid.error().message));
            CHECK(grid->sample_pattern == "grid");
            CHECK(grid->targets.front().total == BoxView::total(n));
        }
    }

    TEST_CASE("synvis run --sampling: the JSON says sample_pattern, --explain the positions, a bad name is exit 2") {
        SKIP_WITHOUT_GL();
        const nlohmann::json a = testing::runCliJson("run --algorithm hazy --json --samples 4 --sampling multisample");
        const nlohmann::json b = testing::runCliJson("run --algorithm hazy --json --samples 4 --sampling grid");
        CHECK(a[0]["sample_pattern"] == "multisample");
        CHECK(b[0]["sample_pattern"] == "grid");
        CHECK(a[0]["samples_per_pixel"] == 4);
        const std::uint64_t total = a[0]["targets"][0]["total"], grid_total = b[0]["targets"][0]["total"];
        CHECK(double(total) / double(grid_total) > 0.97);
        CHECK(double(total) / double(grid_total) < 1.03);

        const testing::CliRun explained = testing::runCli("run --algorithm color --explain --samples 4 --sampling multisample --size 256x128");
        INFO("explain: ", explained.err);
        REQUIRE(explained.exit_code == 0);
        CHECK(explained.err.find("samples: 4 per pixel, multisampled at the context's positions (") != std::string::npos);
        CHECK(explained.err.find("drawn at 256x128 and held as 2x2 blocks at 512x256") != std::string::npos);

        const testing::CliRun bad = testing::runCli("run --samples 4 --sampling rotated");
        CHECK(bad.exit_code == 2);
        const testing::CliRun refused = testing::runCli("run --backend cpu-readback --samples 4 --sampling multisample");
        INFO("refused: ", refused.err);
        CHECK(refused.exit_code == 3);
        CHECK(refused.err.find("--sampling grid") != std::string::npos);
    }
}
