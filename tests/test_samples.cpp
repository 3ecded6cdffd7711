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
#include "examples/synvis/scale_scene.hpp"
#include "tests/support/every_combination.hpp"
#include "tests/support/gl_skips.hpp"
#include "tests/support/gl_test_fixtures.hpp"
#include "tests/truth/analytic_truth.hpp"

using namespace synvis;

namespace {

constexpr int kSampleCounts[] = {1, 2, 4, 8, 16};

// ---- the truth: grid points inside window-space intervals ----------------------------------------

// Sample centres along one axis lie at (k + 0.5) / per_pixel window pixels, k = 0, 1, ...: how many
// of them fall strictly between lo and hi (which the test keeps well away from every centre).
std::uint64_t centresBetween(double lo, double hi, int per_pixel) {
    const double first = std::ceil(lo * per_pixel - 0.5), last = std::floor(hi * per_pixel - 0.5);
    return last < first ? 0 : std::uint64_t(last - first + 1.0);
}

// The grid of N samples per pixel, as issue 11 names them (not read from the library).
struct Grid {
    int columns, rows;
};
Grid gridOf(int samples) {
    switch (samples) {
        case 2: return {2, 1};
        case 4: return {2, 2};
        case 8: return {4, 2};
        case 16: return {4, 4};
        default: return {1, 1};
    }
}

// A box straddling the view axis (so its front face is its silhouette) whose front face projects to
// window x in (22.3, 57.85), y in (12.6, 41.1) of an 80 x 60 view; an opaque wall nearer the eye
// hides everything left of window x = 31.7. Every edge lies at least 0.025 px from a sample centre of
// every grid (fractions .125 .25 .375 .5 .625 .75 .875), far beyond float rounding.
struct BoxView {
    static constexpr int kWidth = 80, kHeight = 60;
    static constexpr double kFovDeg = 50.0, kFront = 10.0, kWallDepth = 5.0;
    static constexpr double kX0 = 22.3, kX1 = 57.85, kY0 = 12.6, kY1 = 41.1, kWallEdge = 31.7;

    // Window pixel to eye space at depth d, by DESIGN.md's projection written out:
    // x_window = W/2 (1 + x / (d aspect tan(fov/2))), y likewise with H and without the aspect.
    static double eyeX(double window_x, double depth) {
        const double aspect = double(kWidth) / double(kHeight);
        return (2.0 * window_x / kWidth - 1.0) * depth * aspect * std::tan(kFovDeg * M_PI / 360.0);
    }
    static double eyeY(double window_y, double depth) {
        return (2.0 * window_y / kHeight - 1.0) * depth * std::tan(kFovDeg * M_PI / 360.0);
    }

    static Scene scene() {
        truth::PlanarScene planar;
        const double x0 = eyeX(kX0, kFront), x1 = eyeX(kX1, kFront), y0 = eyeY(kY0, kFront), y1 = eyeY(kY1, kFront);
        const double half_depth = 1.0;
        planar.shapes.push_back(truth::box("box", {0.5 * (x0 + x1), 0.5 * (y0 + y1), -kFront - half_depth},
                                           {0.5 * (x1 - x0), 0.5 * (y1 - y0), half_depth}, true));
        // The wall: from far left of the view to its edge, taller than the view at its depth.
        const double edge = eyeX(kWallEdge, kWallDepth), left = edge - 20.0;
        planar.shapes.push_back(truth::rectangle("wall", {0.5 * (left + edge), 0.0, -kWallDepth},
                                                 {0.5 * (edge - left), 20.0}, false));
        Observer& o = planar.observer;
        o.name = "eye";
        o.eye = {0.0f, 0.0f, 0.0f};
        o.look_at = {0.0f, 0.0f, -1.0f};
        o.up = {0.0f, 1.0f, 0.0f};
        o.fov_y_deg = float(kFovDeg);
        o.width = kWidth;
        o.height = kHeight;
        o.near_plane = 0.5f;
        o.far_plane = 100.0f;
        return truth::toSynvisScene(planar);
    }

