// Supersampling (`--samples N`): counts in samples on a regular grid, against a truth worked out here
// from the projection alone (the grid points inside a box whose edges sit at chosen sub-pixel
// positions); one sample equal to the default bit for bit; the batched frame equal to one query at
// a time with 4 samples; the JSON's samples_per_pixel; bad N and a supersampled view too large for
// the context refused with a clear error.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <synvis/frame.hpp>
#include <synvis/results.hpp>
#include <synvis/session.hpp>

#include "core/query/sample_grid.hpp"
#include "tests/support/every_combination.hpp"
#include "tests/support/gl_skips.hpp"
#include "tests/support/gl_test_fixtures.hpp"
#include "tests/support/sample_scenes.hpp"

using namespace synvis;
using namespace synvis::testing;

TEST_SUITE("samples") {
    TEST_CASE("the sample grids: 1x1, 2x1, 2x2, 4x2, 4x4, and every other N is bad input naming those") {
        for (int n : kSampleCounts) {
            Result<SampleGrid> grid = sampleGridFor(n);
            REQUIRE(grid.ok());
            CHECK(grid->columns == gridOf(n).columns);
            CHECK(grid->rows == gridOf(n).rows);
        }
        for (int n : {0, -4, 3, 5, 6, 9, 12, 32, 64}) {
            Result<SampleGrid> grid = sampleGridFor(n);
            REQUIRE_FALSE(grid.ok());
            CHECK(grid.error().kind == ErrorKind::BadInput);
            CHECK(grid.error().message.find("1, 2, 4, 8 or 16") != std::string::npos);
        }
    }

    TEST_CASE("a rectangle of samples in pixels: the min floored, the max ceiled") {
        const SampleGrid g42{4, 2};
        CHECK(pixelRectOfSamples({0, 0, 8, 4}, g42) == PixelRect{0, 0, 2, 2});
        CHECK(pixelRectOfSamples({5, 3, 6, 2}, g42) == PixelRect{1, 1, 2, 2});  // samples 5..10, 3..4
        CHECK(pixelRectOfSamples({-3, -1, 4, 2}, g42) == PixelRect{-1, -1, 2, 2});
        CHECK(pixelRectOfSamples({7, 7, 0, 3}, g42).empty());
        CHECK(pixelRectOfSamples({3, 5, 2, 1}, SampleGrid{1, 1}) == PixelRect{3, 5, 2, 1});
    }

    TEST_CASE("the supersampled observer keeps the projection and multiplies the pixels") {
        Observer o;
        o.width = 80;
        o.height = 60;
        for (int n : kSampleCounts) {
            const Observer drawn = sampleSpaceObserver(o, *sampleGridFor(n));
            CHECK(drawn.width == 80 * gridOf(n).columns);
            CHECK(drawn.height == 60 * gridOf(n).rows);
            CHECK(drawn.projection() == o.projection());
            CHECK(drawn.view() == o.view());
        }
    }

    TEST_CASE("synvis run --samples refuses any N but 1, 2, 4, 8, 16 with exit 2, naming them") {
        for (const char* bad : {"3", "0", "32", "-4", "four", "4.0"}) {
            const testing::CliRun run = testing::runCli(std::string("run --samples ") + bad);
            INFO("--samples ", bad, ": ", run.err);
            CHECK(run.exit_code == 2);
            CHECK(run.err.find("1, 2, 4, 8 or 16") != std::string::npos);
        }
    }
}