    static std::uint64_t total(int samples) {
        const Grid g = gridOf(samples);
        return centresBetween(kX0, kX1, g.columns) * centresBetween(kY0, kY1, g.rows);
    }
    static std::uint64_t visible(int samples) {
        const Grid g = gridOf(samples);
        return centresBetween(kWallEdge, kX1, g.columns) * centresBetween(kY0, kY1, g.rows);
    }
};

// The first context each back end runs on here (rtt-copy needs a drawable: osmesa or glfw).
std::vector<std::pair<std::string, std::string>> backendsHere() {
    std::vector<std::pair<std::string, std::string>> out;
    for (const std::string& backend : testing::backendsUnderTest())
        for (const std::string& context : testing::contextsUnderTest())
            if (testing::runsOn(backend, context)) {
                out.emplace_back(context, backend);
                break;
            }
    return out;
}

QueryResult requireEvaluate(Session& session, const Observer& observer, Algorithm algorithm, const QueryOptions& options,
                            const std::string& what) {
    Result<QueryResult> result = session.evaluate(observer, algorithm, options);
    REQUIRE_MESSAGE(result.ok(), what, ": ", result.error().message);
    return *result;
}

// Observers of several sizes (one not square) among walls, boxes as targets, translucent walls and
// shadows for hazy: the batched frame's tiles and atlas at 4 samples per pixel.
Scene framedScene() {
    cli::ScaleSceneOptions options;
    options.observers = 3;
    options.targets = 8;
    options.walls = 10;
    options.arena_radius = 12.0f;
    options.seed = 11;
    Result<Scene> made = cli::makeScaleScene(options);
    REQUIRE(made.ok());
    Scene scene = std::move(*made);
    const int sizes[][2] = {{96, 72}, {64, 96}, {80, 80}};
    for (std::size_t i = 0; i < scene.observers.size(); ++i) {
        scene.observers[i].width = sizes[i % 3][0];
        scene.observers[i].height = sizes[i % 3][1];
    }
    Material glass;
    glass.name = "glass";
    glass.color = {0.7f, 0.85f, 1.0f};
    glass.alpha = 0.4f;
    scene.materials.push_back(glass);
    for (Object& o : scene.objects)
        if (o.name == "wall 0" || o.name == "wall 3") o.material = int(scene.materials.size()) - 1;
    scene.lights[1].shadows = true;
    return scene;
}

void checkSameTargets(const QueryResult& a, const QueryResult& b, const std::string& what) {
    CHECK(a.samples_per_pixel == b.samples_per_pixel);
    CHECK(a.width == b.width);
    CHECK(a.height == b.height);
    REQUIRE(a.targets.size() == b.targets.size());
    for (std::size_t t = 0; t < a.targets.size(); ++t) {
        const TargetResult& x = a.targets[t];
        const TargetResult& y = b.targets[t];
        INFO(what, ": ", a.observer, " / ", x.name, ": ", x.total, "/", x.visible, "/", x.hazy, " vs ", y.total, "/",
             y.visible, "/", y.hazy);
        CHECK(x.total == y.total);
        CHECK(x.visible == y.visible);
        CHECK(x.hazy == y.hazy);
        CHECK(x.hidden == y.hidden);
        CHECK(x.status == y.status);
        CHECK(x.screen_rect == y.screen_rect);
        CHECK(x.visible_fraction == y.visible_fraction);
    }
}

}  // namespace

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
                    const QueryResult result = requireEvaluate(*session, observer, algorithm, options, what);
                    REQUIRE(result.targets.size() == 1);
                    const TargetResult& box = result.targets.front();
                    INFO(what, ": total ", box.total, ", visible ", box.visible, ", hazy ", box.hazy);
                    CHECK(result.samples_per_pixel == n);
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

    TEST_CASE("with 4 samples the batched frame counts what one query at a time counts, every algorithm") {
        SKIP_WITHOUT_GL();
        const Scene scene = framedScene();
        for (const auto& [context, backend] : backendsHere()) {
            auto session = testing::requireSession(context, backend, 128, 128);
            REQUIRE(session->setScene(scene).ok());
            for (Algorithm algorithm : allAlgorithms()) {
                const std::string what = context + "/" + backend + "/" + algorithmName(algorithm);
                FrameOptions batched;
                batched.samples = 4;
                FrameOptions one_by_one = batched;
                one_by_one.batch = false;
                Result<FrameResult> a = session->evaluateFrame(scene.observers, algorithm, batched);
                Result<FrameResult> b = session->evaluateFrame(scene.observers, algorithm, one_by_one);
                REQUIRE_MESSAGE(a.ok(), what, ": ", a.error().message);
                REQUIRE_MESSAGE(b.ok(), what, ": ", b.error().message);
                CHECK(a->batched);
                CHECK_FALSE(b->batched);
                REQUIRE(a->observers.size() == b->observers.size());
                std::uint64_t total = 0, visible = 0;
                for (std::size_t o = 0; o < a->observers.size(); ++o) {
                    checkSameTargets(a->observers[o], b->observers[o], what);
                    CHECK(a->observers[o].samples_per_pixel == 4);
                    CHECK(a->observers[o].width == scene.observers[o].width);
                    for (const TargetResult& t : a->observers[o].targets) {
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
        const testing::CliRun one = testing::runCli("run --algorithm false-color --json --no-batch");
        const testing::CliRun four = testing::runCli("run --algorithm false-color --json --samples 4");
        INFO("stderr: ", one.err, four.err);
        REQUIRE(one.exit_code == 0);
        REQUIRE(four.exit_code == 0);
        const nlohmann::json a = nlohmann::json::parse(one.out), b = nlohmann::json::parse(four.out);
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
        const testing::CliRun run = testing::runCli("run --algorithm color --explain --samples 4 --size 256x128");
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