TEST_SUITE("samples-gl") {
    TEST_CASE("a box at known sub-pixel edges: its samples are the grid points inside its projection, N = 1..16, every back end") {
        SKIP_WITHOUT_GL();
        const Scene scene = BoxView::scene();
        const Observer& observer = scene.observers.front();
        for (const auto& [context, backend] : backendsHere()) {
            auto session = testing::requireSession(context, backend, 128, 128);
            REQUIRE(session->setScene(scene).ok());
            for (Algorithm algorithm : allAlgorithms()) {
                for (int n : kSampleCounts) {
                    const std::string what = context + "/" + backend + "/" + algorithmName(algorithm) + "/" +
                                             std::to_string(n) + " samples";
                    QueryOptions options;
                    options.samples = n;
                    options.sample_pattern = SamplePattern::Grid;
                    const QueryResult result = requireEvaluate(*session, observer, algorithm, options, what);
                    REQUIRE(result.targets.size() == 1);
                    const TargetResult& box = result.targets.front();
                    INFO(what, ": total ", box.total, ", visible ", box.visible, ", hazy ", box.hazy);
                    CHECK(result.samples_per_pixel == n);
                    CHECK(result.sample_pattern == "grid");
                    CHECK(result.width == BoxView::kWidth);
                    CHECK(result.height == BoxView::kHeight);
                    CHECK(box.status == TargetStatus::Ok);
                    CHECK(box.total == BoxView::total(n));
                    CHECK(box.visible == BoxView::visible(n));
                    CHECK(box.hazy == 0);
                    CHECK(box.visible + box.hazy + box.hidden == box.total);
                    CHECK(box.visible_fraction == doctest::Approx(double(box.visible) / double(box.total)));
                    // In pixels: the rectangle holds the box's pixels and lies within the view.
                    CHECK(box.screen_rect.x <= int(BoxView::kX0));
                    CHECK(box.screen_rect.x + box.screen_rect.width >= int(std::ceil(BoxView::kX1)));
                    CHECK(box.screen_rect.y <= int(BoxView::kY0));
                    CHECK(box.screen_rect.y + box.screen_rect.height >= int(std::ceil(BoxView::kY1)));
                    CHECK(box.screen_rect.x + box.screen_rect.width <= BoxView::kWidth);
                    CHECK(box.screen_rect.y + box.screen_rect.height <= BoxView::kHeight);
                }
            }
        }
    }

    TEST_CASE("one sample per pixel is the default, bit for bit, one at a time and batched") {
        SKIP_WITHOUT_GL();
        const Scene scene = framedScene();
        for (const auto& [context, backend] : backendsHere()) {
            auto session = testing::requireSession(context, backend, 128, 128);
            REQUIRE(session->setScene(scene).ok());
            for (Algorithm algorithm : allAlgorithms()) {
                const std::string what = context + "/" + backend + "/" + algorithmName(algorithm);
                QueryOptions one;
                one.samples = 1;
                const QueryResult reference = requireEvaluate(*session, scene.observers.front(), algorithm, {}, what);
                const QueryResult sampled = requireEvaluate(*session, scene.observers.front(), algorithm, one, what);
                CHECK(reference.samples_per_pixel == 1);
                checkSameTargets(sampled, reference, what);
                CHECK(toJson(sampled).find("\"samples_per_pixel\": 1") != std::string::npos);
                FrameOptions frame_one;
                frame_one.samples = 1;
                Result<FrameResult> a = session->evaluateFrame(scene.observers, algorithm, {});
                Result<FrameResult> b = session->evaluateFrame(scene.observers, algorithm, frame_one);
                REQUIRE(a.ok());
                REQUIRE(b.ok());
                REQUIRE(a->observers.size() == b->observers.size());
                for (std::size_t o = 0; o < a->observers.size(); ++o)
                    checkSameTargets(b->observers[o], a->observers[o], what + " (batched)");
            }
        }
    }

    TEST_CASE("with 4 samples the batched frame counts what one query at a time counts, every algorithm, grid and auto") {
        SKIP_WITHOUT_GL();
        const Scene scene = framedScene();
        for (const auto& [context, backend] : backendsHere()) {
            auto session = testing::requireSession(context, backend, 128, 128);
            REQUIRE(session->setScene(scene).ok());
            for (Algorithm algorithm : allAlgorithms())
              for (SamplePattern pattern : {SamplePattern::Grid, SamplePattern::Auto}) {
                const std::string what = context + "/" + backend + "/" + algorithmName(algorithm) + "/" +
                                         samplePatternName(pattern);
                const FrameResult a = checkBatchedAsOneByOne(*session, scene.observers, algorithm, pattern, what);
                std::uint64_t total = 0, visible = 0;
                for (std::size_t o = 0; o < a.observers.size(); ++o) {
                    CHECK(a.observers[o].samples_per_pixel == 4);
                    CHECK(a.observers[o].width == scene.observers[o].width);
                    for (const TargetResult& t : a.observers[o].targets) {
                        CHECK(t.visible + t.hazy + t.hidden == t.total);
                        total += t.total, visible += t.visible;
                    }
                }
                // Not a vacuous comparison: samples counted, some of them hidden.
                CHECK(total > 1000);
                CHECK(visible > 0);
                CHECK(visible < total);
            }
        }
    }

    TEST_CASE("detection works in pixels: the presented pixels are visible samples over samples_per_pixel") {
        SKIP_WITHOUT_GL();
        const Scene scene = BoxView::scene();
        auto session = testing::requireSession("egl", "fbo-mrt", 128, 128);
        REQUIRE(session->setScene(scene).ok());
        for (int n : kSampleCounts) {
            QueryOptions options;
            options.samples = n;
            options.sample_pattern = SamplePattern::Grid;
            const QueryResult result =
                requireEvaluate(*session, scene.observers.front(), Algorithm::FalseColor, options, "fbo-mrt");
            const TargetResult& box = result.targets.front();
            REQUIRE(box.detection.has_value());
            CHECK(box.detection->presented_pixels == doctest::Approx(double(BoxView::visible(n)) / n));
            CHECK(box.detection->presented_pixels == doctest::Approx(double(BoxView::visible(1))).epsilon(0.05));
        }
    }

    TEST_CASE("the JSON says samples_per_pixel, and synvis run --samples 4 counts in samples") {
        SKIP_WITHOUT_GL();
        const nlohmann::json a = testing::runCliJson("run --algorithm false-color --json --no-batch");
        const nlohmann::json b = testing::runCliJson("run --algorithm false-color --json --samples 4");
        REQUIRE(a.size() == 1);
        REQUIRE(b.size() == 1);
        CHECK(a[0]["samples_per_pixel"] == 1);
        CHECK(b[0]["samples_per_pixel"] == 4);
        CHECK(b[0]["width"] == a[0]["width"]);
        CHECK(b[0]["height"] == a[0]["height"]);
        const auto& ta = a[0]["targets"][0];
        const auto& tb = b[0]["targets"][0];
        const std::uint64_t total = tb["total"], visible = tb["visible"], hazy = tb["hazy"], hidden = tb["hidden"];
        CHECK(visible + hazy + hidden == total);
        // Four samples per pixel: about four times the pixels (the silhouettes' samples differ).
        const double ratio = double(total) / ta["total"].get<double>();
        CHECK(ratio > 3.8);
        CHECK(ratio < 4.2);
    }

    TEST_CASE("--explain says the grid and the size drawn") {
        SKIP_WITHOUT_GL();
        const testing::CliRun run =
            testing::runCli("run --algorithm color --explain --samples 4 --sampling grid --size 256x128");
        INFO("stderr: ", run.err);
        REQUIRE(run.exit_code == 0);
        CHECK(run.err.find("samples: 4 per pixel (2x2 grid), drawn at 512x256") != std::string::npos);
    }

    TEST_CASE("bad N is bad input in the library, one at a time and batched") {
        SKIP_WITHOUT_GL();
        const Scene scene = BoxView::scene();
        auto session = testing::requireSession("egl", "fbo-mrt", 128, 128);
        REQUIRE(session->setScene(scene).ok());
        for (int n : {0, 3, 32}) {
            QueryOptions options;
            options.samples = n;
            Result<QueryResult> one = session->evaluate(scene.observers.front(), Algorithm::Color, options);
            REQUIRE_FALSE(one.ok());
            CHECK(one.error().kind == ErrorKind::BadInput);
            CHECK(one.error().message.find("1, 2, 4, 8 or 16") != std::string::npos);
            FrameOptions frame;
            frame.samples = n;
            Result<FrameResult> batched = session->evaluateFrame(scene.observers, Algorithm::Color, frame);
            REQUIRE_FALSE(batched.ok());
            CHECK(batched.error().kind == ErrorKind::BadInput);
            frame.batch = false;
            Result<FrameResult> apart = session->evaluateFrame(scene.observers, Algorithm::Color, frame);
            REQUIRE_FALSE(apart.ok());
            CHECK(apart.error().kind == ErrorKind::BadInput);
        }
    }

    TEST_CASE("a supersampled view larger than the context renders is a clear error, never a count") {
        SKIP_WITHOUT_GL();
        const Scene scene = BoxView::scene();
        for (const auto& [context, backend] : backendsHere()) {
            auto session = testing::requireSession(context, backend, 128, 128);
            REQUIRE(session->setScene(scene).ok());
            const int max_width = session->maxViewWidth();
            REQUIRE(max_width > 0);
            // Within the limit at one sample, past it at 2 columns: a strip one pixel past half the width.
            Observer wide = scene.observers.front();
            wide.width = max_width / 2 + 1;
            wide.height = 4;
            QueryOptions options;
            options.samples = 4;
            Result<QueryResult> one = session->evaluate(wide, Algorithm::FalseColor, options);
            REQUIRE_FALSE(one.ok());
            // Copies: INFO's lambda cannot capture structured bindings before C++20 (clang refuses).
            const std::string where = context + "/" + backend;
            INFO(where, ": ", one.error().message);
            CHECK(one.error().kind == ErrorKind::BadInput);
            CHECK(one.error().message.find("4 samples per pixel (2x2 grid)") != std::string::npos);
            CHECK(one.error().message.find("larger than this context renders") != std::string::npos);
            FrameOptions frame;
            frame.samples = 4;
            Result<FrameResult> batched = session->evaluateFrame({wide}, Algorithm::FalseColor, frame);
            REQUIRE_FALSE(batched.ok());
            CHECK(batched.error().kind == ErrorKind::BadInput);
            CHECK(batched.error().message.find("larger than this context renders") != std::string::npos);
        }
    }
}
